// SPDX-License-Identifier: MIT
// VK_LAYER_FACET_fault: a Vulkan layer for the tests that fails the N-th call of a chosen kind
// with a chosen VkResult, so that the tools' handling of device faults can be tested on lavapipe,
// which never fails on its own. Configured by the environment:
//
//   FACET_FAULT=CALL:N:RESULT[,CALL:N:RESULT...]    e.g.
//   vkAllocateMemory:3:VK_ERROR_OUT_OF_DEVICE_MEMORY
//
// CALL is one of the intercepted entry points below, N counts that entry point's calls in the
// process from 1, "N+" fails the N-th call and every later one. A VK_ERROR_DEVICE_LOST, once
// returned, is sticky as on a real device: every later submit, wait, acquire and present returns
// it too (after the work already submitted has really finished, so nothing is freed while in
// use). Each injected fault is announced on stderr ("facet_fault: vkQueueSubmit2 call 4 ->
// VK_ERROR_DEVICE_LOST") so that a test can tell that its fault was reached. docs/TESTING.md
// ("Device faults") has the order against the validation layer and the tests that use it.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#define FACET_LAYER_EXPORT extern "C" __attribute__((visibility("default")))

namespace {

enum Call : int {
  kCreateDevice,
  kAllocateMemory,
  kCreateImage,
  kCreateBuffer,
  kQueueSubmit,
  kQueueSubmit2,
  kWaitForFences,
  kAcquireNextImage,
  kQueuePresent,
  kCallCount
};

constexpr const char* kCallNames[kCallCount] = {
    "vkCreateDevice",  "vkAllocateMemory",      "vkCreateImage",
    "vkCreateBuffer",  "vkQueueSubmit",         "vkQueueSubmit2",
    "vkWaitForFences", "vkAcquireNextImageKHR", "vkQueuePresentKHR"};

struct ResultName {
  const char* name;
  VkResult value;
};
constexpr ResultName kResults[] = {
    {"VK_ERROR_OUT_OF_HOST_MEMORY", VK_ERROR_OUT_OF_HOST_MEMORY},
    {"VK_ERROR_OUT_OF_DEVICE_MEMORY", VK_ERROR_OUT_OF_DEVICE_MEMORY},
    {"VK_ERROR_DEVICE_LOST", VK_ERROR_DEVICE_LOST},
    {"VK_ERROR_INITIALIZATION_FAILED", VK_ERROR_INITIALIZATION_FAILED},
    {"VK_ERROR_OUT_OF_DATE_KHR", VK_ERROR_OUT_OF_DATE_KHR},
    {"VK_ERROR_SURFACE_LOST_KHR", VK_ERROR_SURFACE_LOST_KHR},
    {"VK_SUBOPTIMAL_KHR", VK_SUBOPTIMAL_KHR},
};

const char* resultName(VkResult value) {
  for (const ResultName& r : kResults)
    if (r.value == value) return r.name;
  return "?";
}

struct Fault {
  Call call;
  unsigned long nth;
  bool andLater;
  VkResult result;
};

// The configuration, read once at the first vkCreateInstance.
struct Config {
  std::vector<Fault> faults;
  bool valid = true;
};

Config parseConfig() {
  Config config;
  const char* env = std::getenv("FACET_FAULT");
  if (env == nullptr) return config;
  std::string all = env;
  std::size_t start = 0;
  while (start <= all.size()) {
    const std::size_t end = std::min(all.find(',', start), all.size());
    const std::string item = all.substr(start, end - start);
    start = end + 1;
    if (item.empty()) continue;
    const std::size_t a = item.find(':');
    const std::size_t b = a == std::string::npos ? a : item.find(':', a + 1);
    Fault fault{};
    bool ok = b != std::string::npos;
    if (ok) {
      const std::string call = item.substr(0, a);
      std::string nth = item.substr(a + 1, b - a - 1);
      const std::string result = item.substr(b + 1);
      ok = false;
      for (int i = 0; i < kCallCount; ++i)
        if (call == kCallNames[i]) {
          fault.call = static_cast<Call>(i);
          ok = true;
        }
      if (!nth.empty() && nth.back() == '+') {
        fault.andLater = true;
        nth.pop_back();
      }
      char* stop = nullptr;
      fault.nth = std::strtoul(nth.c_str(), &stop, 10);
      ok = ok && !nth.empty() && *stop == '\0' && fault.nth > 0;
      bool known = false;
      for (const ResultName& r : kResults)
        if (result == r.name) {
          fault.result = r.value;
          known = true;
        }
      ok = ok && known;
    }
    if (!ok) {
      std::fprintf(stderr,
                   "facet_fault: FACET_FAULT item \"%s\" is not CALL:N[+]:RESULT with a known "
                   "CALL and RESULT\n",
                   item.c_str());
      config.valid = false;
    } else {
      config.faults.push_back(fault);
    }
  }
  return config;
}

Config& config() {
  static Config c = parseConfig();
  return c;
}

std::atomic<unsigned long> g_counts[kCallCount];
std::atomic<bool> g_deviceLost{false};

// VK_SUCCESS, or the fault this call of `call` is to return (counting it).
VkResult nextFault(Call call) {
  const unsigned long n = g_counts[call].fetch_add(1) + 1;
  for (const Fault& f : config().faults)
    if (f.call == call && (n == f.nth || (f.andLater && n > f.nth))) {
      std::fprintf(stderr, "facet_fault: %s call %lu -> %s\n", kCallNames[call], n,
                   resultName(f.result));
      if (f.result == VK_ERROR_DEVICE_LOST) g_deviceLost = true;
      return f.result;
    }
  return VK_SUCCESS;
}

// What the next layer down (or the driver) provides, per instance and per device, keyed by the
// loader's dispatch table pointer that every dispatchable handle starts with (a device's queues
// share the device's).
using Key = void*;
template <typename T>
Key keyOf(T handle) {
  return *reinterpret_cast<void**>(handle);
}

struct InstanceData {
  PFN_vkGetInstanceProcAddr getInstanceProcAddr;
  PFN_vkDestroyInstance destroyInstance;
};

struct DeviceData {
  VkDevice device;
  PFN_vkGetDeviceProcAddr getDeviceProcAddr;
  PFN_vkDestroyDevice destroyDevice;
  PFN_vkDeviceWaitIdle deviceWaitIdle;
  PFN_vkQueueWaitIdle queueWaitIdle;
  PFN_vkAllocateMemory allocateMemory;
  PFN_vkCreateImage createImage;
  PFN_vkCreateBuffer createBuffer;
  PFN_vkQueueSubmit queueSubmit;
  PFN_vkQueueSubmit2 queueSubmit2;
  PFN_vkWaitForFences waitForFences;
  PFN_vkGetFenceStatus getFenceStatus;
  PFN_vkAcquireNextImageKHR acquireNextImage;
  PFN_vkQueuePresentKHR queuePresent;
};

std::mutex g_mutex;
std::unordered_map<Key, InstanceData> g_instances;
std::unordered_map<Key, DeviceData> g_devices;

// An instance or a device that the program never destroyed (a throw that skipped its owner's
// destructor) is reported when the process exits: the loader keeps them reachable, so a leak
// checker does not see them. (When the last instance is destroyed the loader unloads the layer,
// with nothing left to report.)
struct ReportAtExit {
  ~ReportAtExit() {
    if (!g_instances.empty() || !g_devices.empty())
      std::fprintf(stderr,
                   "facet_fault: at exit, %zu instance(s) and %zu device(s) not destroyed\n",
                   g_instances.size(), g_devices.size());
  }
} g_reportAtExit;

InstanceData instanceData(Key key) {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_instances.at(key);
}
DeviceData deviceData(Key key) {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_devices.at(key);
}

// On a lost device: let what was really submitted finish, then report the loss.
VkResult lost(const DeviceData& d) {
  d.deviceWaitIdle(d.device);
  return VK_ERROR_DEVICE_LOST;
}

template <typename T>
const T* findChainInfo(const void* next, VkStructureType type) {
  for (auto* s = static_cast<const VkBaseInStructure*>(next); s != nullptr; s = s->pNext)
    if (s->sType == type && reinterpret_cast<const T*>(s)->function == VK_LAYER_LINK_INFO)
      return reinterpret_cast<const T*>(s);
  return nullptr;
}

VKAPI_ATTR VkResult VKAPI_CALL CreateInstance(const VkInstanceCreateInfo* info,
                                              const VkAllocationCallbacks* allocator,
                                              VkInstance* instance) {
  auto* chain = const_cast<VkLayerInstanceCreateInfo*>(findChainInfo<VkLayerInstanceCreateInfo>(
      info->pNext, VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO));
  if (chain == nullptr || chain->u.pLayerInfo == nullptr) return VK_ERROR_INITIALIZATION_FAILED;
  if (!config().valid) return VK_ERROR_INITIALIZATION_FAILED;
  const PFN_vkGetInstanceProcAddr next = chain->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  chain->u.pLayerInfo = chain->u.pLayerInfo->pNext;  // the next layer's link
  auto create = reinterpret_cast<PFN_vkCreateInstance>(next(VK_NULL_HANDLE, "vkCreateInstance"));
  const VkResult result = create(info, allocator, instance);
  if (result != VK_SUCCESS) return result;
  InstanceData data{next,
                    reinterpret_cast<PFN_vkDestroyInstance>(next(*instance, "vkDestroyInstance"))};
  std::lock_guard<std::mutex> lock(g_mutex);
  g_instances[keyOf(*instance)] = data;
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyInstance(VkInstance instance,
                                           const VkAllocationCallbacks* allocator) {
  const InstanceData data = instanceData(keyOf(instance));
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_instances.erase(keyOf(instance));
  }
  data.destroyInstance(instance, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateDevice(VkPhysicalDevice physicalDevice,
                                            const VkDeviceCreateInfo* info,
                                            const VkAllocationCallbacks* allocator,
                                            VkDevice* device) {
  auto* chain = const_cast<VkLayerDeviceCreateInfo*>(findChainInfo<VkLayerDeviceCreateInfo>(
      info->pNext, VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO));
  if (chain == nullptr || chain->u.pLayerInfo == nullptr) return VK_ERROR_INITIALIZATION_FAILED;
  const PFN_vkGetInstanceProcAddr nextInstance = chain->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  const PFN_vkGetDeviceProcAddr next = chain->u.pLayerInfo->pfnNextGetDeviceProcAddr;
  chain->u.pLayerInfo = chain->u.pLayerInfo->pNext;
  if (const VkResult fault = nextFault(kCreateDevice); fault != VK_SUCCESS) return fault;
  auto create =
      reinterpret_cast<PFN_vkCreateDevice>(nextInstance(VK_NULL_HANDLE, "vkCreateDevice"));
  const VkResult result = create(physicalDevice, info, allocator, device);
  if (result != VK_SUCCESS) return result;
  DeviceData d{};
  d.device = *device;
  d.getDeviceProcAddr = next;
#define FACET_NEXT(member, name) d.member = reinterpret_cast<PFN_##name>(next(*device, #name))
  FACET_NEXT(destroyDevice, vkDestroyDevice);
  FACET_NEXT(deviceWaitIdle, vkDeviceWaitIdle);
  FACET_NEXT(queueWaitIdle, vkQueueWaitIdle);
  FACET_NEXT(allocateMemory, vkAllocateMemory);
  FACET_NEXT(createImage, vkCreateImage);
  FACET_NEXT(createBuffer, vkCreateBuffer);
  FACET_NEXT(queueSubmit, vkQueueSubmit);
  FACET_NEXT(queueSubmit2, vkQueueSubmit2);
  FACET_NEXT(waitForFences, vkWaitForFences);
  FACET_NEXT(getFenceStatus, vkGetFenceStatus);
  FACET_NEXT(acquireNextImage, vkAcquireNextImageKHR);
  FACET_NEXT(queuePresent, vkQueuePresentKHR);
#undef FACET_NEXT
  std::lock_guard<std::mutex> lock(g_mutex);
  g_devices[keyOf(*device)] = d;
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyDevice(VkDevice device, const VkAllocationCallbacks* allocator) {
  const DeviceData d = deviceData(keyOf(device));
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_devices.erase(keyOf(device));
  }
  d.destroyDevice(device, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL DeviceWaitIdle(VkDevice device) {
  const DeviceData d = deviceData(keyOf(device));
  const VkResult result = d.deviceWaitIdle(device);
  return g_deviceLost ? VK_ERROR_DEVICE_LOST : result;
}

VKAPI_ATTR VkResult VKAPI_CALL QueueWaitIdle(VkQueue queue) {
  const DeviceData d = deviceData(keyOf(queue));
  if (g_deviceLost) return lost(d);
  return d.queueWaitIdle(queue);
}

VKAPI_ATTR VkResult VKAPI_CALL AllocateMemory(VkDevice device, const VkMemoryAllocateInfo* info,
                                              const VkAllocationCallbacks* allocator,
                                              VkDeviceMemory* memory) {
  if (const VkResult fault = nextFault(kAllocateMemory); fault != VK_SUCCESS) {
    *memory = VK_NULL_HANDLE;
    return fault;
  }
  return deviceData(keyOf(device)).allocateMemory(device, info, allocator, memory);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateImage(VkDevice device, const VkImageCreateInfo* info,
                                           const VkAllocationCallbacks* allocator, VkImage* image) {
  if (const VkResult fault = nextFault(kCreateImage); fault != VK_SUCCESS) {
    *image = VK_NULL_HANDLE;
    return fault;
  }
  return deviceData(keyOf(device)).createImage(device, info, allocator, image);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateBuffer(VkDevice device, const VkBufferCreateInfo* info,
                                            const VkAllocationCallbacks* allocator,
                                            VkBuffer* buffer) {
  if (const VkResult fault = nextFault(kCreateBuffer); fault != VK_SUCCESS) {
    *buffer = VK_NULL_HANDLE;
    return fault;
  }
  return deviceData(keyOf(device)).createBuffer(device, info, allocator, buffer);
}

// A failed submit submits nothing: its fence and semaphores stay as they were, as the validation
// layer below sees them (a later wait on that fence reports the lost device, it never hangs).
VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit(VkQueue queue, std::uint32_t count,
                                           const VkSubmitInfo* submits, VkFence fence) {
  const DeviceData d = deviceData(keyOf(queue));
  if (g_deviceLost) return lost(d);
  const VkResult fault = nextFault(kQueueSubmit);
  return fault != VK_SUCCESS ? fault : d.queueSubmit(queue, count, submits, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit2(VkQueue queue, std::uint32_t count,
                                            const VkSubmitInfo2* submits, VkFence fence) {
  const DeviceData d = deviceData(keyOf(queue));
  if (g_deviceLost) return lost(d);
  const VkResult fault = nextFault(kQueueSubmit2);
  return fault != VK_SUCCESS ? fault : d.queueSubmit2(queue, count, submits, fence);
}

// A wait really waits (so no work is in flight when the caller gives up), then fails.
VKAPI_ATTR VkResult VKAPI_CALL WaitForFences(VkDevice device, std::uint32_t count,
                                             const VkFence* fences, VkBool32 waitAll,
                                             std::uint64_t timeout) {
  const DeviceData d = deviceData(keyOf(device));
  if (g_deviceLost) return lost(d);
  const VkResult result = d.waitForFences(device, count, fences, waitAll, timeout);
  const VkResult fault = nextFault(kWaitForFences);
  return fault != VK_SUCCESS ? fault : result;
}

VKAPI_ATTR VkResult VKAPI_CALL GetFenceStatus(VkDevice device, VkFence fence) {
  const DeviceData d = deviceData(keyOf(device));
  if (g_deviceLost) return lost(d);
  return d.getFenceStatus(device, fence);
}

// A failed acquire acquires nothing (its semaphore and fence stay unsignalled).
VKAPI_ATTR VkResult VKAPI_CALL AcquireNextImage(VkDevice device, VkSwapchainKHR swapchain,
                                                std::uint64_t timeout, VkSemaphore semaphore,
                                                VkFence fence, std::uint32_t* index) {
  const DeviceData d = deviceData(keyOf(device));
  if (g_deviceLost) return lost(d);
  const VkResult fault = nextFault(kAcquireNextImage);
  if (fault == VK_SUCCESS || fault == VK_SUBOPTIMAL_KHR) {
    const VkResult result = d.acquireNextImage(device, swapchain, timeout, semaphore, fence, index);
    return result == VK_SUCCESS ? fault : result;
  }
  return fault;
}

// A failed present is still carried out (the spec: its semaphore waits happen and the image goes
// back to the swapchain even when it returns VK_ERROR_OUT_OF_DATE_KHR); only the result changes.
VKAPI_ATTR VkResult VKAPI_CALL QueuePresent(VkQueue queue, const VkPresentInfoKHR* info) {
  const DeviceData d = deviceData(keyOf(queue));
  if (g_deviceLost) return lost(d);
  const VkResult result = d.queuePresent(queue, info);
  const VkResult fault = nextFault(kQueuePresent);
  return fault != VK_SUCCESS ? fault : result;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetDeviceProcAddr(VkDevice device, const char* name);

PFN_vkVoidFunction deviceFunction(const char* name) {
#define FACET_INTERCEPT(vkName, function) \
  if (std::strcmp(name, #vkName) == 0) return reinterpret_cast<PFN_vkVoidFunction>(&function)
  FACET_INTERCEPT(vkGetDeviceProcAddr, GetDeviceProcAddr);
  FACET_INTERCEPT(vkDestroyDevice, DestroyDevice);
  FACET_INTERCEPT(vkDeviceWaitIdle, DeviceWaitIdle);
  FACET_INTERCEPT(vkQueueWaitIdle, QueueWaitIdle);
  FACET_INTERCEPT(vkAllocateMemory, AllocateMemory);
  FACET_INTERCEPT(vkCreateImage, CreateImage);
  FACET_INTERCEPT(vkCreateBuffer, CreateBuffer);
  FACET_INTERCEPT(vkQueueSubmit, QueueSubmit);
  FACET_INTERCEPT(vkQueueSubmit2, QueueSubmit2);
  FACET_INTERCEPT(vkWaitForFences, WaitForFences);
  FACET_INTERCEPT(vkGetFenceStatus, GetFenceStatus);
  FACET_INTERCEPT(vkAcquireNextImageKHR, AcquireNextImage);
  FACET_INTERCEPT(vkQueuePresentKHR, QueuePresent);
  return nullptr;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetDeviceProcAddr(VkDevice device, const char* name) {
  const DeviceData d = deviceData(keyOf(device));
  const PFN_vkVoidFunction below = d.getDeviceProcAddr(device, name);
  // Only what the device below has (an extension's function stays null where it is not enabled).
  if (below == nullptr) return nullptr;
  const PFN_vkVoidFunction own = deviceFunction(name);
  return own != nullptr ? own : below;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetInstanceProcAddr(VkInstance instance,
                                                             const char* name) {
  FACET_INTERCEPT(vkGetInstanceProcAddr, GetInstanceProcAddr);
  FACET_INTERCEPT(vkCreateInstance, CreateInstance);
  FACET_INTERCEPT(vkDestroyInstance, DestroyInstance);
  FACET_INTERCEPT(vkCreateDevice, CreateDevice);
  if (instance == VK_NULL_HANDLE) return nullptr;
  const PFN_vkVoidFunction below =
      instanceData(keyOf(instance)).getInstanceProcAddr(instance, name);
  if (below == nullptr) return nullptr;
  const PFN_vkVoidFunction own = deviceFunction(name);
  return own != nullptr ? own : below;
}
#undef FACET_INTERCEPT

}  // namespace

FACET_LAYER_EXPORT VKAPI_ATTR VkResult VKAPI_CALL
vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* version) {
  if (version == nullptr || version->sType != LAYER_NEGOTIATE_INTERFACE_STRUCT)
    return VK_ERROR_INITIALIZATION_FAILED;
  if (version->loaderLayerInterfaceVersion > 2) version->loaderLayerInterfaceVersion = 2;
  if (version->loaderLayerInterfaceVersion < 2) return VK_ERROR_INITIALIZATION_FAILED;
  version->pfnGetInstanceProcAddr = &GetInstanceProcAddr;
  version->pfnGetDeviceProcAddr = &GetDeviceProcAddr;
  version->pfnGetPhysicalDeviceProcAddr = nullptr;
  return VK_SUCCESS;
}
