// Numbers as they appear in error messages: the shortest text that reads back to the same value
// ("0.1", not "0.100000001"), so that a message quotes what the user wrote.
#pragma once

#include <charconv>
#include <string>

namespace facet::geometry {

inline std::string numberText(float value) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

inline std::string numberText(double value) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace facet::geometry
