#include "gltf/precheck.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string_view>

#include <nlohmann/json.hpp>

#include "facet/errors.hpp"
#include "facet/strict_json.hpp"
#include "gltf/uri_rules.hpp"

namespace facet::gltf {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;
constexpr std::size_t kQuotedLength = 60;

// Extensions that Facet implements; a file that requires any other one is refused, as the glTF
// specification asks.
const std::string_view kSupportedRequiredExtensions[] = {
    "KHR_lights_punctual",
    "KHR_materials_emissive_strength",
    "KHR_texture_transform",
    "KHR_mesh_quantization",
};

// Why a required extension that Facet lacks matters, for the ones real files require most.
std::string unsupportedExtensionReason(const std::string& name) {
  const std::string base = "a required extension that Facet does not implement";
  if (name == "KHR_draco_mesh_compression") return base + " (Draco-compressed meshes)";
  if (name == "EXT_meshopt_compression") return base + " (meshoptimizer-compressed buffers)";
  if (name == "KHR_texture_basisu") return base + " (KTX2 / Basis Universal textures)";
  if (name == "EXT_texture_webp") return base + " (WebP textures)";
  return base;
}

std::uint32_t readU32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

std::string quoted(const Json& value) {
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > kQuotedLength) text = text.substr(0, kQuotedLength - 3) + "...";
  return text;
}

