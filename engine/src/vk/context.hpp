// The Vulkan instance, the chosen physical device, the logical device and its one queue.
// Knows nothing of scenes. Created once per Renderer.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/handle.hpp"

namespace facet::vk {

struct ContextOptions {
  bool validation = false;  // Khronos validation layer, core + synchronization
  std::string device;       // index or name substring; empty: FACET_DEVICE, else lavapipe
  bool printDevice = false;
  std::function<void(const std::string&)> onValidationMessage;
  enum class Feature { Off, IfAvailable, Required };
  Feature geometryShader = Feature::Off;  // Required: DeviceError when the device lacks it
  // Presentation (a window): extra instance extensions (the window system's surface ones), and
  // when `canPresent` is set, VK_KHR_swapchain on the device and a graphics queue family for
  // which it returns true. Headless use leaves both empty.
  std::vector<std::string> instanceExtensions;
  std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t family)> canPresent;
};

class Context {
 public:
  // Every Vulkan object it creates is held by an owner (vk/handle.hpp), so a throw at any step
  // of the constructor destroys what the steps before it made.
  explicit Context(const ContextOptions& options);
  ~Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  Context(Context&&) = delete;
  Context& operator=(Context&&) = delete;

  VkInstance instance() const { return instance_.get(); }
  VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
  VkDevice device() const { return device_.get(); }
  VkQueue queue() const { return queue_; }
  std::uint32_t queueFamily() const { return queueFamily_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  std::string deviceName() const { return properties_.deviceName; }
  std::uint64_t validationMessageCount() const { return validationMessages_.load(); }
  bool geometryShaderEnabled() const { return geometryShader_; }
  bool samplerAnisotropyEnabled() const { return samplerAnisotropy_; }
  bool presentationEnabled() const { return static_cast<bool>(options_.canPresent); }
  bool isCpuDevice() const { return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU; }

  // A memory type index with all of `required` (and `preferred` too where one exists).
  std::uint32_t findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                               VkMemoryPropertyFlags preferred = 0) const;

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(
      VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
      const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
  void pickPhysicalDevice(const std::string& selection);

  ContextOptions options_;
  // Before the owners below: the debug callback counts what arrives while they are destroyed.
  std::atomic<std::uint64_t> validationMessages_{0};
  // Declared in creation order: destroyed device first, instance last.
  Instance instance_;
  DebugMessenger messenger_;
  VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  Device device_;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queueFamily_ = 0;
  bool geometryShader_ = false;
  bool samplerAnisotropy_ = false;
};

}  // namespace facet::vk
