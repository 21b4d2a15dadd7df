// Facet's error types. Three tiers (see docs/ARCHITECTURE.md):
//  - InputError: the user gave a bad file, field or value; the message names all three.
//  - VulkanError: a Vulkan call that should not fail did; the message names the call, the
//    VkResult and the source location.
//  - Programming invariants are asserts, not exceptions.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace facet {

// How an error message prints text that came from input (docs/LIMITS.md, "Messages"): control
// characters, Unicode's C1 controls and bidirectional overrides are escaped (\u001b), bytes
// that are not UTF-8 are escaped (\xff), and text longer than `limit` characters keeps its first
// `limit` followed by "... (N characters)". What it returns is printable and valid UTF-8, and
// passing it through again changes nothing but the length cut.
std::string printable(std::string_view text, std::size_t limit);

// The longest name (file, field) or value an InputError prints, and the longest explanation.
inline constexpr std::size_t kPrintedNameLimit = 200;
inline constexpr std::size_t kPrintedReasonLimit = 1000;

class InputError : public std::runtime_error {
 public:
  // `source` is the file (or "<default scene>", "<command line>"), `field` a JSON-pointer-like
  // path such as "lights[0].attenuation", `value` the offending value as text. what() is
  // "source: field = value: why", each part made printable(); the accessors return them as
  // given.
  InputError(std::string source, std::string field, std::string value, const std::string& why);

  const std::string& source() const noexcept { return source_; }
  const std::string& field() const noexcept { return field_; }
  const std::string& value() const noexcept { return value_; }
  const std::string& why() const noexcept { return why_; }

 private:
  std::string source_;
  std::string field_;
  std::string value_;
  std::string why_;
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
