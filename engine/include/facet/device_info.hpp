// SPDX-License-Identifier: MIT
// What a Renderer runs on: the Vulkan device and its driver, as the driver reports them, for
// version banners (every tool's --version --verbose) and bug reports.
#pragma once

#include <cstdint>
#include <string>

#include "facet/renderer.hpp"

namespace facet {

// The physical device a Renderer chose and the driver behind it.
struct DeviceInfo {
  // VkPhysicalDeviceProperties::deviceName, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string name;
  std::string type;        // "cpu", "integrated GPU", "discrete GPU", "virtual GPU" or "other"
  std::string apiVersion;  // the Vulkan version the device supports, e.g. "1.3.230"
  // VkPhysicalDeviceDriverProperties: the driver's name ("llvmpipe") and its own description of
  // its version ("Mesa 22.3.6 (LLVM 15.0.6)").
  std::string driverName;
  std::string driverInfo;
  std::uint32_t driverVersion = 0;  // vendor-encoded; driverInfo is the readable form
  std::uint32_t vendorId = 0;
  std::uint32_t deviceId = 0;
};

// The device and driver `renderer` renders with.
DeviceInfo deviceInfo(const Renderer& renderer);

}  // namespace facet
