#include "gltf/precheck.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <set>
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

// Members whose schema type is an integer (glTF 2.0's core and the extensions Facet reads): a
// number written 1.0 is read as 1 (JSON has one number type, and the validator accepts it),
// a fraction is refused naming the field.
bool isIntegerMember(std::string_view key) {
  static const std::string_view kMembers[] = {
      "buffer",     "bufferView", "byteLength",    "byteOffset",
      "byteStride", "camera",     "componentType", "count",
      "index",      "indices",    "input",         "inverseBindMatrices",
      "light",      "magFilter",  "material",      "mesh",
      "minFilter",  "mode",       "node",          "output",
      "sampler",    "scene",      "skeleton",      "skin",
      "source",     "target",     "texCoord",      "wrapS",
      "wrapT"};
  return std::find(std::begin(kMembers), std::end(kMembers), key) != std::end(kMembers);
}

// Arrays of indices.
bool isIntegerArray(std::string_view key) {
  return key == "children" || key == "nodes" || key == "joints";
}

// Where an object sits in the document, as far as the checks below need to know.
enum class Kind {
  Root,
  Node,
  Material,
  PbrMetallicRoughness,
  TextureInfo,
  Mesh,
  Primitive,
  Texture,
  Buffer,
  BufferView,
  IndexMap,  // attributes and morph targets: every member an accessor index
  Other,
};

Kind entryKind(std::string_view topLevelArray) {
  if (topLevelArray == "nodes") return Kind::Node;
  if (topLevelArray == "materials") return Kind::Material;
  if (topLevelArray == "meshes") return Kind::Mesh;
  if (topLevelArray == "textures") return Kind::Texture;
  if (topLevelArray == "buffers") return Kind::Buffer;
  if (topLevelArray == "bufferViews") return Kind::BufferView;
  return Kind::Other;
}

Kind memberKind(Kind owner, std::string_view key) {
  if (key == "attributes") return Kind::IndexMap;
  if (owner == Kind::Material && key == "pbrMetallicRoughness") return Kind::PbrMetallicRoughness;
  if (owner == Kind::Material &&
      (key == "normalTexture" || key == "occlusionTexture" || key == "emissiveTexture"))
    return Kind::TextureInfo;
  if (owner == Kind::PbrMetallicRoughness &&
      (key == "baseColorTexture" || key == "metallicRoughnessTexture"))
    return Kind::TextureInfo;
  return Kind::Other;
}

Kind elementKind(Kind owner, std::string_view key) {
  if (owner == Kind::Root) return entryKind(key);
  if (owner == Kind::Mesh && key == "primitives") return Kind::Primitive;
  if (owner == Kind::Primitive && key == "targets") return Kind::IndexMap;
  return Kind::Other;
}

// The objects an extension Facet knows of may extend (its specification's "extends"); an
// extension object elsewhere is the validator's UNEXPECTED_EXTENSION_OBJECT. Nothing for an
// extension Facet does not know.
std::optional<std::vector<Kind>> extensionPlaces(std::string_view name) {
  using V = std::vector<Kind>;
  if (name == "KHR_lights_punctual") return V{Kind::Root, Kind::Node};
  if (name == "KHR_texture_transform") return V{Kind::TextureInfo};
  if (name == "KHR_mesh_quantization") return V{};
  if (name == "KHR_draco_mesh_compression") return V{Kind::Primitive};
  if (name == "KHR_texture_basisu" || name == "EXT_texture_webp") return V{Kind::Texture};
  if (name == "EXT_meshopt_compression") return V{Kind::Buffer, Kind::BufferView};
  if (name.rfind("KHR_materials_", 0) == 0) return V{Kind::Material};
  return std::nullopt;
}

const std::string_view kAccessorTypes[] = {"SCALAR", "VEC2", "VEC3", "VEC4",
                                           "MAT2",   "MAT3", "MAT4"};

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

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Why a URI is not one (RFC 3986), as far as it matters to Facet: a '%' must start an escape
// of two hexadecimal digits (tinygltf would read "%zz" as a NUL byte).
std::optional<std::string> uriSyntaxProblem(const std::string& uri) {
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') continue;
    if (i + 2 >= uri.size() || hexDigit(uri[i + 1]) < 0 || hexDigit(uri[i + 2]) < 0)
      return "not a valid URI: '%' at character " + std::to_string(i) +
             " must be followed by two hexadecimal digits";
    i += 2;
  }
  return std::nullopt;
}

