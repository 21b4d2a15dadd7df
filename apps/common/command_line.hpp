// What every Facet command-line tool parses the same way: a bad flag is an InputError naming
// "<command line>", the flag and its value (exit 2 in every tool).
#pragma once

#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "facet/errors.hpp"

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

}  // namespace facet::cli
