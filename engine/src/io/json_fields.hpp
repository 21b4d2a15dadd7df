// SPDX-License-Identifier: MIT
// The field readers that scene files (io/scene_reader.hpp) and batch job files
// (apps/facet_batch/batch/job.cpp) share: each reads one JSON value that was written at a field
// path, checks its type and range, and on failure throws facet::InputError with its parts (the
// file, the field path, the value as written, why), so that no caller rewrites a message.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "facet/errors.hpp"
#include "facet/scene.hpp"
#include "facet/strict_json.hpp"

namespace facet::io {

// Ordered, so that object members are checked (and errors reported) in the order written.
using Json = nlohmann::ordered_json;

using Words = std::vector<std::string_view>;

// "a, b, c"
std::string listWords(const Words& words);
bool contains(const Words& words, std::string_view word);

// A value and the field path it was written at. Job files layer defaults, jobs and sweep values
// field by field, so the members of one logical object may come from several places.
struct Member {
  const Json* value = nullptr;
  std::string path;
};
using Members = std::map<std::string, Member, std::less<>>;

// The members of a JSON object written at `prefix`, each with its own path.
Members membersOf(const Json& object, const std::string& prefix);

class JsonFields {
 public:
  explicit JsonFields(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& field, const Json& value, const std::string& why) const;
  // A required field that is not there.
  [[noreturn]] void missing(const std::string& field, const std::string& why) const;

  static const Json* find(const Json& object, std::string_view key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  void requireObject(const Json& value, const std::string& field) const;
  void requireArray(const Json& value, const std::string& field) const;
  // Every member of `object` (written at `prefix`) is one of `allowed`.
  void checkKeys(const Json& object, const std::string& prefix, const Words& allowed) const;
  void checkKeys(const Members& members, const Words& allowed) const;

  double number(const Json& value, const std::string& field) const;
  float floatNumber(const Json& value, const std::string& field) const;
  // Any integer that fits an int ("out of range" otherwise).
  int integer(const Json& value, const std::string& field) const;
  // An integer in [low, high], and the range in the message.
  int integerIn(const Json& value, const std::string& field, int low, int high) const;
  bool boolean(const Json& value, const std::string& field) const;
  const std::string& string(const Json& value, const std::string& field) const;
  // An array of `count` numbers (any of `counts`), read as floats.
  std::vector<float> numbers(const Json& value, const std::string& field,
                             std::initializer_list<std::size_t> counts, const char* shape) const;
  glm::vec3 vec3(const Json& value, const std::string& field) const;
  // 3 numbers (alpha 1) or 4; the range [0, 1] is checked here so the message quotes the text.
  glm::vec4 color(const Json& value, const std::string& field) const;
  ShadingMethod method(const Json& value, const std::string& field) const;

  template <class Enum>
  Enum keyword(const Json& value, const std::string& field,
               std::initializer_list<std::pair<std::string_view, Enum>> choices) const {
    if (value.is_string()) {
      for (const auto& [name, e] : choices) {
        if (value.get_ref<const std::string&>() == name) return e;
      }
    }
    std::string names;
    for (const auto& [name, e] : choices) names += (names.empty() ? "" : ", ") + std::string(name);
    fail(field, value, "expected one of: " + names);
  }

 private:
  std::string source_;
};

// A camera from its members, over `start` (the fields not given keep its values), checked as a
// whole (docs/SCENE_FORMAT.md, "camera"); `prefix` names the camera in those checks.
Camera readCamera(const JsonFields& fields, const Members& members, const std::string& prefix,
                  const Camera& start = {});

// A "lights" array written at `field`, read as a scene file's, that may attach to `scene`'s
// objects by name or index. For overrides (job files): the scene itself is not changed.
std::vector<Light> readLights(const std::string& source, const Json& value,
                              const std::string& field, const Scene& scene);

}  // namespace facet::io