std::string base64Encode(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto byte = [&](std::size_t k) {
      return k < bytes.size() ? static_cast<unsigned>(static_cast<unsigned char>(bytes[k])) : 0u;
    };
    const unsigned n = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

// The buffer data URIs without ";base64" that glTF allows (RFC 2397: the data percent-encoded).
const std::string_view kPlainBufferUris[] = {"data:application/gltf-buffer,",
                                             "data:application/octet-stream,"};

// One warning listing up to eight paths.
std::string listed(const std::vector<std::string>& paths) {
  std::string text;
  for (std::size_t i = 0; i < paths.size() && i < 8; ++i) text += (i ? ", " : "") + paths[i];
  if (paths.size() > 8) text += " and " + std::to_string(paths.size() - 8) + " more";
  return text;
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

  // True when `root` was amended for tinygltf (docs/GLTF.md, "Validation rules").
  bool check(Json& root) {
    if (!root.is_object()) fail("(document)", root, "a glTF is one JSON object");
    checkAsset(root);
    checkRequiredExtensions(root);
    declaredExtensions(root);
    walk(root, Path{}, Kind::Root);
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
    const Json& materials = arrayOf(root, "materials");
    for (std::size_t i = 0; i < materials.size(); ++i)
      checkMaterial(materials[i], at("materials", i));
    const Json& textures = arrayOf(root, "textures");
    for (std::size_t i = 0; i < textures.size(); ++i) checkTexture(textures[i], at("textures", i));
    const Json& cameras = arrayOf(root, "cameras");
    for (std::size_t i = 0; i < cameras.size(); ++i) checkCamera(cameras[i], at("cameras", i));
    const Json& lightList = lights(root);
    for (std::size_t i = 0; i < lightList.size(); ++i) {
      if (!find(lightList[i], "type"))
        missing(at(at("extensions.KHR_lights_punctual.lights", i), "type"));
    }
    const Json& skins = arrayOf(root, "skins");
    for (std::size_t i = 0; i < skins.size(); ++i) checkSkin(skins[i], at("skins", i));
    const Json& animations = arrayOf(root, "animations");
    for (std::size_t i = 0; i < animations.size(); ++i)
      checkAnimation(animations[i], at("animations", i));
    Json& accessors = mutableArray(root, "accessors");
    for (std::size_t i = 0; i < accessors.size(); ++i)
      checkAccessor(accessors[i], at("accessors", i), i);
    const Json& images = arrayOf(root, "images");
    for (std::size_t i = 0; i < images.size(); ++i) checkImage(images[i], at("images", i));
    Json& buffers = mutableArray(root, "buffers");
    const Json& views = arrayOf(root, "bufferViews");
    std::vector<char> used(buffers.size(), 0);
    for (const Json& view : views) {
      const Json* buffer = find(view, "buffer");
      if (buffer && buffer->is_number_unsigned() && buffer->get<std::uint64_t>() < used.size())
        used[buffer->get<std::size_t>()] = 1;
    }
    std::vector<std::uint64_t> bufferLengths;
    for (std::size_t i = 0; i < buffers.size(); ++i)
      bufferLengths.push_back(checkBuffer(buffers[i], at("buffers", i), i, used[i] != 0));
    for (std::size_t i = 0; i < views.size(); ++i)
      checkBufferView(views[i], at("bufferViews", i), bufferLengths);
    report();
    return amended_;
  }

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
    const std::size_t count = target == "lights" ? lightCount_ : counts_.at(target);
    index(value, field, target == "lights" ? std::string("KHR_lights_punctual.lights") : target,
          count);
  }
  void index(const Json& value, const std::string& field, const std::string& target,
             std::size_t count) const {
    const std::uint64_t i = unsignedInteger(value, field);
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

  // ---- One pass over the whole document ---------------------------------------------------

  void declaredExtensions(const Json& root) {
    const Json* used = find(root, "extensionsUsed");
    if (!used) return;
    requireArray(*used, "extensionsUsed");
    for (const Json& name : *used)
      if (name.is_string()) declared_.insert(name.get<std::string>());
  }

  // Every value outside "extras" and outside extensions Facet does not know, once: integers
  // written as 1.0 are made integers, empty arrays and objects that need members are noted
  // (EMPTY_ENTITY), and so are extension objects where their specification puts none.
  void walk(Json& value, const Path& path, Kind kind) {
    if (!value.is_object()) return;
    if (value.empty() && kind == Kind::IndexMap) empty_.push_back(path.text());
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string& key = it.key();
      Json& member = it.value();
      const Path child{&path, key, 0};
      if (key == "extras") continue;
      if (key == "extensions") {
        walkExtensions(member, child, kind);
      } else if (member.is_number()) {
        if (kind == Kind::IndexMap || isIntegerMember(key)) integer(member, child);
      } else if (member.is_array()) {
        if (member.empty()) empty_.push_back(child.text());
        const Kind elements = elementKind(kind, key);
        const bool integers = isIntegerArray(key);
        for (std::size_t i = 0; i < member.size(); ++i) {
          const Path element{&child, {}, i};
          if (integers && member[i].is_number())
            integer(member[i], element);
          else
            walk(member[i], element, elements);
        }
      } else if (member.is_object()) {
        walk(member, child, memberKind(kind, key));
      }
    }
  }

  void walkExtensions(Json& extensions, const Path& path, Kind owner) {
    if (!extensions.is_object()) return;
    if (extensions.empty()) empty_.push_back(path.text());
    for (auto it = extensions.begin(); it != extensions.end(); ++it) {
      const std::string& name = it.key();
      const Path child{&path, name, 0};
      if (!declared_.count(name)) undeclared_.push_back(child.text());
      const auto places = extensionPlaces(name);
      if (!places) continue;  // an extension Facet does not know: its members are its own
      if (std::find(places->begin(), places->end(), owner) == places->end())
        misplaced_.push_back(child.text());
      walk(it.value(), child, Kind::Other);
    }
  }

  void integer(Json& value, const Path& path) {
    if (value.is_number_integer()) return;
    const double x = value.get<double>();
    // Past 2^53 a double is no exact integer: the field's own check refuses it.
    if (!std::isfinite(x) || std::abs(x) > 9007199254740992.0) return;
    if (x != std::floor(x)) fail(path.text(), value, "expected an integer");
    if (x < 0.0)
      value = static_cast<std::int64_t>(x);
    else
      value = static_cast<std::uint64_t>(x);
    amended_ = true;
  }

  void report() {
    if (!empty_.empty())
      warnings_.push_back(source_ + ": empty (glTF requires members; ignored): " + listed(empty_));
    if (!misplaced_.empty())
      warnings_.push_back(source_ +
                          ": extensions where their specification defines none (ignored there): " +
                          listed(misplaced_));
    if (!undeclared_.empty())
      warnings_.push_back(source_ +
                          ": extensions not declared in extensionsUsed: " + listed(undeclared_));
    if (!untyped_.empty())
      warnings_.push_back(
          source_ +
          ": accessors without a glTF type that no primitive reads (ignored): " + listed(untyped_));
    if (!noBase_.empty())
      warnings_.push_back(source_ +
                          ": morph target attributes without a base attribute in their primitive "
                          "(morph targets are ignored): " +
                          listed(noBase_));
    if (!unusedBuffers_.empty())
      warnings_.push_back(source_ + ": buffers without a uri that no buffer view uses (ignored): " +
                          listed(unusedBuffers_));
    for (const std::string& text : notes_) warnings_.push_back(source_ + ": " + text);
  }

  // ---- Each kind of entry ------------------------------------------------------------------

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
        fail("asset.minVersion", *minimum,
             "this reader implements glTF 2.0 (a file that needs a later version is refused)");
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
    indexIfPresent(node, "mesh", prefix, "meshes");
    indexIfPresent(node, "camera", prefix, "cameras");
    indexIfPresent(node, "skin", prefix, "skins");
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

  void checkMesh(const Json& mesh, const std::string& prefix) {
    const Json* primitives = find(mesh, "primitives");
    const std::string field = at(prefix, "primitives");
    if (!primitives) throw InputError(source_, field, "(missing)", "a mesh needs primitives");
    requireArray(*primitives, field);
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
      for (const auto& [name, accessor] : attributes->items()) {
        const std::string attributeField = at(at(pre, "attributes"), name);
        index(accessor, attributeField, "accessors");
        readBy_.try_emplace(accessor.get<std::size_t>(), attributeField);
      }
      if (const Json* v = find(primitive, "indices")) {
        index(*v, at(pre, "indices"), "accessors");
        readBy_.try_emplace(v->get<std::size_t>(), at(pre, "indices"));
      }
      indexIfPresent(primitive, "material", pre, "materials");
      if (const Json* v = find(primitive, "mode")) {
        if (unsignedInteger(*v, at(pre, "mode")) > 6)
          fail(at(pre, "mode"), *v, "not a glTF primitive mode (0 to 6)");
      }
      if (const Json* targets = find(primitive, "targets")) {
        requireArray(*targets, at(pre, "targets"));
        for (std::size_t t = 0; t < targets->size(); ++t) {
          const std::string targetField = at(at(pre, "targets"), t);
          const Json& target = (*targets)[t];
          if (!target.is_object()) fail(targetField, target, "expected a JSON object {...}");
          for (const auto& [name, accessor] : target.items()) {
            index(accessor, at(targetField, name), "accessors");
            if (!attributes->contains(name)) noBase_.push_back(at(targetField, name));
          }
        }
      }
    }
  }

  // A textureInfo: its texture must exist.
  void checkTextureInfo(const Json& object, const char* key, const std::string& prefix) const {
    const Json* info = find(object, key);
    if (!info) return;
    const std::string field = at(prefix, key);
    if (!info->is_object()) fail(field, *info, "expected a JSON object {...}");
    const Json* texture = find(*info, "index");
    if (!texture) missing(at(field, "index"));
    index(*texture, at(field, "index"), "textures");
  }

  void checkMaterial(const Json& material, const std::string& prefix) const {
    if (const Json* pbr = find(material, "pbrMetallicRoughness")) {
      const std::string field = at(prefix, "pbrMetallicRoughness");
      checkTextureInfo(*pbr, "baseColorTexture", field);
      checkTextureInfo(*pbr, "metallicRoughnessTexture", field);
    }
    for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"})
      checkTextureInfo(material, key, prefix);
  }

  void checkTexture(const Json& texture, const std::string& prefix) const {
    indexIfPresent(texture, "source", prefix, "images");
    indexIfPresent(texture, "sampler", prefix, "samplers");
    if (const Json* extensions = find(texture, "extensions")) {
      for (const char* name : {"KHR_texture_basisu", "EXT_texture_webp"}) {
        if (const Json* extension = find(*extensions, name))
          indexIfPresent(*extension, "source", at(at(prefix, "extensions"), name), "images");
      }
    }
  }

  void checkCamera(const Json& camera, const std::string& prefix) const {
    const Json* type = find(camera, "type");
    if (!type) missing(at(prefix, "type"));
    if (!type->is_string()) return;  // the loader names a type it does not know
    const std::string& name = type->get_ref<const std::string&>();
    if (name != "perspective" && name != "orthographic") return;
    const Json* projection = find(camera, name.c_str());
    const std::string field = at(prefix, name);
    // UNSATISFIED_DEPENDENCY: the type names the member that must be there.
    if (!projection)
      throw InputError(source_, field, "(missing)", "required by type \"" + name + "\"");
    const auto required = name == "perspective"
                              ? std::vector<const char*>{"yfov", "znear"}
                              : std::vector<const char*>{"xmag", "ymag", "zfar", "znear"};
    for (const char* key : required)
      if (!find(*projection, key)) missing(at(field, key));
  }

  // Skins and animations are not drawn, but tinygltf refuses them without their required
  // members, and a broken index is a broken file.
  void checkSkin(const Json& skin, const std::string& prefix) const {
    const Json* joints = find(skin, "joints");
    if (!joints) missing(at(prefix, "joints"));
    requireArray(*joints, at(prefix, "joints"));
    for (std::size_t j = 0; j < joints->size(); ++j)
      index((*joints)[j], at(at(prefix, "joints"), j), "nodes");
    indexIfPresent(skin, "skeleton", prefix, "nodes");
    indexIfPresent(skin, "inverseBindMatrices", prefix, "accessors");
  }

  void checkAnimation(const Json& animation, const std::string& prefix) const {
    const Json* samplers = find(animation, "samplers");
    if (!samplers) missing(at(prefix, "samplers"));
    requireArray(*samplers, at(prefix, "samplers"));
    for (std::size_t s = 0; s < samplers->size(); ++s) {
      const std::string field = at(at(prefix, "samplers"), s);
      for (const char* key : {"input", "output"}) {
        const Json* v = find((*samplers)[s], key);
        if (!v) missing(at(field, key));
        index(*v, at(field, key), "accessors");
      }
    }
    const Json* channels = find(animation, "channels");
    if (!channels) missing(at(prefix, "channels"));
    requireArray(*channels, at(prefix, "channels"));
    for (std::size_t c = 0; c < channels->size(); ++c) {
      const std::string field = at(at(prefix, "channels"), c);
      const Json& channel = (*channels)[c];
      const Json* sampler = find(channel, "sampler");
      if (!sampler) missing(at(field, "sampler"));
      index(*sampler, at(field, "sampler"), at(prefix, "samplers"), samplers->size());
      const Json* target = find(channel, "target");
      if (!target) missing(at(field, "target"));
      indexIfPresent(*target, "node", at(field, "target"), "nodes");
      if (!find(*target, "path")) missing(at(at(field, "target"), "path"));
    }
  }

  void checkAccessor(Json& accessor, const std::string& prefix, std::size_t self) {
    const Json* view = find(accessor, "bufferView");
    if (view) index(*view, at(prefix, "bufferView"), "bufferViews");
    if (const Json* v = find(accessor, "byteOffset")) {
      unsignedInteger(*v, at(prefix, "byteOffset"));
      // UNSATISFIED_DEPENDENCY: an offset into no buffer view (the elements would be zeros).
      if (!view) fail(at(prefix, "byteOffset"), *v, "given without a bufferView to offset into");
    }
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
    checkAccessorType(accessor, prefix, self);
    if (const Json* sparse = find(accessor, "sparse")) checkSparse(*sparse, at(prefix, "sparse"));
  }

  // An accessor type glTF does not define is refused where a primitive reads the accessor;
  // elsewhere (morph targets, skins, animations, nothing) it is noted and made SCALAR for
  // tinygltf, which refuses any file with one.
  void checkAccessorType(Json& accessor, const std::string& prefix, std::size_t self) {
    const Json* type = find(accessor, "type");
    const bool known = type && type->is_string() &&
                       std::find(std::begin(kAccessorTypes), std::end(kAccessorTypes),
                                 type->get_ref<const std::string&>()) != std::end(kAccessorTypes);
    if (known) return;
    const std::string field = at(prefix, "type");
    if (const auto reader = readBy_.find(self); reader != readBy_.end()) {
      throw InputError(source_, field, type ? quoted(*type) : "(missing)",
                       "not a glTF accessor type (SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3, MAT4), "
                       "and " +
                           reader->second + " reads it");
    }
    untyped_.push_back(field + " = " + (type ? quoted(*type) : "(missing)"));
    accessor["type"] = "SCALAR";
    amended_ = true;
  }

  void checkSparse(const Json& sparse, const std::string& field) const {
    if (!sparse.is_object()) fail(field, sparse, "expected a JSON object {...}");
    for (const char* key : {"count", "indices", "values"})
      if (!find(sparse, key)) missing(at(field, key));
    for (const char* key : {"indices", "values"}) {
      const Json& part = *find(sparse, key);
      const std::string partField = at(field, key);
      if (!part.is_object()) fail(partField, part, "expected a JSON object {...}");
      const Json* view = find(part, "bufferView");
      if (!view) missing(at(partField, "bufferView"));
      index(*view, at(partField, "bufferView"), "bufferViews");
    }
    if (!find(*find(sparse, "indices"), "componentType"))
      missing(at(at(field, "indices"), "componentType"));
  }

  void checkImage(const Json& image, const std::string& prefix) {
    const Json* view = find(image, "bufferView");
    if (view) {
      index(*view, at(prefix, "bufferView"), "bufferViews");
      // UNSATISFIED_DEPENDENCY: mimeType is required with a bufferView; the bytes decide.
      if (!find(image, "mimeType"))
        notes_.push_back(at(prefix, "mimeType") +
                         " is missing (glTF requires it with a bufferView): the image's bytes "
                         "decide its type");
    }
    if (const Json* uri = find(image, "uri"); uri && uri->is_string()) {
      const std::string& text = uri->get_ref<const std::string&>();
      if (text.rfind("data:", 0) != 0) {
        if (const auto problem = uriSyntaxProblem(text)) fail(at(prefix, "uri"), *uri, *problem);
      }
    }
  }

  std::uint64_t checkBuffer(Json& buffer, const std::string& prefix, std::size_t i, bool used) {
    const Json* lengthValue = find(buffer, "byteLength");
    if (!lengthValue) throw InputError(source_, at(prefix, "byteLength"), "(missing)", "required");
    const std::uint64_t length = unsignedInteger(*lengthValue, at(prefix, "byteLength"));
    if (length == 0) fail(at(prefix, "byteLength"), *lengthValue, "must be at least 1");
    if (length > limits_.maxFileBytes)
      fail(at(prefix, "byteLength"), *lengthValue,
           "over the limit of " + std::to_string(limits_.maxFileBytes) + " bytes a buffer");
    const Json* uri = find(buffer, "uri");
    if (!uri && !(binary_ && i == 0) && !used) {
      // Nothing reads it, and tinygltf refuses a buffer without a uri outside a .glb: it is
      // given one zero byte instead.
      unusedBuffers_.push_back(prefix);
      buffer["byteLength"] = 1;
      buffer["uri"] = "data:application/octet-stream;base64,AA==";
      amended_ = true;
      return 1;
    }
    totalBytes_ += length;
    if (totalBytes_ > limits_.maxTotalBufferBytes)
      fail(at(prefix, "byteLength"), *lengthValue,
           "the buffers together exceed the limit of " +
               std::to_string(limits_.maxTotalBufferBytes) + " bytes");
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
    const std::string text = uri->get<std::string>();
    if (isEmbeddedBufferUri(text)) return length;
    for (std::string_view header : kPlainBufferUris) {
      if (text.rfind(header, 0) != 0) continue;
      const std::string bytes = plainDataUri(text, header.size(), at(prefix, "uri"), *uri);
      if (bytes.size() != length)
        fail(at(prefix, "uri"), *uri,
             "holds " + std::to_string(bytes.size()) + " bytes, but byteLength is " +
                 std::to_string(length));
      // tinygltf decodes base64 data URIs only.
      buffer["uri"] = "data:application/gltf-buffer;base64," + base64Encode(bytes);
      amended_ = true;
      return length;
    }
    if (const auto problem = uriSyntaxProblem(text)) fail(at(prefix, "uri"), *uri, *problem);
    if (const auto problem = uriProblem(percentDecode(text), allowParent_))
      fail(at(prefix, "uri"), *uri, *problem);
    return length;
  }

  // RFC 2397's data without ";base64": the octets percent-encoded, every other character itself.
  std::string plainDataUri(const std::string& text, std::size_t start, const std::string& field,
                           const Json& value) const {
    std::string bytes;
    bytes.reserve(text.size() - start);
    for (std::size_t k = start; k < text.size(); ++k) {
      if (text[k] != '%') {
        bytes.push_back(text[k]);
        continue;
      }
      if (k + 2 >= text.size() || hexDigit(text[k + 1]) < 0 || hexDigit(text[k + 2]) < 0)
        fail(field, value,
             "not a valid data URI: '%' at character " + std::to_string(k) +
                 " must be followed by two hexadecimal digits");
      bytes.push_back(static_cast<char>(hexDigit(text[k + 1]) * 16 + hexDigit(text[k + 2])));
      k += 2;
    }
    return bytes;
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
  bool amended_ = false;
  Json scratch_;
  std::set<std::string> declared_;
  std::map<std::size_t, std::string> readBy_;  // accessor -> the first primitive field reading it
  std::vector<std::string> empty_, misplaced_, undeclared_, untyped_, noBase_, unusedBuffers_,
      notes_;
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

std::optional<std::string> precheckDocument(const char* json, std::size_t length,
                                            const std::string& source, const GltfLimits& limits,
                                            bool binary, std::size_t binLength,
                                            bool allowParentSegments,
                                            std::vector<std::string>& warnings,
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
  if (!Checker(source, limits, binary, binLength, allowParentSegments, warnings).check(root))
    return std::nullopt;
  return root.dump();
}

std::vector<std::uint8_t> rebuildGlb(const std::uint8_t* bytes, const GlbLayout& layout,
                                     const std::string& json) {
  std::string chunk = json;
  chunk.resize((chunk.size() + 3) / 4 * 4, ' ');  // chunks start on 4-byte boundaries
  const std::size_t binStart = layout.jsonOffset + layout.jsonLength;
  const std::size_t binBytes = layout.binLength > 0 ? 8 + layout.binLength : 0;
  std::vector<std::uint8_t> out;
  out.reserve(20 + chunk.size() + binBytes);
  const auto u32 = [&](std::uint64_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
  };
  u32(kGlbMagic);
  u32(2);
  u32(20 + chunk.size() + binBytes);
  u32(chunk.size());
  u32(kChunkJson);
  out.insert(out.end(), chunk.begin(), chunk.end());
  out.insert(out.end(), bytes + binStart, bytes + binStart + binBytes);
  return out;
}

}  // namespace facet::gltf
