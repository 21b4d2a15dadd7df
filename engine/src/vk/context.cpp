#include "vk/context.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "facet/errors.hpp"
#include "vk/check.hpp"
#include "vk/keep_loaded.hpp"

namespace facet::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool hasLayer(const char* name) {
  std::uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  for (const auto& layer : layers)
    if (std::strcmp(layer.layerName, name) == 0) return true;
  return false;
}

bool hasInstanceExtension(const std::string& name) {
  std::uint32_t count = 0;
  vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data());
  for (const auto& extension : extensions)
    if (name == extension.extensionName) return true;
  return false;
}

bool hasDeviceExtension(VkPhysicalDevice device, const char* name) {
  std::uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data());
  for (const auto& extension : extensions)
    if (std::strcmp(extension.extensionName, name) == 0) return true;
  return false;
}

const char* typeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "cpu";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete gpu";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated gpu";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual gpu";
    default:
      return "other";
  }
}

}  // namespace

Context::Context(const ContextOptions& options) : options_(options) {
  if (options_.validation && !hasLayer(kValidationLayer))
    throw DeviceError(
        "validation requested but VK_LAYER_KHRONOS_validation is not installed "
        "(Debian package vulkan-validationlayers)");

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "facet";
  app.pEngineName = "facet";
  app.apiVersion = VK_API_VERSION_1_3;

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                  VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messengerInfo.pfnUserCallback = &Context::debugCallback;
  messengerInfo.pUserData = this;

  const VkValidationFeatureEnableEXT enables[] = {
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  features.pNext = &messengerInfo;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  if (options_.validation) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    info.pNext = &features;  // also reports on vkCreateInstance / vkDestroyInstance
  }
  for (const std::string& extension : options_.instanceExtensions) {
    if (!hasInstanceExtension(extension))
      throw DeviceError("the Vulkan driver lacks the instance extension " + extension +
                        " that the window system needs");
    extensions.push_back(extension.c_str());
  }
  info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkInstance instance = VK_NULL_HANDLE;
  const VkResult created = vkCreateInstance(&info, nullptr, &instance);
  if (created == VK_ERROR_INCOMPATIBLE_DRIVER || created == VK_ERROR_INITIALIZATION_FAILED)
    throw DeviceError(std::string("no Vulkan 1.3 driver found (vkCreateInstance: ") +
                      resultName(created) +
                      "); on Debian install mesa-vulkan-drivers for lavapipe");
  FACET_VK_CHECK_RESULT("vkCreateInstance", created);
  instance_ = Instance(instance);
  keepLoadedLibrariesForLeakChecks();  // the driver and layers (sanitizer builds only)

  if (options_.validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (create == nullptr) throw DeviceError("VK_EXT_debug_utils is not available");
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    FACET_VK_CHECK(create(instance, &messengerInfo, nullptr, &messenger));
    messenger_ = DebugMessenger(instance, messenger);
  }

  const char* env = std::getenv("FACET_DEVICE");
  pickPhysicalDevice(!options_.device.empty() ? options_.device : (env ? env : ""));

  std::uint32_t familyCount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, families.data());
  bool found = false;
  for (std::uint32_t i = 0; i < familyCount; ++i) {
    const bool presents = !options_.canPresent || options_.canPresent(instance, physicalDevice_, i);
    if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && presents) {
      queueFamily_ = i;
      found = true;
      break;
    }
  }
  if (!found)
    throw DeviceError(deviceName() + (options_.canPresent
                                          ? " has no graphics queue that can present to the display"
                                          : " has no graphics queue"));
  const char* swapchainExtension = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  if (options_.canPresent && !hasDeviceExtension(physicalDevice_, swapchainExtension))
    throw DeviceError(deviceName() + " lacks " + swapchainExtension);

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;

  VkPhysicalDeviceVulkan13Features features13{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  features13.dynamicRendering = VK_TRUE;
  features13.synchronization2 = VK_TRUE;
  VkPhysicalDeviceFeatures2 deviceFeatures{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  if (options_.geometryShader != ContextOptions::Feature::Off) {
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(physicalDevice_, &supported);
    if (!supported.geometryShader && options_.geometryShader == ContextOptions::Feature::Required)
      throw DeviceError(deviceName() + " has no geometry shaders (FlatStrategy::GeometryStage)");
    geometryShader_ = supported.geometryShader == VK_TRUE;
    deviceFeatures.features.geometryShader = supported.geometryShader;
  }
  {
    // Anisotropic filtering of textures, where the device has it (RendererOptions).
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(physicalDevice_, &supported);
    samplerAnisotropy_ = supported.samplerAnisotropy == VK_TRUE;
    deviceFeatures.features.samplerAnisotropy = supported.samplerAnisotropy;
  }
  deviceFeatures.pNext = &features13;
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  deviceInfo.pNext = &deviceFeatures;
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  if (options_.canPresent) {
    deviceInfo.enabledExtensionCount = 1;
    deviceInfo.ppEnabledExtensionNames = &swapchainExtension;
  }
  VkDevice device = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreateDevice(physicalDevice_, &deviceInfo, nullptr, &device));
  device_ = Device(device);
  keepLoadedLibrariesForLeakChecks();
  vkGetDeviceQueue(device, queueFamily_, 0, &queue_);
}

