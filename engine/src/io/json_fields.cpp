// SPDX-License-Identifier: MIT
#include "io/json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace facet::io {

std::string listWords(const Words& words) {
  std::string text;
  for (std::string_view word : words) {
    if (!text.empty()) text += ", ";
    text += word;
  }
  return text;
}

bool contains(const Words& words, std::string_view word) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

Members membersOf(const Json& object, const std::string& prefix) {
  Members members;
  for (const auto& [key, value] : object.items()) members[key] = {&value, jsonMember(prefix, key)};
  return members;
}

void JsonFields::fail(const std::string& field, const Json& value, const std::string& why) const {
  throw InputError(source_, field, quotedJson(value), why);
}

void JsonFields::missing(const std::string& field, const std::string& why) const {
  throw InputError(source_, field, "(missing)", why);
}

void JsonFields::requireObject(const Json& value, const std::string& field) const {
  if (!value.is_object()) fail(field, value, "expected a JSON object {...}");
}

void JsonFields::requireArray(const Json& value, const std::string& field) const {
  if (!value.is_array()) fail(field, value, "expected a JSON array [...]");
}

void JsonFields::checkKeys(const Json& object, const std::string& prefix,
                           const Words& allowed) const {
  for (const auto& [key, value] : object.items()) {
    if (!contains(allowed, key)) {
      fail(jsonMember(prefix, key), value,
           "unknown field (allowed here: " + listWords(allowed) + ")");
    }
  }
}

void JsonFields::checkKeys(const Members& members, const Words& allowed) const {
  for (const auto& [key, member] : members) {
    if (!contains(allowed, key)) {
      fail(member.path, *member.value, "unknown field (allowed here: " + listWords(allowed) + ")");
    }
  }
}

double JsonFields::number(const Json& value, const std::string& field) const {
  if (!value.is_number()) fail(field, value, "expected a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(field, value, "must be a finite number");
  return x;
}

float JsonFields::floatNumber(const Json& value, const std::string& field) const {
  const double x = number(value, field);
  if (std::abs(x) > static_cast<double>(std::numeric_limits<float>::max())) {
    fail(field, value, "out of range for a 32-bit float");
  }
  return static_cast<float>(x);
}

int JsonFields::integer(const Json& value, const std::string& field) const {
  return integerIn(value, field, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
}

int JsonFields::integerIn(const Json& value, const std::string& field, int low, int high) const {
  if (!value.is_number_integer()) fail(field, value, "expected an integer");
  const bool whole =
      low == std::numeric_limits<int>::min() && high == std::numeric_limits<int>::max();
  const std::string range =
      whole ? "out of range"
            : "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
  if (value.is_number_unsigned()) {
    const std::uint64_t x = value.get<std::uint64_t>();
    if (x > static_cast<std::uint64_t>(high) || static_cast<std::int64_t>(x) < low) {
      fail(field, value, range);
    }
    return static_cast<int>(x);
  }
  const std::int64_t x = value.get<std::int64_t>();
  if (x < low || x > high) fail(field, value, range);
  return static_cast<int>(x);
}

bool JsonFields::boolean(const Json& value, const std::string& field) const {
  if (!value.is_boolean()) fail(field, value, "expected true or false");
  return value.get<bool>();
}

const std::string& JsonFields::string(const Json& value, const std::string& field) const {
  if (!value.is_string()) fail(field, value, "expected a string");
  return value.get_ref<const std::string&>();
}

std::vector<float> JsonFields::numbers(const Json& value, const std::string& field,
                                       std::initializer_list<std::size_t> counts,
                                       const char* shape) const {
  if (!value.is_array() || std::find(counts.begin(), counts.end(), value.size()) == counts.end()) {
    fail(field, value, std::string("expected ") + shape);
  }
  std::vector<float> result;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!value[i].is_number()) fail(field, value, std::string("expected ") + shape);
    result.push_back(floatNumber(value[i], field));
  }
  return result;
}

glm::vec3 JsonFields::vec3(const Json& value, const std::string& field) const {
  const std::vector<float> v = numbers(value, field, {3}, "3 numbers [x, y, z]");
  return {v[0], v[1], v[2]};
}

glm::vec4 JsonFields::color(const Json& value, const std::string& field) const {
  const std::vector<float> v =
      numbers(value, field, {3, 4}, "a colour: 3 numbers [r, g, b] or 4 [r, g, b, a]");
  for (float c : v) {
    if (c < 0.0f || c > 1.0f) {
      fail(field, value, "every component must be in [0, 1] (colours are not clamped)");
    }
  }
  return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
}

ShadingMethod JsonFields::method(const Json& value, const std::string& field) const {
  return keyword<ShadingMethod>(value, field,
                                {{"flat", ShadingMethod::Flat},
                                 {"gouraud", ShadingMethod::Gouraud},
                                 {"phong", ShadingMethod::Phong}});
}

}  // namespace facet::io
