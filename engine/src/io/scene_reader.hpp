// SPDX-License-Identifier: MIT
// The JSON scene file's reader (format: docs/SCENE_FORMAT.md), used by scene_loader.cpp. Strict
// by design: every field is optional, but every field present is type- and range-checked,
// unknown and duplicate keys are errors, and each message names the file, the field path and
// the value as written. The generic JSON reading is here; each section of the file has its
// own source: scene_reader.cpp (the document), scene_camera_lights.cpp, scene_materials.cpp,
// scene_objects.cpp (shapes, transforms, objects) and scene_models.cpp (glTF models).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "facet/scene.hpp"
#include "facet/strict_json.hpp"

namespace facet::io {

// Ordered, so that object members are checked (and errors reported) in the order written.
using Json = nlohmann::ordered_json;

using Words = std::vector<std::string_view>;

// "a, b, c"
std::string listWords(const Words& words);
bool contains(const Words& words, std::string_view word);

class SceneReader {
 public:
  explicit SceneReader(const std::string& source, const std::filesystem::path* baseDir = nullptr,
                       const GltfOptions* gltf = nullptr)
      : source_(source), baseDir_(baseDir), gltf_(gltf) {}

  Scene read(const Json& root);

 private:
  // ---- Generic JSON reading --------------------------------------------------------------

  [[noreturn]] void fail(const std::string& field, const Json& value,
                         const std::string& why) const {
    throw InputError(source_, field, quotedJson(value), why);
  }

  static const Json* find(const Json& object, std::string_view key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  void requireObject(const Json& value, const std::string& field) const {
    if (!value.is_object()) fail(field, value, "expected a JSON object {...}");
  }
  void requireArray(const Json& value, const std::string& field) const {
    if (!value.is_array()) fail(field, value, "expected a JSON array [...]");
  }

  void checkKeys(const Json& object, const std::string& prefix, const Words& allowed) const {
    for (const auto& [key, value] : object.items()) {
      if (!contains(allowed, key)) {
        fail(jsonMember(prefix, key), value,
             "unknown field (allowed here: " + listWords(allowed) + ")");
      }
    }
  }

  double number(const Json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, value, "expected a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(field, value, "must be a finite number");
    return x;
  }

  float floatNumber(const Json& value, const std::string& field) const {
    const double x = number(value, field);
    if (std::abs(x) > static_cast<double>(std::numeric_limits<float>::max())) {
      fail(field, value, "out of range for a 32-bit float");
    }
    return static_cast<float>(x);
  }

  int integer(const Json& value, const std::string& field) const {
    if (!value.is_number_integer()) fail(field, value, "expected an integer");
    if (value.is_number_unsigned()) {
      if (value.get<std::uint64_t>() >
          static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
        fail(field, value, "out of range");
      }
      return static_cast<int>(value.get<std::uint64_t>());
    }
    const std::int64_t x = value.get<std::int64_t>();
    if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()) {
      fail(field, value, "out of range");
    }
    return static_cast<int>(x);
  }

  bool boolean(const Json& value, const std::string& field) const {
    if (!value.is_boolean()) fail(field, value, "expected true or false");
    return value.get<bool>();
  }

  const std::string& string(const Json& value, const std::string& field) const {
    if (!value.is_string()) fail(field, value, "expected a string");
    return value.get_ref<const std::string&>();
  }

  // An array of `count` numbers (any of `counts`), read as floats.
  std::vector<float> numbers(const Json& value, const std::string& field,
                             std::initializer_list<std::size_t> counts, const char* shape) const {
    if (!value.is_array() ||
        std::find(counts.begin(), counts.end(), value.size()) == counts.end()) {
      fail(field, value, std::string("expected ") + shape);
    }
    std::vector<float> result;
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (!value[i].is_number()) fail(field, value, std::string("expected ") + shape);
      result.push_back(floatNumber(value[i], field));
    }
    return result;
  }

  glm::vec3 vec3(const Json& value, const std::string& field) const {
    const std::vector<float> v = numbers(value, field, {3}, "3 numbers [x, y, z]");
    return {v[0], v[1], v[2]};
  }

  // 3 numbers (alpha 1) or 4; the range [0, 1] is checked here so the message quotes the text.
  glm::vec4 color(const Json& value, const std::string& field) const {
    const std::vector<float> v =
        numbers(value, field, {3, 4}, "a colour: 3 numbers [r, g, b] or 4 [r, g, b, a]");
    for (float c : v) {
      if (c < 0.0f || c > 1.0f) {
        fail(field, value, "every component must be in [0, 1] (colours are not clamped)");
      }
    }
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
  }

  template <class Enum>
  Enum keyword(const Json& value, const std::string& field,
               std::initializer_list<std::pair<std::string_view, Enum>> choices) const {
    std::string names;
    for (const auto& [name, e] : choices) names += (names.empty() ? "" : ", ") + std::string(name);
    if (!value.is_string()) fail(field, value, "expected one of: " + names);
    for (const auto& [name, e] : choices) {
      if (value.get_ref<const std::string&>() == name) return e;
    }
    fail(field, value, "expected one of: " + names);
  }

  ShadingMethod method(const Json& value, const std::string& field) const {
    return keyword<ShadingMethod>(value, field,
                                  {{"flat", ShadingMethod::Flat},
                                   {"gouraud", ShadingMethod::Gouraud},
                                   {"phong", ShadingMethod::Phong}});
  }
  // ---- Scene parts ------------------------------------------------------------------------

  // The camera and lights (scene_camera_lights.cpp).
  Camera camera(const Json& value, const std::string& prefix) const;
  enum class LightType { Point, Directional, Spot };
  LightType lightType(const Json& value, const std::string& prefix) const;
  Light light(const Json& value, const std::string& prefix, const std::vector<Object>& objects);
  void attach(const Json& value, const std::string& field, const std::vector<Object>& objects,
              Light& l) const;

  // Materials (scene_materials.cpp).
  Material material(const Json& value, const std::string& prefix) const;
  void readMaterials(const Json& value, const std::string& prefix);
  Material materialReference(const Json& value, const std::string& field) const;

  // Shapes, transforms and objects (scene_objects.cpp).
  Shape shape(const Json& value, const std::string& prefix) const;
  glm::mat4 transform(const Json& value, const std::string& prefix) const;
  Object object(const Json& value, const std::string& prefix, std::size_t index);
  void buildMeshes(std::vector<Object>& objects);

  // glTF models (scene_models.cpp; docs/SCENE_FORMAT.md, "models").
  void attachToModelNode(const Json& node, const std::string& field, Light& l) const;
  std::filesystem::path modelPath(const Json& value, const std::string& field) const;
  void model(const Json& value, const std::string& prefix, Scene& scene);

  struct ModelNode {
    int object;        // index in scene.objects, or -1: a node without a drawn mesh
    glm::dmat4 world;  // node -> world, placement included
    bool ambiguous;
  };

  const std::string& source_;
  const std::filesystem::path* baseDir_;
  const GltfOptions* gltf_;
  std::set<std::string> modelNames_;
  std::map<std::string, ModelNode> modelNodes_;
  std::map<std::string, Material> materials_;
  std::map<std::string, std::size_t> objectIndices_;
  std::uint64_t meshBytes_ = 0;  // of every mesh so far (facet/limits.hpp)
};

}  // namespace facet::io