void Context::pickPhysicalDevice(const std::string& selection) {
  std::uint32_t count = 0;
  FACET_VK_CHECK(vkEnumeratePhysicalDevices(instance_.get(), &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  FACET_VK_CHECK(vkEnumeratePhysicalDevices(instance_.get(), &count, devices.data()));
  if (devices.empty())
    throw DeviceError("no Vulkan device found; on Debian install mesa-vulkan-drivers (lavapipe)");

  std::vector<VkPhysicalDeviceProperties> props(count);
  std::string available;
  for (std::uint32_t i = 0; i < count; ++i) {
    vkGetPhysicalDeviceProperties(devices[i], &props[i]);
    available += "\n  " + std::to_string(i) + ": " + props[i].deviceName + " (" +
                 typeName(props[i].deviceType) + ")";
  }

  int chosen = -1;
  if (selection.empty()) {
    for (std::uint32_t i = 0; i < count && chosen < 0; ++i)
      if (props[i].deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) chosen = static_cast<int>(i);
    if (chosen < 0) chosen = 0;
  } else {
    char* end = nullptr;
    const long index = std::strtol(selection.c_str(), &end, 10);
    if (end != selection.c_str() && *end == '\0') {
      if (index < 0 || index >= static_cast<long>(count))
        throw DeviceError("device index " + selection + " out of range; devices:" + available);
      chosen = static_cast<int>(index);
    } else {
      for (std::uint32_t i = 0; i < count && chosen < 0; ++i)
        if (std::strstr(props[i].deviceName, selection.c_str()) != nullptr)
          chosen = static_cast<int>(i);
      if (chosen < 0)
        throw DeviceError("no device name contains \"" + selection + "\"; devices:" + available);
    }
  }

  physicalDevice_ = devices[static_cast<std::size_t>(chosen)];
  properties_ = props[static_cast<std::size_t>(chosen)];
  if (VK_API_VERSION_MINOR(properties_.apiVersion) < 3 &&
      VK_API_VERSION_MAJOR(properties_.apiVersion) == 1)
    throw DeviceError(deviceName() + " supports Vulkan " +
                      std::to_string(VK_API_VERSION_MAJOR(properties_.apiVersion)) + "." +
                      std::to_string(VK_API_VERSION_MINOR(properties_.apiVersion)) +
                      "; Facet needs 1.3");
  vkGetPhysicalDeviceMemoryProperties(physicalDevice_, &memory_);
  if (options_.printDevice)
    std::fprintf(stderr, "facet: device %d: %s (%s)\n", chosen, properties_.deviceName,
                 typeName(properties_.deviceType));
}

std::uint32_t Context::findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                      VkMemoryPropertyFlags preferred) const {
  for (int pass = 0; pass < 2; ++pass) {
    const VkMemoryPropertyFlags want = pass == 0 ? (required | preferred) : required;
    for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
      if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & want) == want) return i;
  }
  throw VulkanError("no memory type with the required properties on " + deviceName());
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::debugCallback(
    VkDebugUtilsMessageSeverityFlagBitsEXT /*severity*/, VkDebugUtilsMessageTypeFlagsEXT /*types*/,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* self = static_cast<Context*>(user);
  self->validationMessages_.fetch_add(1);
  const std::string message = data && data->pMessage ? data->pMessage : "(no message)";
  if (self->options_.onValidationMessage)
    self->options_.onValidationMessage(message);
  else
    std::fprintf(stderr, "facet: validation: %s\n", message.c_str());
  return VK_FALSE;
}

}  // namespace facet::vk