std::string at(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}
std::string at(const std::string& prefix, std::size_t index) {
  return prefix + "[" + std::to_string(index) + "]";
}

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

  void check(const Json& root) {
    if (!root.is_object()) fail("(document)", root, "a glTF is one JSON object");
    checkAsset(root);
    checkRequiredExtensions(root);
    for (const char* key :
         {"accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials",
          "meshes", "nodes", "samplers", "scenes", "skins", "textures"}) {
      counts_[key] = arrayOf(root, key).size();
    }
    lightCount_ = lights(root).size();

    // From the top of the reference chain down, so that a broken file is reported where its
    // first broken reference is: scene -> nodes -> meshes -> accessors -> views -> buffers.
    if (const Json* scene = find(root, "scene")) index(*scene, "scene", "scenes");
    const Json& scenes = arrayOf(root, "scenes");
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      const std::string prefix = at("scenes", i);
      if (const Json* nodes = find(scenes[i], "nodes")) {
        requireArray(*nodes, at(prefix, "nodes"));
        for (std::size_t n = 0; n < nodes->size(); ++n)
          index((*nodes)[n], at(at(prefix, "nodes"), n), "nodes");
      }
    }
    const Json& nodes = arrayOf(root, "nodes");
    for (std::size_t i = 0; i < nodes.size(); ++i) checkNode(nodes[i], at("nodes", i));
    const Json& meshes = arrayOf(root, "meshes");
    for (std::size_t i = 0; i < meshes.size(); ++i) checkMesh(meshes[i], at("meshes", i));
    const Json& accessors = arrayOf(root, "accessors");
    for (std::size_t i = 0; i < accessors.size(); ++i)
      checkAccessor(accessors[i], at("accessors", i));
    const Json& images = arrayOf(root, "images");
    for (std::size_t i = 0; i < images.size(); ++i) {
      if (const Json* view = find(images[i], "bufferView"))
        index(*view, at(at("images", i), "bufferView"), "bufferViews");
    }
    const Json& buffers = arrayOf(root, "buffers");
    std::vector<std::uint64_t> bufferLengths;
    for (std::size_t i = 0; i < buffers.size(); ++i)
      bufferLengths.push_back(checkBuffer(buffers[i], at("buffers", i), i));
    const Json& views = arrayOf(root, "bufferViews");
    for (std::size_t i = 0; i < views.size(); ++i)
      checkBufferView(views[i], at("bufferViews", i), bufferLengths);
  }

 private:
  [[noreturn]] void fail(const std::string& field, const Json& value,
                         const std::string& why) const {
    throw InputError(source_, field, quoted(value), why);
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

  const Json& lights(const Json& root) const {
    static const Json kEmpty = Json::array();
    const Json* extensions = find(root, "extensions");
    const Json* punctual = extensions ? find(*extensions, "KHR_lights_punctual") : nullptr;
    const Json* list = punctual ? find(*punctual, "lights") : nullptr;
    if (!list) return kEmpty;
    const std::string field = "extensions.KHR_lights_punctual.lights";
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
    const std::uint64_t i = unsignedInteger(value, field);
    const std::size_t count = target == "lights" ? lightCount_ : counts_.at(target);
    if (i >= count) {
      fail(field, value,
           "no such entry in \"" +
               (target == "lights" ? std::string("KHR_lights_punctual.lights") : target) +
               "\" (the file has " + std::to_string(count) + ")");
    }
  }

  void numbers(const Json& value, const std::string& field, std::size_t count) const {
    if (!value.is_array() || value.size() != count)
      fail(field, value, "expected " + std::to_string(count) + " numbers");
    for (const Json& x : value) {
      if (!x.is_number() || !std::isfinite(x.get<double>()))
        fail(field, value, "expected " + std::to_string(count) + " finite numbers");
    }
  }

  void checkAsset(const Json& root) const {
    const Json* asset = find(root, "asset");
    if (!asset) throw InputError(source_, "asset", "(missing)", "a glTF needs its \"asset\"");
    if (!asset->is_object()) fail("asset", *asset, "expected a JSON object {...}");
    const Json* version = find(*asset, "version");
    if (!version) {
      throw InputError(source_, "asset.version", "(missing)", "a glTF needs its version (2.0)");
    }
    if (!version->is_string() || version->get_ref<const std::string&>().rfind("2.", 0) != 0) {
      fail("asset.version", *version, "only glTF 2.x is supported");
    }
    if (const Json* minimum = find(*asset, "minVersion")) {
      if (!minimum->is_string() || minimum->get_ref<const std::string&>() != "2.0")
        fail("asset.minVersion", *minimum, "this reader implements glTF 2.0");
    }
  }

  void checkRequiredExtensions(const Json& root) const {
    const Json* required = find(root, "extensionsRequired");
    if (!required) return;
    requireArray(*required, "extensionsRequired");
    for (std::size_t i = 0; i < required->size(); ++i) {
      const Json& name = (*required)[i];
      const std::string field = at("extensionsRequired", i);
      if (!name.is_string()) fail(field, name, "expected an extension name");
      const std::string& text = name.get_ref<const std::string&>();
      if (std::find(std::begin(kSupportedRequiredExtensions),
                    std::end(kSupportedRequiredExtensions),
                    text) == std::end(kSupportedRequiredExtensions)) {
        fail(field, name, unsupportedExtensionReason(text));
      }
    }
  }

  void checkNode(const Json& node, const std::string& prefix) const {
    if (const Json* children = find(node, "children")) {
      requireArray(*children, at(prefix, "children"));
      for (std::size_t c = 0; c < children->size(); ++c)
        index((*children)[c], at(at(prefix, "children"), c), "nodes");
    }
    if (const Json* v = find(node, "mesh")) index(*v, at(prefix, "mesh"), "meshes");
    if (const Json* v = find(node, "camera")) index(*v, at(prefix, "camera"), "cameras");
    if (const Json* v = find(node, "skin")) index(*v, at(prefix, "skin"), "skins");
    if (const Json* v = find(node, "matrix")) numbers(*v, at(prefix, "matrix"), 16);
    if (const Json* v = find(node, "translation")) numbers(*v, at(prefix, "translation"), 3);
    if (const Json* v = find(node, "rotation")) numbers(*v, at(prefix, "rotation"), 4);
    if (const Json* v = find(node, "scale")) numbers(*v, at(prefix, "scale"), 3);
    if (const Json* extensions = find(node, "extensions")) {
      if (const Json* punctual = find(*extensions, "KHR_lights_punctual")) {
        const std::string field = at(prefix, "extensions.KHR_lights_punctual.light");
        const Json* light = find(*punctual, "light");
        if (!light) throw InputError(source_, field, "(missing)", "the node's light is required");
        index(*light, field, "lights");
      }
    }
  }

  void checkMesh(const Json& mesh, const std::string& prefix) const {
    const Json* primitives = find(mesh, "primitives");
    const std::string field = at(prefix, "primitives");
    if (!primitives) throw InputError(source_, field, "(missing)", "a mesh needs primitives");
    requireArray(*primitives, field);
    if (primitives->empty()) fail(field, *primitives, "a mesh needs at least one primitive");
    for (std::size_t p = 0; p < primitives->size(); ++p) {
      const Json& primitive = (*primitives)[p];
      const std::string pre = at(field, p);
      if (!primitive.is_object()) fail(pre, primitive, "expected a JSON object {...}");
      const Json* attributes = find(primitive, "attributes");
      if (!attributes || !attributes->is_object()) {
        throw InputError(source_, at(pre, "attributes"),
                         attributes ? quoted(*attributes) : "(missing)",
                         "a primitive needs its attributes {\"POSITION\": ...}");
      }
      for (const auto& [name, accessor] : attributes->items())
        index(accessor, at(at(pre, "attributes"), name), "accessors");
      if (const Json* v = find(primitive, "indices")) index(*v, at(pre, "indices"), "accessors");
      if (const Json* v = find(primitive, "material")) index(*v, at(pre, "material"), "materials");
      if (const Json* v = find(primitive, "mode")) {
        if (unsignedInteger(*v, at(pre, "mode")) > 6)
          fail(at(pre, "mode"), *v, "not a glTF primitive mode (0 to 6)");
      }
    }
  }

  void checkAccessor(const Json& accessor, const std::string& prefix) const {
    if (const Json* v = find(accessor, "bufferView"))
      index(*v, at(prefix, "bufferView"), "bufferViews");
    if (const Json* v = find(accessor, "byteOffset")) unsignedInteger(*v, at(prefix, "byteOffset"));
    const Json* count = find(accessor, "count");
    if (!count) throw InputError(source_, at(prefix, "count"), "(missing)", "required");
    if (unsignedInteger(*count, at(prefix, "count")) == 0)
      fail(at(prefix, "count"), *count, "must be at least 1");
    const Json* type = find(accessor, "componentType");
    if (!type) throw InputError(source_, at(prefix, "componentType"), "(missing)", "required");
    const std::uint64_t component = unsignedInteger(*type, at(prefix, "componentType"));
    if (component < 5120 || component > 5126 || component == 5124) {
      fail(at(prefix, "componentType"), *type, "not a glTF component type");
    }
  }

  std::uint64_t checkBuffer(const Json& buffer, const std::string& prefix, std::size_t i) {
    const Json* lengthValue = find(buffer, "byteLength");
    if (!lengthValue) throw InputError(source_, at(prefix, "byteLength"), "(missing)", "required");
    const std::uint64_t length = unsignedInteger(*lengthValue, at(prefix, "byteLength"));
    if (length == 0) fail(at(prefix, "byteLength"), *lengthValue, "must be at least 1");
    if (length > limits_.maxFileBytes)
      fail(at(prefix, "byteLength"), *lengthValue,
           "over the limit of " + std::to_string(limits_.maxFileBytes) + " bytes a buffer");
    totalBytes_ += length;
    if (totalBytes_ > limits_.maxTotalBufferBytes)
      fail(at(prefix, "byteLength"), *lengthValue,
           "the buffers together exceed the limit of " +
               std::to_string(limits_.maxTotalBufferBytes) + " bytes");
    const Json* uri = find(buffer, "uri");
    if (!uri) {
      if (!binary_ || i != 0) {
        throw InputError(source_, at(prefix, "uri"), "(missing)",
                         "a buffer needs a uri (only the first buffer of a .glb is its BIN chunk)");
      }
      if (binLength_ == 0) {
        fail(at(prefix, "byteLength"), *lengthValue, "the .glb has no BIN chunk for this buffer");
      }
      if (length > binLength_) {
        fail(at(prefix, "byteLength"), *lengthValue,
             "longer than the .glb's BIN chunk (" + std::to_string(binLength_) + " bytes)");
      }
      return length;
    }
    if (!uri->is_string()) fail(at(prefix, "uri"), *uri, "expected a string");
    const std::string& text = uri->get_ref<const std::string&>();
    if (isEmbeddedBufferUri(text)) return length;
    if (const auto problem = uriProblem(percentDecode(text), allowParent_))
      fail(at(prefix, "uri"), *uri, *problem);
    return length;
  }

  void checkBufferView(const Json& view, const std::string& prefix,
                       const std::vector<std::uint64_t>& bufferLengths) const {
    const Json* buffer = find(view, "buffer");
    if (!buffer) throw InputError(source_, at(prefix, "buffer"), "(missing)", "required");
    index(*buffer, at(prefix, "buffer"), "buffers");
    const std::uint64_t bufferLength = bufferLengths[buffer->get<std::size_t>()];
    std::uint64_t offset = 0;
    if (const Json* v = find(view, "byteOffset"))
      offset = unsignedInteger(*v, at(prefix, "byteOffset"));
    const Json* lengthValue = find(view, "byteLength");
    if (!lengthValue) throw InputError(source_, at(prefix, "byteLength"), "(missing)", "required");
    const std::uint64_t length = unsignedInteger(*lengthValue, at(prefix, "byteLength"));
    if (length == 0) fail(at(prefix, "byteLength"), *lengthValue, "must be at least 1");
    if (offset > bufferLength || length > bufferLength - offset) {
      throw InputError(source_, prefix,
                       "bytes " + std::to_string(offset) + " + " + std::to_string(length),
                       "past the end of buffer " + std::to_string(buffer->get<std::size_t>()) +
                           " (" + std::to_string(bufferLength) + " bytes)");
    }
    if (const Json* v = find(view, "byteStride")) {
      const std::uint64_t stride = unsignedInteger(*v, at(prefix, "byteStride"));
      if (stride < 4 || stride > 252 || stride % 4 != 0)
        fail(at(prefix, "byteStride"), *v, "must be a multiple of 4 in [4, 252]");
    }
  }

  const std::string& source_;
  const GltfLimits& limits_;
  bool binary_;
  std::size_t binLength_;
  bool allowParent_;
  std::vector<std::string>& warnings_;
  std::map<std::string, std::size_t> counts_;
  std::size_t lightCount_ = 0;
  std::uint64_t totalBytes_ = 0;
};

}  // namespace

