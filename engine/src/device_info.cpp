// SPDX-License-Identifier: MIT
#include "facet/device_info.hpp"

#include <vulkan/vulkan.h>

#include "renderer_internal.hpp"
#include "vk/context.hpp"

namespace facet {

namespace {

const char* typeText(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "cpu";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual GPU";
    default:
      return "other";
  }
}

}  // namespace

DeviceInfo deviceInfo(const Renderer& renderer) {
  const vk::Context& context = detail::RendererAccess::context(renderer);
  // Facet requires Vulkan 1.3, so the driver properties (core since 1.2) are always there.
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  properties.pNext = &driver;
  vkGetPhysicalDeviceProperties2(context.physicalDevice(), &properties);
  const VkPhysicalDeviceProperties& p = properties.properties;
  DeviceInfo info;
  info.name = p.deviceName;
  info.type = typeText(p.deviceType);
  info.apiVersion = std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) + "." +
                    std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + "." +
                    std::to_string(VK_API_VERSION_PATCH(p.apiVersion));
  info.driverName = driver.driverName;
  info.driverInfo = driver.driverInfo;
  info.driverVersion = p.driverVersion;
  info.vendorId = p.vendorID;
  info.deviceId = p.deviceID;
  return info;
}

}  // namespace facet
