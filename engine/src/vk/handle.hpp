// One owner per Vulkan object: a move-only handle whose destructor destroys what it holds.
// release() hands the raw handle back without destroying it.
#pragma once

#include <utility>

#include <vulkan/vulkan.h>

namespace facet::vk {

template <typename T, void (*Destroy)(VkDevice, T, const VkAllocationCallbacks*)>
class DeviceHandle {
 public:
  DeviceHandle() = default;
  DeviceHandle(VkDevice device, T handle) noexcept : device_(device), handle_(handle) {}
  ~DeviceHandle() { reset(); }

  DeviceHandle(const DeviceHandle&) = delete;
  DeviceHandle& operator=(const DeviceHandle&) = delete;
  DeviceHandle(DeviceHandle&& other) noexcept
      : device_(other.device_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  DeviceHandle& operator=(DeviceHandle&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }

  T get() const noexcept { return handle_; }
  explicit operator bool() const noexcept { return handle_ != VK_NULL_HANDLE; }
  T release() noexcept { return std::exchange(handle_, VK_NULL_HANDLE); }
  void reset() noexcept {
    if (handle_ != VK_NULL_HANDLE) Destroy(device_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  T handle_ = VK_NULL_HANDLE;
};

using ShaderModule = DeviceHandle<VkShaderModule, vkDestroyShaderModule>;
using PipelineLayout = DeviceHandle<VkPipelineLayout, vkDestroyPipelineLayout>;
using Pipeline = DeviceHandle<VkPipeline, vkDestroyPipeline>;
using PipelineCache = DeviceHandle<VkPipelineCache, vkDestroyPipelineCache>;
using DescriptorSetLayout = DeviceHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using DescriptorPool = DeviceHandle<VkDescriptorPool, vkDestroyDescriptorPool>;
using CommandPool = DeviceHandle<VkCommandPool, vkDestroyCommandPool>;
using Fence = DeviceHandle<VkFence, vkDestroyFence>;
using Semaphore = DeviceHandle<VkSemaphore, vkDestroySemaphore>;
using BufferHandle = DeviceHandle<VkBuffer, vkDestroyBuffer>;
using ImageHandle = DeviceHandle<VkImage, vkDestroyImage>;
using ImageView = DeviceHandle<VkImageView, vkDestroyImageView>;
using Sampler = DeviceHandle<VkSampler, vkDestroySampler>;
using DeviceMemory = DeviceHandle<VkDeviceMemory, vkFreeMemory>;
using Swapchain = DeviceHandle<VkSwapchainKHR, vkDestroySwapchainKHR>;

// The same for the one kind of object the instance owns directly: a window's surface.
class Surface {
 public:
  Surface() = default;
  Surface(VkInstance instance, VkSurfaceKHR surface) noexcept
      : instance_(instance), surface_(surface) {}
  ~Surface() { reset(); }
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;
  Surface(Surface&& other) noexcept
      : instance_(other.instance_), surface_(std::exchange(other.surface_, VK_NULL_HANDLE)) {}
  Surface& operator=(Surface&& other) noexcept {
    if (this != &other) {
      reset();
      instance_ = other.instance_;
      surface_ = std::exchange(other.surface_, VK_NULL_HANDLE);
    }
    return *this;
  }

  VkSurfaceKHR get() const noexcept { return surface_; }
  void reset() noexcept {
    if (surface_ != VK_NULL_HANDLE) vkDestroySurfaceKHR(instance_, surface_, nullptr);
    surface_ = VK_NULL_HANDLE;
  }

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

// The instance-level owners a Context holds, in the order it creates them; members declared in
// that order are destroyed in reverse (device, messenger, instance), also when the constructor
// throws half-way.
class Instance {
 public:
  Instance() = default;
  explicit Instance(VkInstance instance) noexcept : instance_(instance) {}
  ~Instance() { reset(); }
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;
  Instance(Instance&& other) noexcept : instance_(std::exchange(other.instance_, VK_NULL_HANDLE)) {}
  Instance& operator=(Instance&& other) noexcept {
    if (this != &other) {
      reset();
      instance_ = std::exchange(other.instance_, VK_NULL_HANDLE);
    }
    return *this;
  }

  VkInstance get() const noexcept { return instance_; }
  void reset() noexcept {
    if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
  }

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
};

// VK_EXT_debug_utils' messenger; the destroy function is looked up through the instance.
class DebugMessenger {
 public:
  DebugMessenger() = default;
  DebugMessenger(VkInstance instance, VkDebugUtilsMessengerEXT messenger) noexcept
      : instance_(instance), messenger_(messenger) {}
  ~DebugMessenger() { reset(); }
  DebugMessenger(const DebugMessenger&) = delete;
  DebugMessenger& operator=(const DebugMessenger&) = delete;
  DebugMessenger(DebugMessenger&& other) noexcept
      : instance_(other.instance_), messenger_(std::exchange(other.messenger_, VK_NULL_HANDLE)) {}
  DebugMessenger& operator=(DebugMessenger&& other) noexcept {
    if (this != &other) {
      reset();
      instance_ = other.instance_;
      messenger_ = std::exchange(other.messenger_, VK_NULL_HANDLE);
    }
    return *this;
  }

  VkDebugUtilsMessengerEXT get() const noexcept { return messenger_; }
  void reset() noexcept {
    if (messenger_ != VK_NULL_HANDLE) {
      auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
      if (destroy != nullptr) destroy(instance_, messenger_, nullptr);
    }
    messenger_ = VK_NULL_HANDLE;
  }

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
};

// The logical device: waits for it to go idle, then destroys it.
class Device {
 public:
  Device() = default;
  explicit Device(VkDevice device) noexcept : device_(device) {}
  ~Device() { reset(); }
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;
  Device(Device&& other) noexcept : device_(std::exchange(other.device_, VK_NULL_HANDLE)) {}
  Device& operator=(Device&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    }
    return *this;
  }

  VkDevice get() const noexcept { return device_; }
  void reset() noexcept {
    if (device_ != VK_NULL_HANDLE) {
      vkDeviceWaitIdle(device_);
      vkDestroyDevice(device_, nullptr);
    }
    device_ = VK_NULL_HANDLE;
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
};

}  // namespace facet::vk
