// What every Facet command-line tool parses the same way: a bad flag is an InputError naming
// "<command line>", the flag and its value (exit 2 in every tool).
#pragma once

#include <climits>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "facet/device_info.hpp"
#include "facet/errors.hpp"
#include "facet/renderer.hpp"
#include "facet/version.hpp"

namespace facet::cli {

[[noreturn]] inline void badFlag(const std::string& flag, const std::string& value,
                                 const std::string& why) {
  throw InputError("<command line>", flag, value.empty() ? "(missing)" : value, why);
}

// The whole of `text` as an integer in [minimum, maximum].
inline long long parseInteger(const std::string& flag, const std::string& text,
                              long long minimum = INT_MIN, long long maximum = INT_MAX) {
  std::size_t used = 0;
  long long value = 0;
  try {
    value = std::stoll(text, &used);
  } catch (const std::exception&) {
    badFlag(flag, text, "not an integer");
  }
  if (used != text.size()) badFlag(flag, text, "not an integer");
  if (value < minimum || value > maximum)
    badFlag(flag, text,
            "must be in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]");
  return value;
}

// The whole of `text` as a finite number.
inline double parseNumber(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    badFlag(flag, text, "not a number");
  }
  if (used != text.size() || !std::isfinite(value)) badFlag(flag, text, "not a number");
  return value;
}

// "WxH", each side in [minimum, maximum] (the device's own limit is checked when rendering).
inline std::pair<int, int> parseSize(const std::string& flag, const std::string& text,
                                     int minimum = INT_MIN, int maximum = INT_MAX) {
  const auto x = text.find('x');
  if (x == std::string::npos) badFlag(flag, text, "expected WxH, e.g. 512x512");
  return {static_cast<int>(parseInteger(flag, text.substr(0, x), minimum, maximum)),
          static_cast<int>(parseInteger(flag, text.substr(x + 1), minimum, maximum))};
}

// `--version` anywhere on the command line: prints "facet <tool> <version>" and, with --verbose
// (or -v) as well, the Vulkan device and driver the tool would render with (the usual device
// choice: $FACET_DEVICE, else lavapipe). Every main() calls this first:
//   if (const auto done = facet::cli::handleVersion(argc, argv, "facet")) return *done;
// Returns the exit status when --version was given (0; 1 when --verbose finds no device).
inline std::optional<int> handleVersion(int argc, char** argv, const char* tool) {
  bool version = false;
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--version") version = true;
    if (arg == "--verbose" || arg == "-v") verbose = true;
  }
  if (!version) return std::nullopt;
  std::printf("%s %s\n", tool, kVersion);  // e.g. "facet_batch 1.0.0"
  if (!verbose) return 0;
  std::fflush(stdout);
  try {
    const Renderer renderer;
    const DeviceInfo device = deviceInfo(renderer);
    std::printf("device: %s (%s, Vulkan %s)\ndriver: %s, %s\n", device.name.c_str(),
                device.type.c_str(), device.apiVersion.c_str(), device.driverName.c_str(),
                device.driverInfo.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: device error: %s\n", tool, e.what());
    return 1;
  }
  return 0;
}

}  // namespace facet::cli