bool looksLikeGlb(const std::uint8_t* bytes, std::size_t size) {
  return size >= 4 && readU32(bytes) == kGlbMagic;
}

GlbLayout checkGlb(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  if (size < 20) {
    throw InputError(source, "GLB header", std::to_string(size) + " bytes",
                     "too short for a .glb (a header and a JSON chunk need 20 bytes)");
  }
  const std::uint32_t version = readU32(bytes + 4);
  if (version != 2) {
    throw InputError(source, "GLB header.version", std::to_string(version), "only GLB version 2");
  }
  GlbLayout layout;
  layout.length = readU32(bytes + 8);
  if (layout.length > size) {
    throw InputError(
        source, "GLB header.length", std::to_string(layout.length),
        "longer than the file (" + std::to_string(size) + " bytes): the file is truncated");
  }
  if (layout.length < 20) {
    throw InputError(source, "GLB header.length", std::to_string(layout.length),
                     "too short for a header and a JSON chunk");
  }
  const std::uint64_t jsonLength = readU32(bytes + 12);
  if (readU32(bytes + 16) != kChunkJson) {
    throw InputError(source, "GLB chunk 0", "type " + std::to_string(readU32(bytes + 16)),
                     "the first chunk must be JSON");
  }
  if (jsonLength == 0 || 20 + jsonLength > layout.length) {
    throw InputError(source, "GLB chunk 0.length", std::to_string(jsonLength),
                     "the JSON chunk must fit in the GLB's " + std::to_string(layout.length) +
                         " bytes and not be empty");
  }
  layout.jsonOffset = 20;
  layout.jsonLength = static_cast<std::size_t>(jsonLength);
  const std::uint64_t binHeader = 20 + jsonLength;
  if (binHeader < layout.length) {
    if (binHeader % 4 != 0) {
      throw InputError(source, "GLB chunk 0.length", std::to_string(jsonLength),
                       "chunks must start on a 4-byte boundary");
    }
    if (binHeader + 8 > layout.length) {
      throw InputError(source, "GLB chunk 1", std::to_string(layout.length - binHeader) + " bytes",
                       "too short for a chunk header (8 bytes)");
    }
    const std::uint64_t binLength = readU32(bytes + binHeader);
    const std::uint32_t binType = readU32(bytes + binHeader + 4);
    if (binType != kChunkBin) {
      throw InputError(source, "GLB chunk 1", "type " + std::to_string(binType),
                       "the second chunk must be BIN");
    }
    if (binLength == 0 || binLength % 4 != 0 || binHeader + 8 + binLength > layout.length) {
      throw InputError(source, "GLB chunk 1.length", std::to_string(binLength),
                       "the BIN chunk must be non-empty, a multiple of 4 bytes, and fit in the "
                       "GLB's " +
                           std::to_string(layout.length) + " bytes");
    }
    layout.binLength = static_cast<std::size_t>(binLength);
  }
  return layout;
}

void precheckDocument(const char* json, std::size_t length, const std::string& source,
                      const GltfLimits& limits, bool binary, std::size_t binLength,
                      bool allowParentSegments, std::vector<std::string>& warnings,
                      std::size_t* jsonValues) {
  Json root;
  try {
    root =
        parseJsonDocument(std::string_view(json, length), source, limits.maxJsonDepth, jsonValues);
  } catch (const JsonTooDeep& e) {
    throw InputError(source, "(document)", "(nested " + std::to_string(e.depth()) + " deep)",
                     "JSON nested deeper than " + std::to_string(e.limit()) + " levels");
  } catch (const Json::exception& e) {
    std::string why = e.what();
    if (const auto bracket = why.find("] ");
        why.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
      why = why.substr(bracket + 2);
    throw InputError(source, "(document)", binary ? "JSON chunk" : "JSON", "invalid JSON: " + why);
  }
  Checker(source, limits, binary, binLength, allowParentSegments, warnings).check(root);
}

}  // namespace facet::gltf
