// Facet's error types. Three tiers (see docs/ARCHITECTURE.md):
//  - InputError: the user gave a bad file, field or value; the message names all three.
//  - VulkanError: a Vulkan call that should not fail did; the message names the call, the
//    VkResult and the source location.
//  - Programming invariants are asserts, not exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace facet {

class InputError : public std::runtime_error {
 public:
  // `source` is the file (or "<default scene>", "<command line>"), `field` a JSON-pointer-like
  // path such as "lights[0].attenuation", `value` the offending value as text.
  InputError(std::string source, std::string field, std::string value, const std::string& why)
      : std::runtime_error(source + ": " + field + " = " + value + ": " + why),
        source_(std::move(source)),
        field_(std::move(field)),
        value_(std::move(value)) {}

  const std::string& source() const noexcept { return source_; }
  const std::string& field() const noexcept { return field_; }
  const std::string& value() const noexcept { return value_; }

 private:
  std::string source_;
  std::string field_;
  std::string value_;
};

class VulkanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// No usable Vulkan instance or device (missing driver, no device matching the selection).
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace facet
