// SPDX-License-Identifier: MIT
// The precheck's Checker: one pass over the parsed JSON (precheck_document.cpp), then every
// entry's references and required members (precheck_references.cpp; the nodes and their trees
// in precheck_nodes.cpp) and every image and buffer URI (precheck_uris.cpp), each failure an
// InputError naming the field as a JSON path.
// precheck.cpp runs it (precheckDocument) after the GLB container's checks.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "gltf/precheck_rules.hpp"

namespace facet::gltf::precheck {

using Json = nlohmann::ordered_json;

inline constexpr std::size_t kQuotedLength = 60;

// A JSON value as a message quotes it: at most kQuotedLength characters.
inline std::string quoted(const Json& value) {
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > kQuotedLength) text = text.substr(0, kQuotedLength - 3) + "...";
  return text;
}

// A JSON path: at("", "nodes") is "nodes", at("nodes", 3) "nodes[3]".
inline std::string at(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}
inline std::string at(const std::string& prefix, std::size_t index) {
  return prefix + "[" + std::to_string(index) + "]";
}

// A JSON path built only when a message needs it, so that walking the document stays one step
// per value.
struct Path {
  const Path* parent = nullptr;
  std::string_view key;  // empty: `index` into an array
  std::size_t index = 0;

  std::string text() const {
    if (!parent) return std::string();
    const std::string prefix = parent->text();
    return key.empty() ? at(prefix, index) : at(prefix, key);
  }
};

class Checker {
 public:
  Checker(const std::string& source, const GltfLimits& limits, bool binary, std::size_t binLength,
          bool allowParent, std::vector<std::string>& warnings)
      : source_(source),
        limits_(limits),
        binary_(binary),
        binLength_(binLength),
        allowParent_(allowParent),
        warnings_(warnings) {}

  // True when `root` was amended for tinygltf (docs/GLTF.md, "Validation rules").
  bool check(Json& root);
  // The index accessors without a buffer view that the amended document gave one
  // (AmendedDocument).
  const std::vector<std::size_t>& viewlessIndices() const { return viewlessIndices_; }

 private:
  [[noreturn]] void fail(const std::string& field, const Json& value,
                         const std::string& why) const {
    throw InputError(source_, field, quoted(value), why);
  }

  // UNDEFINED_PROPERTY in a part Facet reads.
  [[noreturn]] void missing(const std::string& field) const {
    throw InputError(source_, field, "(missing)", "required");
  }

  static const Json* find(const Json& object, const char* key) {
    if (!object.is_object()) return nullptr;
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  void requireArray(const Json& value, const std::string& field) const {
    if (!value.is_array()) fail(field, value, "expected a JSON array [...]");
    if (value.size() > limits_.maxElements) {
      throw InputError(source_, field, std::to_string(value.size()) + " entries",
                       "more than the limit of " + std::to_string(limits_.maxElements));
    }
  }

  // A top-level array (empty when absent), each entry an object.
  const Json& arrayOf(const Json& root, const char* key) const {
    static const Json kEmpty = Json::array();
    const Json* value = find(root, key);
    if (!value) return kEmpty;
    requireArray(*value, key);
    for (std::size_t i = 0; i < value->size(); ++i) {
      if (!(*value)[i].is_object()) fail(at(key, i), (*value)[i], "expected a JSON object {...}");
    }
    return *value;
  }

  // The same, for the arrays whose entries an amendment may change.
  Json& mutableArray(Json& root, const char* key) {
    arrayOf(root, key);
    const auto it = root.find(key);
    if (it != root.end()) return *it;
    scratch_ = Json::array();
    return scratch_;
  }

  const Json& lights(const Json& root) const {
    static const Json kEmpty = Json::array();
    const Json* extensions = find(root, "extensions");
    const Json* punctual = extensions ? find(*extensions, "KHR_lights_punctual") : nullptr;
    const std::string field = "extensions.KHR_lights_punctual.lights";
    // UNDEFINED_PROPERTY: the extension's object at the root holds the lights.
    if (punctual && punctual->is_object() && !find(*punctual, "lights")) missing(field);
    const Json* list = punctual ? find(*punctual, "lights") : nullptr;
    if (!list) return kEmpty;
    requireArray(*list, field);
    for (std::size_t i = 0; i < list->size(); ++i) {
      if (!(*list)[i].is_object()) fail(at(field, i), (*list)[i], "expected a JSON object {...}");
    }
    return *list;
  }

  std::uint64_t unsignedInteger(const Json& value, const std::string& field) const {
    if (value.is_number_unsigned()) return value.get<std::uint64_t>();
    if (value.is_number_integer() && value.get<std::int64_t>() >= 0)
      return static_cast<std::uint64_t>(value.get<std::int64_t>());
    fail(field, value, "expected a non-negative integer");
  }

  // An index into the top-level array `target` (or the lights when target is "lights").
  void index(const Json& value, const std::string& field, const std::string& target) const {
    const std::size_t count = target == "lights" ? lightCount_ : counts_.at(target);
    index(value, field, target == "lights" ? std::string("KHR_lights_punctual.lights") : target,
          count);
  }
  void index(const Json& value, const std::string& field, const std::string& target,
             std::size_t count) const {
    const std::uint64_t i = unsignedInteger(value, field);
    if (i >= count && target == "KHR_lights_punctual.lights" && count == 0)
      fail(field, value,
           "no such light: the file has no lights (extensions.KHR_lights_punctual.lights at its "
           "top level is missing or empty)");
    if (i >= count) {
      // Textures, images and samplers in the words the texture table has always used.
      const std::string what = target == "textures"   ? "texture"
                               : target == "images"   ? "image"
                               : target == "samplers" ? "sampler"
                                                      : "entry in \"" + target + "\"";
      fail(field, value, "no such " + what + " (the file has " + std::to_string(count) + ")");
    }
  }
  void indexIfPresent(const Json& object, const char* key, const std::string& prefix,
                      const std::string& target) const {
    if (const Json* v = find(object, key)) index(*v, at(prefix, key), target);
  }

  void numbers(const Json& value, const std::string& field, std::size_t count) const {
    if (!value.is_array() || value.size() != count)
      fail(field, value, "expected " + std::to_string(count) + " numbers");
    for (const Json& x : value) {
      if (!x.is_number() || !std::isfinite(x.get<double>()))
        fail(field, value, "expected " + std::to_string(count) + " finite numbers");
    }
  }

  // One pass over the whole document (precheck_document.cpp).
  void declaredExtensions(const Json& root);
  void walk(Json& value, const Path& path, Kind kind);
  void walkExtensions(Json& extensions, const Path& path, Kind owner);
  void integer(Json& value, const Path& path);
  void report();

  // Each kind of entry (precheck_references.cpp; nodes: precheck_nodes.cpp).
  void checkAsset(const Json& root) const;
  void checkRequiredExtensions(const Json& root) const;
  void checkNode(const Json& node, const std::string& prefix);
  void checkNodeTrees(const Json& nodes, const Json& scenes) const;
  void checkMesh(const Json& mesh, const std::string& prefix);
  void checkTextureInfo(const Json& object, const char* key, const std::string& prefix) const;
  void checkMaterial(const Json& material, const std::string& prefix) const;
  void checkTexture(const Json& texture, const std::string& prefix) const;
  void checkCamera(const Json& camera, const std::string& prefix) const;
  void checkSkin(const Json& skin, const std::string& prefix) const;
  void checkAnimation(const Json& animation, const std::string& prefix) const;
  void checkAccessor(Json& accessor, const std::string& prefix, std::size_t self);
  void checkAccessorType(Json& accessor, const std::string& prefix, std::size_t self);
  void checkSparse(const Json& sparse, const std::string& field) const;
  void checkBufferView(const Json& view, const std::string& prefix,
                       const std::vector<std::uint64_t>& bufferLengths) const;
  void viewForViewlessIndices(Json& root);

  // Images and buffers: their URIs (precheck_uris.cpp).
  void checkImage(const Json& image, const std::string& prefix);
  std::uint64_t checkBuffer(Json& buffer, const std::string& prefix, std::size_t i, bool used);
  std::string plainDataUri(const std::string& text, std::size_t start, const std::string& field,
                           const Json& value) const;

  const std::string& source_;
  const GltfLimits& limits_;
  bool binary_;
  std::size_t binLength_;
  bool allowParent_;
  std::vector<std::string>& warnings_;
  std::map<std::string, std::size_t> counts_;
  std::size_t lightCount_ = 0;
  std::uint64_t totalBytes_ = 0;
  bool amended_ = false;
  Json scratch_;
  std::set<std::string> declared_;
  std::map<std::size_t, std::string> readBy_;  // accessor -> the first primitive field reading it
  std::set<std::size_t> readAsIndices_;
  std::vector<std::size_t> viewlessIndices_;
  std::vector<std::string> empty_, misplaced_, undeclared_, untyped_, noBase_, unusedBuffers_,
      matrixAndTrs_, nonTrsMatrix_, nonUnitRotation_, notes_;
};

}  // namespace facet::gltf::precheck
