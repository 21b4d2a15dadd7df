// glTF to Scene: the container and JSON are checked first (precheck.cpp), tinygltf parses with
// Facet's file callbacks (file_guard.cpp) and an image hook that only keeps the bytes of data
// URIs, and then every accessor is bounds-checked here before a single element is read. The
// images that drawn materials use are read and decoded last (textures.cpp); new vertex sets for
// missing normals and mirroring nodes are made in remesh.cpp.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "gltf/file_guard.hpp"
#include "gltf/load_work.hpp"
#include "gltf/precheck.hpp"
#include "gltf/remesh.hpp"
#include "gltf/textures.hpp"
#include "gltf/tinygltf_config.hpp"
#include "scene/scene_checks.hpp"

namespace facet {

namespace {

namespace tg = tinygltf;

std::string at(const std::string& prefix, const std::string& key) {
  return prefix + "." + key;
}
std::string at(const std::string& prefix, std::size_t index) {
  return prefix + "[" + std::to_string(index) + "]";
}

// tinygltf's image hook: decodes nothing. The bytes of a base64 data URI (which tinygltf has
// decoded into a temporary) are kept for the texture table; an image in a buffer view is read
// from its buffer later, and tinygltf never opens an image file (TINYGLTF_NO_EXTERNAL_IMAGE).
bool recordImage(tg::Image* image, const int index, std::string*, std::string*, int, int,
                 const unsigned char* bytes, int size, void* records) {
  auto& embedded = *static_cast<std::vector<gltf::EmbeddedImage>*>(records);
  if (index < 0 || image->bufferView >= 0 || bytes == nullptr || size <= 0) return true;
  if (embedded.size() <= static_cast<std::size_t>(index))
    embedded.resize(static_cast<std::size_t>(index) + 1);
  gltf::EmbeddedImage& record = embedded[static_cast<std::size_t>(index)];
  record.present = true;
  record.mimeType = image->mimeType;
  record.bytes.assign(bytes, bytes + size);
  return true;
}

std::string trimmed(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ';');
  return text;
}

int componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int componentsOf(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    default:
      return 0;  // matrices are never vertex attributes Facet reads
  }
}

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    default:
      return "a matrix";
  }
}

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "POINTS";
    case TINYGLTF_MODE_LINE:
      return "LINES";
    case TINYGLTF_MODE_LINE_LOOP:
      return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP:
      return "LINE_STRIP";
    default:
      return "?";
  }
}

// A checked window onto an accessor's elements: every byte it can reach is inside its buffer.
// A sparse accessor's substituted elements come from `sparseValues`, found by binary search in
// its strictly increasing `sparseIndices`.
struct AccessorView {
  const std::uint8_t* data = nullptr;  // null: no buffer view, every element is zero
  std::size_t count = 0;
  std::size_t stride = 0;
  int componentType = 0;
  int components = 0;
  bool normalized = false;
  std::vector<std::uint32_t> sparseIndices;
  const std::uint8_t* sparseValues = nullptr;  // sparseIndices.size() tightly packed elements

  // The bytes of one element, or null for an element that is zero.
  const std::uint8_t* element(std::size_t e) const {
    if (!sparseIndices.empty()) {
      const auto it = std::lower_bound(sparseIndices.begin(), sparseIndices.end(), e);
      if (it != sparseIndices.end() && *it == e) {
        const auto k = static_cast<std::size_t>(it - sparseIndices.begin());
        return sparseValues + k * static_cast<std::size_t>(components) *
                                  static_cast<std::size_t>(componentBytes(componentType));
      }
    }
    return data ? data + e * stride : nullptr;
  }

  double component(std::size_t e, int c) const {
    const std::uint8_t* base = element(e);
    if (!base) return 0.0;
    const std::uint8_t* p = base + static_cast<std::size_t>(c) * componentBytes(componentType);
    switch (componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return static_cast<double>(f);
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? *p / 255.0 : *p;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t u;
        std::memcpy(&u, p, 2);
        return normalized ? u / 65535.0 : u;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t u;
        std::memcpy(&u, p, 4);
        return u;
      }
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        std::int8_t s;
        std::memcpy(&s, p, 1);
        return normalized ? std::max(s / 127.0, -1.0) : s;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t s;
        std::memcpy(&s, p, 2);
        return normalized ? std::max(s / 32767.0, -1.0) : s;
      }
      default:
        return 0.0;
    }
  }
  std::uint32_t index(std::size_t e) const {
    const std::uint8_t* p = element(e);
    if (!p) return 0;
    switch (componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return *p;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t u;
        std::memcpy(&u, p, 2);
        return u;
      }
      default: {
        std::uint32_t u;
        std::memcpy(&u, p, 4);
        return u;
      }
    }
  }
};

// What one glTF primitive becomes (shared by every node that instances its mesh).
struct ConvertedPrimitive {
  std::shared_ptr<const Mesh> mesh;      // null: nothing to draw (no triangles, or masked out)
  std::shared_ptr<const Mesh> mirrored;  // made when a mirroring node first uses it
  Material material;
  bool twoSided = false;
  CullMode cull = CullMode::Back;
  int gltfMaterial = -1;
};

// How an accessor's integer components must be flagged for one use.
enum class Normalized {
  Never,        // indices
  ForIntegers,  // integer components must be normalized (colours, core texture coordinates)
  Either,       // normalized or not (KHR_mesh_quantization's positions and texture coordinates)
};

// The types and component types one use of an accessor allows: glTF's own, and those that
// KHR_mesh_quantization adds when the file uses it.
struct AccessorRule {
  std::vector<int> types;
  std::vector<int> componentTypes;
  Normalized normalized = Normalized::ForIntegers;
  std::vector<int> quantizedComponentTypes;
  Normalized quantizedNormalized = Normalized::Either;
};

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;

const AccessorRule kPositionRule{{TINYGLTF_TYPE_VEC3},
                                 {kFloat},
                                 Normalized::ForIntegers,
                                 {kByte, kUnsignedByte, kShort, kUnsignedShort},
                                 Normalized::Either};
const AccessorRule kNormalRule{{TINYGLTF_TYPE_VEC3},
                               {kFloat},
                               Normalized::ForIntegers,
                               {kByte, kShort},
                               Normalized::ForIntegers};
const AccessorRule kTangentRule{{TINYGLTF_TYPE_VEC4},
                                {kFloat},
                                Normalized::ForIntegers,
                                {kByte, kShort},
                                Normalized::ForIntegers};
const AccessorRule kTexcoordRule{{TINYGLTF_TYPE_VEC2},
                                 {kFloat, kUnsignedByte, kUnsignedShort},
                                 Normalized::ForIntegers,
                                 {kByte, kUnsignedByte, kShort, kUnsignedShort},
                                 Normalized::Either};
const AccessorRule kColourRule{{TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                               {kFloat, kUnsignedByte, kUnsignedShort},
                               Normalized::ForIntegers,
                               {},
                               Normalized::Either};
const AccessorRule kIndexRule{{TINYGLTF_TYPE_SCALAR},
                              {kUnsignedByte, kUnsignedShort, kUnsignedInt},
                              Normalized::Never,
                              {},
                              Normalized::Never};

const AccessorRule kJointsRule{{TINYGLTF_TYPE_VEC4},
                               {kUnsignedByte, kUnsignedShort},
                               Normalized::Never,
                               {},
                               Normalized::Never};
const AccessorRule kWeightsRule{{TINYGLTF_TYPE_VEC4},
                                {kFloat, kUnsignedByte, kUnsignedShort},
                                Normalized::ForIntegers,
                                {},
                                Normalized::ForIntegers};

// glTF's attribute semantics: the names, and TEXCOORD_n, COLOR_n, JOINTS_n, WEIGHTS_n with n
// written without leading zeros; the rule of each (nullptr: a name glTF does not define, which
// is MESH_PRIMITIVE_INVALID_ATTRIBUTE; names starting with '_' are the application's own).
const AccessorRule* attributeRule(const std::string& name) {
  if (name == "POSITION") return &kPositionRule;
  if (name == "NORMAL") return &kNormalRule;
  if (name == "TANGENT") return &kTangentRule;
  const auto set = [&](const char* prefix) {
    const std::size_t n = std::strlen(prefix);
    if (name.compare(0, n, prefix) != 0 || name.size() == n) return false;
    if (name[n] == '0') return name.size() == n + 1;
    return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(n), name.end(),
                       [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
  };
  if (set("TEXCOORD_")) return &kTexcoordRule;
  if (set("COLOR_")) return &kColourRule;
  if (set("JOINTS_")) return &kJointsRule;
  if (set("WEIGHTS_")) return &kWeightsRule;
  return nullptr;
}

bool contains(const std::vector<int>& list, int value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

bool normalizationAllowed(Normalized rule, int componentType, bool normalized) {
  switch (rule) {
    case Normalized::Never:
      return !normalized;
    case Normalized::ForIntegers:
      return componentType == kFloat || normalized;
    case Normalized::Either:
      break;
  }
  return true;
}

// The material's textures as the file names them (before any primitive is known), and which
// TEXCOORD sets they read.
enum TextureSlot { kBaseColor, kMetallicRoughness, kNormal, kOcclusion, kEmissive, kSlotCount };

struct MaterialPlan {
  std::array<std::optional<gltf::TextureUse>, kSlotCount> uses;
  std::array<std::string, kSlotCount> fields;
  float normalScale = 1.0f;
  float occlusionStrength = 1.0f;
  bool readsSet(int set) const {
    return std::any_of(uses.begin(), uses.end(),
                       [&](const auto& use) { return use && use->texCoord == set; });
  }
};

// A material's factors, checked once.
struct MaterialFactors {
  glm::dvec4 base{1.0};
  double metallic = 1.0;
  double roughness = 1.0;
  glm::dvec3 emissive{0.0};
  AlphaMode alphaMode = AlphaMode::Opaque;
  double alphaCutoff = 0.5;
  bool doubleSided = false;
};

// Smooth normals compare the faces around each position; past this many comparisons a
// primitive is refused (a hostile file with every triangle at one point).
constexpr std::uint64_t kSmoothWork = std::uint64_t{1} << 28;

class Converter {
 public:
  Converter(const tg::Model& model, const std::string& source, const GltfOptions& options,
            GltfModel& out, gltf::LoadWork& work, gltf::FileGuard& guard,
            std::vector<gltf::EmbeddedImage>& embedded)
      : model_(model),
        source_(source),
        options_(options),
        out_(out),
        work_(work),
        textures_(model, source, options, guard, embedded,
                  [this](const std::string& text) { warn(text); }) {
    const auto uses = [&](const std::vector<std::string>& names) {
      return std::find(names.begin(), names.end(), "KHR_mesh_quantization") != names.end();
    };
    quantization_ = uses(model.extensionsUsed) || uses(model.extensionsRequired);
  }

  void run() {
    out_.nodes.resize(model_.nodes.size());
    for (std::size_t i = 0; i < model_.nodes.size(); ++i) out_.nodes[i].name = model_.nodes[i].name;
    for (const tg::Material& material : model_.materials)
      out_.materialNames.push_back(material.name);
    const std::vector<int> order = traverse(roots());
    primitives_.resize(model_.meshes.size());
    for (int node : order) addNodeMeshes(node);
    reportAttributes();
    if (out_.scene.objects.empty()) {
      throw InputError(source_, sceneField_, sceneValue_,
                       "the scene has no triangles to draw (no node with a triangle mesh)");
    }
    textures_.decodeImages();
    for (int node : order) addNodeLight(node);
    chooseCamera(order);
    if (out_.scene.lights.empty() && options_.headlightWhenUnlit) addHeadlight();
    reportUnused();
    validateScene(out_.scene, source_);
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& value,
                         const std::string& why) const {
    throw InputError(source_, field, value, why);
  }
  void warn(const std::string& text) { out_.warnings.push_back(source_ + ": " + text); }

  // ---- Scene and node tree ------------------------------------------------------------------

  std::vector<int> roots() {
    const std::string& wanted = options_.scene;
    int scene = -1;
    if (!wanted.empty()) {
      sceneField_ = "scene (chosen)";
      sceneValue_ = "\"" + wanted + "\"";
      const bool digits = std::all_of(wanted.begin(), wanted.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      });
      if (digits && wanted.size() < 10) {
        scene = std::stoi(wanted);
        if (static_cast<std::size_t>(scene) >= model_.scenes.size())
          fail("scenes", sceneValue_,
               "no such scene (the file has " + std::to_string(model_.scenes.size()) + ")");
      } else {
        for (std::size_t i = 0; i < model_.scenes.size(); ++i) {
          if (model_.scenes[i].name != wanted) continue;
          if (scene >= 0) fail("scenes", sceneValue_, "more than one scene has this name");
          scene = static_cast<int>(i);
        }
        if (scene < 0) fail("scenes", sceneValue_, "no scene has this name");
      }
    } else if (model_.defaultScene >= 0) {
      scene = model_.defaultScene;
    } else if (!model_.scenes.empty()) {
      scene = 0;
    }
    if (scene >= 0) {
      if (static_cast<std::size_t>(scene) >= model_.scenes.size())
        fail("scene", std::to_string(scene), "no such scene");
      sceneField_ = at(std::string("scenes"), static_cast<std::size_t>(scene));
      sceneValue_ = model_.scenes[static_cast<std::size_t>(scene)].name.empty()
                        ? "(unnamed)"
                        : "\"" + model_.scenes[static_cast<std::size_t>(scene)].name + "\"";
      return model_.scenes[static_cast<std::size_t>(scene)].nodes;
    }
    // No scenes at all: every node that is nobody's child.
    sceneField_ = "scenes";
    sceneValue_ = "(none)";
    std::vector<char> isChild(model_.nodes.size(), 0);
    for (const tg::Node& node : model_.nodes) {
      for (int child : node.children) {
        if (child >= 0 && static_cast<std::size_t>(child) < isChild.size())
          isChild[static_cast<std::size_t>(child)] = 1;
      }
    }
    std::vector<int> result;
    for (std::size_t i = 0; i < model_.nodes.size(); ++i)
      if (!isChild[i]) result.push_back(static_cast<int>(i));
    return result;
  }

  glm::dmat4 localTransform(int index) const {
    const tg::Node& node = model_.nodes[static_cast<std::size_t>(index)];
    const std::string prefix = at(std::string("nodes"), static_cast<std::size_t>(index));
    auto finite = [&](const std::vector<double>& values, const char* field, std::size_t size) {
      if (!values.empty() && values.size() != size)
        fail(at(prefix, field), std::to_string(values.size()) + " numbers",
             "expected " + std::to_string(size));
      for (double v : values)
        if (!std::isfinite(v)) fail(at(prefix, field), "non-finite", "must be finite");
    };
    finite(node.matrix, "matrix", 16);
    finite(node.translation, "translation", 3);
    finite(node.rotation, "rotation", 4);
    finite(node.scale, "scale", 3);
    if (!node.matrix.empty()) {
      glm::dmat4 m(1.0);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[static_cast<std::size_t>(c * 4 + r)];
      return m;
    }
    glm::dmat4 m(1.0);
    if (!node.translation.empty())
      m = glm::translate(m,
                         glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    if (!node.rotation.empty()) {
      glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
      const double length = glm::length(q);
      if (!(length > 1e-6))
        fail(at(prefix, "rotation"), "length " + detail::numberText(length),
             "must be a unit quaternion");
      m = m * glm::mat4_cast(q / length);
    }
    if (!node.scale.empty())
      m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
  }

  // Depth first, without recursion, each node once (a node reached twice is an error: glTF's
  // nodes are a tree), so the walk is linear in the nodes however deep the tree. On the way the
  // primitives to draw (each node's mesh's, so instances count) are counted against maxObjects,
  // before any primitive is converted: the limit is checked before the work it bounds.
  std::vector<int> traverse(const std::vector<int>& rootNodes) {
    std::vector<int> order;
    std::vector<char> seen(model_.nodes.size(), 0);
    std::vector<std::pair<int, glm::dmat4>> stack;
    for (auto it = rootNodes.rbegin(); it != rootNodes.rend(); ++it)
      stack.emplace_back(*it, glm::dmat4(1.0));
    while (!stack.empty()) {
      const auto [index, parent] = stack.back();
      stack.pop_back();
      if (index < 0 || static_cast<std::size_t>(index) >= model_.nodes.size())
        fail("nodes", std::to_string(index), "no such node");
      const auto i = static_cast<std::size_t>(index);
      if (seen[i]) {
        fail(at(std::string("nodes"), i), "(reached twice)",
             "a node may have one parent and appear once in a scene (glTF's nodes form trees)");
      }
      seen[i] = 1;
      ++work_.nodesVisited;
      countPrimitivesToDraw(i);
      const glm::dmat4 world = parent * localTransform(index);
      out_.nodes[i].inScene = true;
      out_.nodes[i].world = world;
      order.push_back(index);
      const std::vector<int>& children = model_.nodes[i].children;
      for (auto it = children.rbegin(); it != children.rend(); ++it) stack.emplace_back(*it, world);
    }
    return order;
  }

  // A primitive counts even when it will turn out not to be drawn (a MASK below its cut-off):
  // the count needs no conversion.
  void countPrimitivesToDraw(std::size_t i) {
    const tg::Node& node = model_.nodes[i];
    if (node.mesh < 0 || static_cast<std::size_t>(node.mesh) >= model_.meshes.size()) return;
    const std::size_t primitives =
        model_.meshes[static_cast<std::size_t>(node.mesh)].primitives.size();
    work_.primitivesCounted += primitives;
    primitivesToDraw_ += primitives;
    if (primitivesToDraw_ > options_.limits.maxObjects)
      fail(at(std::string("nodes"), i), node.name.empty() ? at(std::string("nodes"), i) : node.name,
           "more than " + std::to_string(options_.limits.maxObjects) + " primitives to draw");
  }

  // ---- Accessors ------------------------------------------------------------------------------

  AccessorView view(int accessorIndex, const std::string& usedAt, const AccessorRule& rule) const {
    if (accessorIndex < 0 || static_cast<std::size_t>(accessorIndex) >= model_.accessors.size())
      fail(usedAt, std::to_string(accessorIndex), "no such accessor");
    const tg::Accessor& accessor = model_.accessors[static_cast<std::size_t>(accessorIndex)];
    const std::string field = at(std::string("accessors"), static_cast<std::size_t>(accessorIndex));
    if (!contains(rule.types, accessor.type)) {
      std::string allowed;
      for (int t : rule.types)
        allowed += (allowed.empty() ? "" : " or ") + std::string(typeName(t));
      fail(at(field, "type"), typeName(accessor.type),
           "used as " + usedAt + ", which must be " + allowed);
    }
    const int type = accessor.componentType;
    const bool core = contains(rule.componentTypes, type);
    const bool quantized = contains(rule.quantizedComponentTypes, type);
    const bool coreOk = core && normalizationAllowed(rule.normalized, type, accessor.normalized);
    const bool quantizedOk =
        quantization_ && quantized &&
        normalizationAllowed(rule.quantizedNormalized, type, accessor.normalized);
    if (!coreOk && !quantizedOk) {
      if (!core && !quantized)
        fail(at(field, "componentType"), std::to_string(type),
             "not a component type allowed for " + usedAt);
      if (!core && !quantization_)
        fail(at(field, "componentType"), std::to_string(type),
             "allowed for " + usedAt +
                 " only with KHR_mesh_quantization, which the file does not use (extensionsUsed)");
      const Normalized failed = core ? rule.normalized : rule.quantizedNormalized;
      if (failed == Normalized::Never)
        fail(at(field, "normalized"), "true", "not allowed for " + usedAt);
      fail(
          at(field, "normalized"), "false",
          usedAt + " with integer components must be normalized" +
              (quantized && !quantization_ ? " (or the file must use KHR_mesh_quantization)" : ""));
    }
    AccessorView v;
    v.count = accessor.count;
    v.componentType = accessor.componentType;
    v.components = componentsOf(accessor.type);
    v.normalized = accessor.normalized;
    if (v.count == 0) fail(at(field, "count"), "0", "must be at least 1");
    const std::uint64_t elementSize = static_cast<std::uint64_t>(v.components) *
                                      static_cast<std::uint64_t>(componentBytes(v.componentType));
    if (accessor.bufferView < 0) {
      v.stride = static_cast<std::size_t>(elementSize);
      // glTF: an accessor without a buffer view is all zeros, but for its sparse elements.
      if (accessor.sparse.isSparse) applySparse(accessor, field, elementSize, v);
      return v;
    }
    if (static_cast<std::size_t>(accessor.bufferView) >= model_.bufferViews.size())
      fail(at(field, "bufferView"), std::to_string(accessor.bufferView), "no such buffer view");
    const tg::BufferView& bv = model_.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
    const std::string viewField =
        at(std::string("bufferViews"), static_cast<std::size_t>(accessor.bufferView));
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model_.buffers.size())
      fail(at(viewField, "buffer"), std::to_string(bv.buffer), "no such buffer");
    const std::vector<unsigned char>& data =
        model_.buffers[static_cast<std::size_t>(bv.buffer)].data;
    const std::uint64_t bufferSize = data.size();
    checkViewInBuffer(bv, viewField, bufferSize);
    const std::uint64_t stride = bv.byteStride ? bv.byteStride : elementSize;
    if (stride < elementSize) {
      fail(at(viewField, "byteStride"), std::to_string(bv.byteStride),
           "smaller than the element it strides over (" + std::to_string(elementSize) + " bytes)");
    }
    // The last element ends at offset + (count - 1) * stride + elementSize, inside the view.
    const std::uint64_t viewLength = bv.byteLength;
    const std::uint64_t offset = accessor.byteOffset;
    const bool fits =
        offset <= viewLength && elementSize <= viewLength - offset &&
        static_cast<std::uint64_t>(v.count - 1) <= (viewLength - offset - elementSize) / stride;
    if (!fits) {
      fail(field,
           "offset " + std::to_string(offset) + ", " + std::to_string(v.count) + " x " +
               std::to_string(elementSize) + " bytes every " + std::to_string(stride),
           "reads past the end of buffer view " + std::to_string(accessor.bufferView) + " (" +
               std::to_string(viewLength) + " bytes)");
    }
    v.data = data.data() + bv.byteOffset + offset;
    v.stride = static_cast<std::size_t>(stride);
    if (accessor.sparse.isSparse) applySparse(accessor, field, elementSize, v);
    return v;
  }

  void checkViewInBuffer(const tg::BufferView& bv, const std::string& viewField,
                         std::uint64_t bufferSize) const {
    if (bv.byteOffset > bufferSize || bv.byteLength > bufferSize - bv.byteOffset) {
      fail(viewField,
           "bytes " + std::to_string(bv.byteOffset) + " + " + std::to_string(bv.byteLength),
           "past the end of buffer " + std::to_string(bv.buffer) + " (" +
               std::to_string(bufferSize) + " bytes)");
    }
  }

  // `bytes` bytes from `offset` into buffer view `viewIndex`, all checked to lie inside it.
  const std::uint8_t* sparseBytes(int viewIndex, std::uint64_t offset, std::uint64_t bytes,
                                  const std::string& field) const {
    if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model_.bufferViews.size())
      fail(at(field, "bufferView"), std::to_string(viewIndex), "no such buffer view");
    const tg::BufferView& bv = model_.bufferViews[static_cast<std::size_t>(viewIndex)];
    const std::string viewField =
        at(std::string("bufferViews"), static_cast<std::size_t>(viewIndex));
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model_.buffers.size())
      fail(at(viewField, "buffer"), std::to_string(bv.buffer), "no such buffer");
    const std::vector<unsigned char>& data =
        model_.buffers[static_cast<std::size_t>(bv.buffer)].data;
    checkViewInBuffer(bv, viewField, data.size());
    if (offset > bv.byteLength || bytes > bv.byteLength - offset)
      fail(field, "offset " + std::to_string(offset) + ", " + std::to_string(bytes) + " bytes",
           "reads past the end of buffer view " + std::to_string(viewIndex) + " (" +
               std::to_string(bv.byteLength) + " bytes)");
    return data.data() + bv.byteOffset + offset;
  }

  // glTF's sparse accessors: `count` strictly increasing element indices, each below the
  // accessor's count, and as many tightly packed elements that replace those of the base.
  void applySparse(const tg::Accessor& accessor, const std::string& field,
                   std::uint64_t elementSize, AccessorView& v) const {
    const auto& sparse = accessor.sparse;
    const std::string sparseField = at(field, "sparse");
    if (sparse.count < 1 || static_cast<std::size_t>(sparse.count) > accessor.count)
      fail(at(sparseField, "count"), std::to_string(sparse.count),
           "must be in [1, the accessor's count " + std::to_string(accessor.count) + "]");
    const auto count = static_cast<std::uint64_t>(sparse.count);
    const int indexType = sparse.indices.componentType;
    if (indexType != kUnsignedByte && indexType != kUnsignedShort && indexType != kUnsignedInt)
      fail(at(sparseField, "indices.componentType"), std::to_string(indexType),
           "expected 5121, 5123 or 5125 (an unsigned integer type)");
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
      fail(sparseField, "a negative byteOffset", "byte offsets must be >= 0");
    const std::uint64_t indexBytes = static_cast<std::uint64_t>(componentBytes(indexType));
    const std::uint8_t* indices = sparseBytes(sparse.indices.bufferView,
                                              static_cast<std::uint64_t>(sparse.indices.byteOffset),
                                              count * indexBytes, at(sparseField, "indices"));
    v.sparseValues =
        sparseBytes(sparse.values.bufferView, static_cast<std::uint64_t>(sparse.values.byteOffset),
                    count * elementSize, at(sparseField, "values"));
    v.sparseIndices.resize(static_cast<std::size_t>(count));
    for (std::size_t k = 0; k < v.sparseIndices.size(); ++k) {
      const std::uint8_t* p = indices + k * indexBytes;
      std::uint32_t index = 0;
      if (indexType == kUnsignedByte) {
        index = *p;
      } else if (indexType == kUnsignedShort) {
        std::uint16_t u;
        std::memcpy(&u, p, 2);
        index = u;
      } else {
        std::memcpy(&index, p, 4);
      }
      if (index >= accessor.count)
        fail(at(sparseField, "indices"),
             "element " + std::to_string(k) + " = " + std::to_string(index),
             "out of range for the accessor's " + std::to_string(accessor.count) + " elements");
      if (k > 0 && index <= v.sparseIndices[k - 1])
        fail(at(sparseField, "indices"),
             "element " + std::to_string(k) + " = " + std::to_string(index),
             "sparse indices must be strictly increasing");
      v.sparseIndices[k] = index;
    }
  }

  void spendVertices(std::uint64_t count, const std::string& field) {
    verticesRead_ += count;
    if (verticesRead_ > options_.limits.maxVertices) {
      fail(field, std::to_string(count) + " elements",
           "the model's vertices exceed the limit of " +
               std::to_string(options_.limits.maxVertices));
    }
  }

  // The accessor's elements as N floats each (a VEC3 read into 4 gets w = 1), every value
  // finite; `vertexCount` > 0: one per position.
  template <int N>
  std::vector<glm::vec<N, float>> readVectors(int accessorIndex, const std::string& usedAt,
                                              const AccessorRule& rule, std::size_t vertexCount,
                                              const char* what) {
    const AccessorView v = view(accessorIndex, usedAt, rule);
    if (vertexCount > 0 && v.count != vertexCount)
      fail(usedAt, std::to_string(v.count) + " " + what,
           "needs one per position (" + std::to_string(vertexCount) + ")");
    spendVertices(v.count, usedAt);
    std::vector<glm::vec<N, float>> values(v.count, glm::vec<N, float>(1.0f));
    const int components = std::min(N, v.components);
    for (std::size_t e = 0; e < v.count; ++e) {
      for (int c = 0; c < components; ++c) {
        const double x = v.component(e, c);
        if (!std::isfinite(x) ||
            std::abs(x) > static_cast<double>(std::numeric_limits<float>::max()))
          fail(at(std::string("accessors"), static_cast<std::size_t>(accessorIndex)),
               "element " + std::to_string(e), "not a finite number (" + usedAt + ")");
        values[e][c] = static_cast<float>(x);
      }
    }
    return values;
  }

  std::vector<glm::vec4> readColours(int accessorIndex, const std::string& usedAt,
                                     std::size_t vertexCount) {
    std::vector<glm::vec4> colours =
        readVectors<4>(accessorIndex, usedAt, kColourRule, vertexCount, "colours");
    for (std::size_t e = 0; e < colours.size(); ++e) {
      for (int k = 0; k < 4; ++k) {
        if (colours[e][k] < 0.0f || colours[e][k] > 1.0f)
          fail(at(std::string("accessors"), static_cast<std::size_t>(accessorIndex)),
               "element " + std::to_string(e), "a colour component must be in [0, 1]");
      }
    }
    return colours;
  }

  // TANGENT: xyz made unit length (a zero one stays zero: the shader then uses the normal), w
  // reduced to its sign (glTF: +-1).
  std::vector<glm::vec4> readTangents(int accessorIndex, const std::string& usedAt,
                                      std::size_t vertexCount) {
    std::vector<glm::vec4> tangents =
        readVectors<4>(accessorIndex, usedAt, kTangentRule, vertexCount, "tangents");
    for (glm::vec4& t : tangents) {
      const glm::vec3 xyz(t);
      const float length = glm::length(xyz);
      const glm::vec3 unit =
          length > 0.0f && std::isfinite(length) ? xyz / length : glm::vec3(0.0f);
      t = glm::vec4(unit, t.w < 0.0f ? -1.0f : 1.0f);
    }
    return tangents;
  }

  // Whether `accessor` has a type and component type that `rule` allows (what view() checks).
  bool accepts(const tg::Accessor& accessor, const AccessorRule& rule) const {
    if (!contains(rule.types, accessor.type)) return false;
    const int type = accessor.componentType;
    return (contains(rule.componentTypes, type) &&
            normalizationAllowed(rule.normalized, type, accessor.normalized)) ||
           (quantization_ && contains(rule.quantizedComponentTypes, type) &&
            normalizationAllowed(rule.quantizedNormalized, type, accessor.normalized));
  }

  // POSITION's min and max (which glTF requires) against its elements: ACCESSOR_MIN_MISMATCH,
  // ACCESSOR_MAX_MISMATCH and ACCESSOR_ELEMENT_OUT_OF_MIN/MAX_BOUND. Facet's bounds and
  // framing come from the vertices themselves, so a wrong declaration is a note.
  void checkDeclaredBounds(int accessorIndex, const std::string& usedAt) {
    if (!boundsChecked_.insert(accessorIndex).second) return;
    const tg::Accessor& accessor = model_.accessors[static_cast<std::size_t>(accessorIndex)];
    if (accessor.minValues.empty() && accessor.maxValues.empty()) return;
    AccessorView v = view(accessorIndex, usedAt, kPositionRule);
    v.normalized = false;  // min and max are in the stored values
    const auto n = static_cast<std::size_t>(v.components);
    std::vector<double> low(n, std::numeric_limits<double>::infinity());
    std::vector<double> high(n, -std::numeric_limits<double>::infinity());
    for (std::size_t e = 0; e < v.count; ++e) {
      for (std::size_t c = 0; c < n; ++c) {
        const double x = v.component(e, static_cast<int>(c));
        low[c] = std::min(low[c], x);
        high[c] = std::max(high[c], x);
      }
    }
    const std::string field = at(std::string("accessors"), static_cast<std::size_t>(accessorIndex));
    const auto list = [](const std::vector<double>& values) {
      std::string text = "[";
      for (std::size_t c = 0; c < values.size(); ++c)
        text += (c ? ", " : "") + detail::numberText(values[c]);
      return text + "]";
    };
    const auto compare = [&](const std::vector<double>& declared, const std::vector<double>& actual,
                             const char* name, bool isMax) {
      if (declared.empty()) return;
      const std::string declaredField = at(field, name) + " = " + list(declared);
      const std::string after = " (" + usedAt + "): Facet's bounds and framing use the vertices";
      if (declared.size() != n) {
        warn(declaredField + ": expected " + std::to_string(n) + " numbers" + after);
        return;
      }
      bool outside = false, mismatch = false;
      for (std::size_t c = 0; c < n; ++c) {
        const auto d = static_cast<float>(declared[c]), a = static_cast<float>(actual[c]);
        if (isMax ? a > d : a < d)
          outside = true;
        else if (a != d)
          mismatch = true;
      }
      if (outside)
        warn(declaredField + ": elements lie " + (isMax ? "above" : "below") +
             " it (the elements' " + (isMax ? "maximum " : "minimum ") + list(actual) + ")" +
             after);
      else if (mismatch)
        warn(declaredField + ": not the elements' " + (isMax ? "maximum " : "minimum ") +
             list(actual) + after);
    };
    compare(accessor.minValues, low, "min", false);
    compare(accessor.maxValues, high, "max", true);
  }

  // Attributes that glTF does not define (MESH_PRIMITIVE_INVALID_ATTRIBUTE) or whose format its
  // semantic does not allow, where Facet did not read them (a read one was refused by view()):
  // one note each kind, listing them.
  void reportAttributes() {
    std::vector<std::string> unknown, badFormat;
    for (std::size_t m = 0; m < model_.meshes.size(); ++m) {
      const std::string meshField = at(std::string("meshes"), m);
      for (std::size_t p = 0; p < model_.meshes[m].primitives.size(); ++p) {
        const std::string prefix = at(at(meshField, "primitives"), p) + ".attributes.";
        for (const auto& [name, index] : model_.meshes[m].primitives[p].attributes) {
          if (!name.empty() && name[0] == '_') continue;  // the application's own
          const AccessorRule* rule = attributeRule(name);
          if (!rule) {
            unknown.push_back(prefix + name);
            continue;
          }
          const tg::Accessor& accessor = model_.accessors[static_cast<std::size_t>(index)];
          if (!accepts(accessor, *rule))
            badFormat.push_back(prefix + name + " (" + typeName(accessor.type) + ", " +
                                std::to_string(accessor.componentType) +
                                (accessor.normalized ? " normalized" : "") + ")");
        }
      }
    }
    const auto listed = [](const std::vector<std::string>& items) {
      std::string text;
      for (std::size_t i = 0; i < items.size() && i < 8; ++i) text += (i ? ", " : "") + items[i];
      if (items.size() > 8) text += " and " + std::to_string(items.size() - 8) + " more";
      return text;
    };
    if (!unknown.empty())
      warn("attributes glTF does not define (not read; custom ones start with '_'): " +
           listed(unknown));
    if (!badFormat.empty())
      warn("attributes of a type glTF does not allow for them (not read): " + listed(badFormat));
  }

  // ---- Primitives ------------------------------------------------------------------------------

  const ConvertedPrimitive& primitive(int meshIndex, std::size_t p) {
    auto& cache = primitives_[static_cast<std::size_t>(meshIndex)];
    const tg::Mesh& mesh = model_.meshes[static_cast<std::size_t>(meshIndex)];
    if (cache.empty()) cache.resize(mesh.primitives.size());
    if (!cache[p]) {
      ++work_.primitivesConverted;
      cache[p] = convert(meshIndex, p);
    }
    return *cache[p];
  }

  std::unique_ptr<ConvertedPrimitive> convert(int meshIndex, std::size_t p) {
    const tg::Primitive& prim = model_.meshes[static_cast<std::size_t>(meshIndex)].primitives[p];
    const std::string prefix =
        at(at(at(std::string("meshes"), static_cast<std::size_t>(meshIndex)), "primitives"), p);
    auto result = std::make_unique<ConvertedPrimitive>();
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode < TINYGLTF_MODE_TRIANGLES || mode > TINYGLTF_MODE_TRIANGLE_FAN) {
      warn(at(prefix, "mode") + " = " + std::to_string(mode) + " (" + modeName(mode) +
           "): skipped: Facet draws triangles only");
      return result;
    }
    if (prim.extensions.count("KHR_draco_mesh_compression")) {
      // A file that only "uses" Draco keeps uncompressed accessors as a fallback; without them
      // the positions would be all zeros.
      const auto position = prim.attributes.find("POSITION");
      if (position == prim.attributes.end() || position->second < 0 ||
          static_cast<std::size_t>(position->second) >= model_.accessors.size() ||
          model_.accessors[static_cast<std::size_t>(position->second)].bufferView < 0)
        fail(at(prefix, "extensions.KHR_draco_mesh_compression"), "{...}",
             "Draco-compressed meshes are not supported, and the primitive has no uncompressed "
             "POSITION to fall back on");
      warn(prefix +
           ": KHR_draco_mesh_compression is not supported: its uncompressed accessors "
           "are drawn");
    }
    if (!prim.targets.empty()) warn(prefix + ": morph targets are ignored");
    const auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end())
      fail(at(prefix, "attributes.POSITION"), "(missing)", "a primitive needs positions");
    Mesh source;
    source.positions = readVectors<3>(position->second, at(prefix, "attributes.POSITION"),
                                      kPositionRule, 0, "positions");
    checkDeclaredBounds(position->second, at(prefix, "attributes.POSITION"));
    const std::size_t vertexCount = source.positions.size();
    const auto attribute = [&](const char* name) {
      const auto it = prim.attributes.find(name);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    if (const int normal = attribute("NORMAL"); normal >= 0)
      source.normals = readVectors<3>(normal, at(prefix, "attributes.NORMAL"), kNormalRule,
                                      vertexCount, "normals");

    const MaterialPlan& plan = materialPlan(prim.material, prefix);
    if (const int colour = attribute("COLOR_0"); colour >= 0)
      source.colors = readColours(colour, at(prefix, "attributes.COLOR_0"), vertexCount);
    // Texture coordinates and tangents only where a texture of the material reads them.
    const std::array<int, 2> texcoord{attribute("TEXCOORD_0"), attribute("TEXCOORD_1")};
    for (int set = 0; set < 2; ++set) {
      if (texcoord[static_cast<std::size_t>(set)] < 0 || !plan.readsSet(set)) continue;
      std::vector<glm::vec2>& out = set == 0 ? source.texcoords0 : source.texcoords1;
      out = readVectors<2>(texcoord[static_cast<std::size_t>(set)],
                           at(prefix, "attributes.TEXCOORD_" + std::to_string(set)), kTexcoordRule,
                           vertexCount, "texture coordinates");
    }
    // glTF: without normals, given tangents are ignored (flat normals get generated tangents).
    if (const int tangent = attribute("TANGENT");
        tangent >= 0 && plan.uses[kNormal] && !source.normals.empty())
      source.tangents = readTangents(tangent, at(prefix, "attributes.TANGENT"), vertexCount);

    // The vertex indices of the draw order, then the triangle list.
    std::vector<std::uint32_t> order;
    if (prim.indices >= 0) {
      const AccessorView v = view(prim.indices, at(prefix, "indices"), kIndexRule);
      indicesRead_ += v.count;
      if (indicesRead_ > 3 * options_.limits.maxTriangles + 2)
        fail(at(prefix, "indices"), std::to_string(v.count) + " indices",
             "the model's indices exceed the limit of 3 x " +
                 std::to_string(options_.limits.maxTriangles));
      order.reserve(v.count);
      for (std::size_t e = 0; e < v.count; ++e) {
        order.push_back(v.index(e));
        if (order[e] >= vertexCount)
          fail(at(std::string("accessors"), static_cast<std::size_t>(prim.indices)),
               "element " + std::to_string(e) + " = " + std::to_string(order[e]),
               "index out of range for " + std::to_string(vertexCount) + " positions (" +
                   at(prefix, "indices") + ")");
      }
    } else {
      order.reserve(vertexCount);
      for (std::size_t i = 0; i < vertexCount; ++i) order.push_back(static_cast<std::uint32_t>(i));
    }
    std::vector<std::uint32_t> triangles;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (order.size() % 3 != 0)
        fail(prefix, std::to_string(order.size()) + " vertices",
             "a triangle list needs a multiple of 3");
      triangles = std::move(order);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (std::size_t i = 0; i + 2 < order.size(); ++i) {
        // Every other triangle of a strip is wound the other way; swap its first two.
        const bool even = i % 2 == 0;
        triangles.insert(triangles.end(),
                         {order[even ? i : i + 1], order[even ? i + 1 : i], order[i + 2]});
      }
    } else {
      for (std::size_t i = 1; i + 1 < order.size(); ++i)
        triangles.insert(triangles.end(), {order[0], order[i], order[i + 1]});
    }
    trianglesMade_ += triangles.size() / 3;
    if (trianglesMade_ > options_.limits.maxTriangles)
      fail(prefix, std::to_string(triangles.size() / 3) + " triangles",
           "the model's triangles exceed the limit of " +
               std::to_string(options_.limits.maxTriangles));

    result->gltfMaterial = prim.material;
    const MaterialFactors& f = factors(prim.material, prefix);
    const bool hasColours = !source.colors.empty();
    // Every glTF material is a surface material: its textures and COLOR_0 apply per fragment,
    // and its mapping onto the lecture's equation (docs/GLTF.md, "Materials") is the glTF one,
    // which lecture materials never use.
    const std::shared_ptr<const SurfaceMaterial> surface = surfaceMaterial(
        prim.material, plan, f, !source.texcoords0.empty(), !source.texcoords1.empty(), prefix);
    const bool perFragmentAlpha = surface && (surface->baseColor || hasColours);
    const bool drawn = mapMaterial(f, surface, perFragmentAlpha, *result);
    if (!drawn || triangles.empty()) return result;

    source.indices = std::move(triangles);
    Mesh mesh;
    if (!source.normals.empty()) {
      mesh = std::move(source);
    } else if (options_.missingNormals == GltfNormals::Smooth) {
      std::optional<Mesh> smooth =
          gltf::smoothMesh(source, options_.creaseAngleDegrees, kSmoothWork);
      if (!smooth)
        fail(prefix, std::to_string(source.indices.size() / 3) + " triangles",
             "too many triangles share a position for smooth normals; use flat normals");
      mesh = std::move(*smooth);
    } else {
      mesh = gltf::flatMesh(source);
    }
    // A normal map needs tangents: the file's, or MikkTSpace's rule's (docs/GLTF.md).
    if (surface && surface->normal && mesh.tangents.empty())
      generateTangents(mesh, surface->normal->texCoord);
    result->mesh = std::make_shared<const Mesh>(std::move(mesh));
    return result;
  }

  // The mesh reflected in x, made once per primitive (remesh.hpp).
  std::shared_ptr<const Mesh> mirroredMesh(int meshIndex, std::size_t p) {
    ConvertedPrimitive& converted = *primitives_[static_cast<std::size_t>(meshIndex)][p];
    if (!converted.mirrored)
      converted.mirrored = std::make_shared<const Mesh>(gltf::mirroredMesh(*converted.mesh));
    return converted.mirrored;
  }

  // ---- Materials ---------------------------------------------------------------------------

  const tg::Material& gltfMaterial(int index, const std::string& usedAt) const {
    static const tg::Material kDefault;
    if (index >= static_cast<int>(model_.materials.size()))
      fail(at(usedAt, "material"), std::to_string(index), "no such material");
    return index < 0 ? kDefault : model_.materials[static_cast<std::size_t>(index)];
  }

  static std::string materialField(int index) {
    return index < 0 ? std::string("(default material)")
                     : at(std::string("materials"), static_cast<std::size_t>(index));
  }

  // The material's textureInfos, parsed once per material.
  const MaterialPlan& materialPlan(int index, const std::string& usedAt) {
    const tg::Material& m = gltfMaterial(index, usedAt);
    auto [it, inserted] = plans_.try_emplace(index);
    if (!inserted) return it->second;
    MaterialPlan& plan = it->second;
    const std::string field = materialField(index);
    const tg::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    const auto use = [&](TextureSlot slot, const std::string& name, int texture, int texCoord,
                         const tg::ExtensionMap& extensions) {
      plan.fields[slot] = at(field, name);
      plan.uses[slot] = textures_.use(texture, texCoord, extensions, plan.fields[slot]);
    };
    use(kBaseColor, "pbrMetallicRoughness.baseColorTexture", pbr.baseColorTexture.index,
        pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions);
    use(kMetallicRoughness, "pbrMetallicRoughness.metallicRoughnessTexture",
        pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
        pbr.metallicRoughnessTexture.extensions);
    use(kNormal, "normalTexture", m.normalTexture.index, m.normalTexture.texCoord,
        m.normalTexture.extensions);
    use(kOcclusion, "occlusionTexture", m.occlusionTexture.index, m.occlusionTexture.texCoord,
        m.occlusionTexture.extensions);
    use(kEmissive, "emissiveTexture", m.emissiveTexture.index, m.emissiveTexture.texCoord,
        m.emissiveTexture.extensions);
    if (plan.uses[kNormal]) {
      const double scale = m.normalTexture.scale;
      if (!std::isfinite(scale) || std::abs(scale) > 1e6)
        fail(at(plan.fields[kNormal], "scale"), detail::numberText(scale),
             "must be finite (at most 1e6)");
      plan.normalScale = static_cast<float>(scale);
    }
    if (plan.uses[kOcclusion]) {
      const double strength = m.occlusionTexture.strength;
      if (!std::isfinite(strength) || strength < 0.0 || strength > 1.0)
        fail(at(plan.fields[kOcclusion], "strength"), detail::numberText(strength),
             "must be in [0, 1]");
      plan.occlusionStrength = static_cast<float>(strength);
    }
    return plan;
  }

  // The material's factors, checked once per material.
  const MaterialFactors& factors(int index, const std::string& usedAt) {
    const tg::Material& m = gltfMaterial(index, usedAt);
    auto [it, inserted] = factors_.try_emplace(index);
    if (!inserted) return it->second;
    MaterialFactors& f = it->second;
    const std::string field = materialField(index);
    const tg::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    auto unit = [&](double v, const std::string& name) {
      if (!std::isfinite(v) || v < 0.0 || v > 1.0)
        fail(name, detail::numberText(v), "must be in [0, 1]");
      return v;
    };
    if (pbr.baseColorFactor.size() != 4)
      fail(at(field, "pbrMetallicRoughness.baseColorFactor"),
           std::to_string(pbr.baseColorFactor.size()) + " numbers", "expected 4");
    for (int c = 0; c < 4; ++c)
      f.base[c] = unit(pbr.baseColorFactor[static_cast<std::size_t>(c)],
                       at(field, "pbrMetallicRoughness.baseColorFactor"));
    f.metallic = unit(pbr.metallicFactor, at(field, "pbrMetallicRoughness.metallicFactor"));
    f.roughness = unit(pbr.roughnessFactor, at(field, "pbrMetallicRoughness.roughnessFactor"));
    if (!m.emissiveFactor.empty()) {
      if (m.emissiveFactor.size() != 3)
        fail(at(field, "emissiveFactor"), std::to_string(m.emissiveFactor.size()) + " numbers",
             "expected 3");
      for (int c = 0; c < 3; ++c)
        f.emissive[c] =
            unit(m.emissiveFactor[static_cast<std::size_t>(c)], at(field, "emissiveFactor"));
    }
    if (const auto strength = m.extensions.find("KHR_materials_emissive_strength");
        strength != m.extensions.end() && strength->second.Has("emissiveStrength") &&
        strength->second.Get("emissiveStrength").IsNumber()) {
      const double s = strength->second.Get("emissiveStrength").GetNumberAsDouble();
      if (!std::isfinite(s) || s < 0.0)
        fail(at(field, "extensions.KHR_materials_emissive_strength.emissiveStrength"),
             detail::numberText(s), "must be >= 0");
      f.emissive *= s;
      if (glm::any(glm::greaterThan(f.emissive, glm::dvec3(1.0)))) {
        warn(field + ": emission over 1 is clamped to 1 (the lecture's colours are in [0, 1])");
        f.emissive = glm::min(f.emissive, glm::dvec3(1.0));
      }
    }
    if (m.alphaMode == "BLEND") {
      f.alphaMode = AlphaMode::Blend;
    } else if (m.alphaMode == "MASK") {
      if (!std::isfinite(m.alphaCutoff) || m.alphaCutoff < 0.0)
        fail(at(field, "alphaCutoff"), detail::numberText(m.alphaCutoff), "must be >= 0");
      f.alphaMode = AlphaMode::Mask;
      f.alphaCutoff = m.alphaCutoff;
    } else if (m.alphaMode != "OPAQUE") {
      fail(at(field, "alphaMode"), "\"" + m.alphaMode + "\"", "expected OPAQUE, MASK or BLEND");
    }
    f.doubleSided = m.doubleSided;
    return f;
  }

  // The surface material of glTF material `index` for a primitive with (or without) each
  // TEXCOORD set, made once and shared: a texture whose set the primitive lacks is dropped.
  std::shared_ptr<const SurfaceMaterial> surfaceMaterial(int index, const MaterialPlan& plan,
                                                         const MaterialFactors& f, bool set0,
                                                         bool set1, const std::string& usedAt) {
    auto& cached = surfaces_[{index, (set0 ? 1 : 0) | (set1 ? 2 : 0)}];
    if (cached) return cached;
    auto surface = std::make_shared<SurfaceMaterial>();
    surface->baseColorFactor = glm::vec4(f.base);
    surface->metallicFactor = static_cast<float>(f.metallic);
    surface->roughnessFactor = static_cast<float>(f.roughness);
    surface->emissiveFactor = glm::vec3(f.emissive);
    surface->normalScale = plan.normalScale;
    surface->occlusionStrength = plan.occlusionStrength;
    surface->alphaMode = f.alphaMode;
    surface->alphaCutoff = static_cast<float>(f.alphaCutoff);
    std::optional<TextureBinding>* slots[kSlotCount] = {
        &surface->baseColor, &surface->metallicRoughness, &surface->normal, &surface->occlusion,
        &surface->emissive};
    for (int slot = 0; slot < kSlotCount; ++slot) {
      const std::optional<gltf::TextureUse>& use = plan.uses[static_cast<std::size_t>(slot)];
      if (!use) continue;
      const std::string& field = plan.fields[static_cast<std::size_t>(slot)];
      if (!(use->texCoord == 0 ? set0 : set1)) {
        warn(field + " reads TEXCOORD_" + std::to_string(use->texCoord) + ", which " + usedAt +
             " lacks: drawn without this texture");
        continue;
      }
      *slots[slot] = textures_.bind(*use, field);
    }
    cached = std::move(surface);
    return cached;
  }

  // The lecture's fields from the factors (docs/GLTF.md, "Materials"); with a surface material
  // COLOR_0 is applied per fragment and not averaged in. Returns false when the primitive is
  // not drawn: MASK with one alpha per primitive under the cut-off.
  bool mapMaterial(const MaterialFactors& f, std::shared_ptr<const SurfaceMaterial> surface,
                   bool perFragmentAlpha, ConvertedPrimitive& out) const {
    const glm::dvec4 base = f.base;
    Material& material = out.material;
    // F0 = k_s; the diffuse keeps what the Fresnel term leaves (docs/GLTF.md, "Materials").
    const glm::dvec3 specular = glm::mix(glm::dvec3(0.04), glm::dvec3(base), f.metallic);
    const glm::dvec3 diffuse = glm::dvec3(base) * (1.0 - f.metallic) * (glm::dvec3(1.0) - specular);
    material.diffuse = glm::vec4(glm::vec3(diffuse), 1.0f);
    material.ambient = glm::vec4(glm::vec3(diffuse), 1.0f);
    material.specular = glm::vec4(glm::vec3(specular), 1.0f);
    material.emission = glm::vec4(glm::vec3(f.emissive), 1.0f);
    material.shininess = shininessFromRoughness(static_cast<float>(f.roughness));
    material.surface = std::move(surface);
    if (f.alphaMode == AlphaMode::Blend) {
      material.diffuse.a = static_cast<float>(base.a);
    } else if (f.alphaMode == AlphaMode::Mask && !perFragmentAlpha) {
      // One alpha for the whole primitive: all of it passes the cut-off or none of it does.
      if (base.a < f.alphaCutoff) return false;
    }
    out.twoSided = f.doubleSided;
    out.cull = f.doubleSided ? CullMode::None : CullMode::Back;
    return true;
  }

  // ---- Objects, lights, cameras ----------------------------------------------------------

  void addNodeMeshes(int nodeIndex) {
    const auto i = static_cast<std::size_t>(nodeIndex);
    const tg::Node& node = model_.nodes[i];
    if (node.mesh < 0) return;
    if (static_cast<std::size_t>(node.mesh) >= model_.meshes.size())
      fail(at(at(std::string("nodes"), i), "mesh"), std::to_string(node.mesh), "no such mesh");
    if (node.skin >= 0)
      warn(at(std::string("nodes"), i) + ": skinning is ignored (drawn in its bind pose)");
    const glm::dmat4& world = out_.nodes[i].world;
    const bool mirror = glm::determinant(glm::dmat3(world)) < 0.0;
    // glTF: a mirroring transform turns the winding; Facet draws the mirrored mesh (x negated,
    // winding reversed) under world * diag(-1, 1, 1), which puts every vertex where it was.
    const glm::dmat4 model =
        mirror ? world * glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, 1.0, 1.0)) : world;
    const std::string label = node.name.empty() ? at(std::string("nodes"), i) : node.name;
    const tg::Mesh& mesh = model_.meshes[static_cast<std::size_t>(node.mesh)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const ConvertedPrimitive& converted = primitive(node.mesh, p);
      // At most maxObjects: traverse() counted every primitive before any was converted.
      if (!converted.mesh) continue;
      instancedTriangles_ += converted.mesh->triangleCount();
      if (instancedTriangles_ > options_.limits.maxTriangles)
        fail(at(std::string("nodes"), i), label,
             "the scene's triangles exceed the limit of " +
                 std::to_string(options_.limits.maxTriangles));
      Object object;
      object.name = p == 0 ? label : label + "#" + std::to_string(p);
      object.shape.kind = ShapeKind::Mesh;
      object.mesh = mirror ? mirroredMesh(node.mesh, p) : converted.mesh;
      object.model = glm::mat4(model);
      detail::checkModelMatrix(object.model, source_,
                               at(std::string("nodes"), i) + " (world transform)");
      object.material = converted.material;
      object.twoSided = converted.twoSided;
      object.cull = converted.cull;
      if (out_.nodes[i].object < 0)
        out_.nodes[i].object = static_cast<int>(out_.scene.objects.size());
      out_.objectMaterials.push_back(converted.gltfMaterial);
      out_.objectNodes.push_back(nodeIndex);
      out_.scene.objects.push_back(std::move(object));
      ++work_.objectsMade;
    }
  }

  void addNodeLight(int nodeIndex) {
    const auto i = static_cast<std::size_t>(nodeIndex);
    const auto extension = model_.nodes[i].extensions.find("KHR_lights_punctual");
    if (extension == model_.nodes[i].extensions.end()) return;
    const std::string field = at(std::string("nodes"), i) + ".extensions.KHR_lights_punctual.light";
    const tg::Value& value = extension->second;
    if (!value.IsObject() || !value.Has("light") || !value.Get("light").IsInt())
      fail(field, "(missing)", "expected the index of a light");
    const int lightIndex = value.Get("light").GetNumberAsInt();
    if (lightIndex < 0 || static_cast<std::size_t>(lightIndex) >= model_.lights.size())
      fail(field, std::to_string(lightIndex), "no such light in KHR_lights_punctual.lights");
    if (out_.scene.lights.size() >= static_cast<std::size_t>(kMaxLights))
      fail(field, std::to_string(lightIndex),
           "more than " + std::to_string(kMaxLights) + " lights in the scene (Facet's limit)");
    Light light = mapLight(static_cast<std::size_t>(lightIndex));
    const GltfNode& node = out_.nodes[i];
    // The light sits at the node's origin and shines down its -Z.
    if (node.object >= 0) {
      // Attached to the node's first object, whose model is the node's world transform (times
      // diag(-1, 1, 1) for a mirroring one, which leaves the origin and the Z axis as they are).
      light.attachment = LightAttachment::Node;
      light.node = node.object;
      light.spotDirection = glm::vec3(0.0f, 0.0f, -1.0f);
      if (light.directional()) light.position = glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
    } else {
      const glm::dvec3 origin = glm::dvec3(node.world[3]);
      const glm::dvec3 axis = glm::dmat3(node.world) * glm::dvec3(0.0, 0.0, -1.0);
      const double length = glm::length(axis);
      if (!(length > 0.0) || !std::isfinite(length))
        fail(at(std::string("nodes"), i), "(world transform)",
             "the light's direction is undefined (zero scale)");
      light.attachment = LightAttachment::World;
      light.spotDirection = glm::vec3(axis / length);
      light.position = light.directional() ? glm::vec4(glm::vec3(-axis / length), 0.0f)
                                           : glm::vec4(glm::vec3(origin), 1.0f);
    }
    out_.scene.lights.push_back(light);
  }

  Light mapLight(std::size_t index) {
    const tg::Light& l = model_.lights[index];
    const std::string field = at(std::string("extensions.KHR_lights_punctual.lights"), index);
    Light light;
    glm::dvec3 colour(1.0);
    if (!l.color.empty()) {
      if (l.color.size() != 3)
        fail(at(field, "color"), std::to_string(l.color.size()) + " numbers", "expected 3");
      for (int c = 0; c < 3; ++c) {
        colour[c] = l.color[static_cast<std::size_t>(c)];
        if (!std::isfinite(colour[c]) || colour[c] < 0.0 || colour[c] > 1.0)
          fail(at(field, "color"), detail::numberText(colour[c]),
               "every component must be in [0, 1]");
      }
    }
    const double intensity = l.intensity;
    if (!std::isfinite(intensity) || intensity < 0.0 || intensity > 1e30)
      fail(at(field, "intensity"), detail::numberText(intensity), "must be in [0, 1e30]");
    if (!std::isfinite(l.range) || l.range < 0.0 || l.range > 1e30)
      fail(at(field, "range"), detail::numberText(l.range), "must be > 0 (or absent)");
    light.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    if (l.type == "directional") {
      glm::dvec3 radiance = colour * intensity;
      if (glm::any(glm::greaterThan(radiance, glm::dvec3(1.0)))) {
        warn(field + ": a directional light's colour x intensity over 1 is clamped to 1");
        radiance = glm::min(radiance, glm::dvec3(1.0));
      }
      light.diffuse = light.specular = glm::vec4(glm::vec3(radiance), 1.0f);
      light.position = glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
      return light;
    }
    if (l.type != "point" && l.type != "spot")
      fail(at(field, "type"), "\"" + l.type + "\"", "expected directional, point or spot");
    light.position = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    // Inverse-square with the intensity (candela) folded in: I / d^2 = 1 / ((1 / I) d^2).
    const float c = intensity > 0.0 ? static_cast<float>(1.0 / intensity) : 0.0f;
    if (c > 0.0f && std::isfinite(c)) {
      light.diffuse = light.specular = glm::vec4(glm::vec3(colour), 1.0f);
      light.attenuation = glm::vec3(0.0f, 0.0f, c);
    } else {
      light.diffuse = light.specular = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    }
    light.falloff = options_.lightFalloff;
    light.range = options_.lightFalloff == LightFalloff::Gltf ? static_cast<float>(l.range) : 0.0f;
    if (l.type == "spot") {
      const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
      if (!std::isfinite(outer) || !(outer > 0.0) || outer > std::numbers::pi / 2)
        fail(at(field, "spot.outerConeAngle"), detail::numberText(outer), "must be in (0, pi/2]");
      if (!std::isfinite(inner) || inner < 0.0 || !(inner < outer))
        fail(at(field, "spot.innerConeAngle"), detail::numberText(inner),
             "must be in [0, outerConeAngle)");
      light.spotCutoffDegrees =
          std::min(static_cast<float>(outer * 180.0 / std::numbers::pi), 90.0f);
      if (options_.lightFalloff == LightFalloff::Gltf) {
        light.spotInnerDegrees =
            std::min(static_cast<float>(inner * 180.0 / std::numbers::pi), light.spotCutoffDegrees);
      } else {
        light.spotExponent =
            spotExponentFromCone(static_cast<float>(inner), static_cast<float>(outer));
      }
    }
    return light;
  }

  void chooseCamera(const std::vector<int>& order) {
    int cameraNode = -1;
    const std::string& wanted = options_.camera;
    if (!wanted.empty()) {
      int camera = -1;
      const bool digits = std::all_of(wanted.begin(), wanted.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      });
      if (digits && wanted.size() < 10) {
        camera = std::stoi(wanted);
        if (static_cast<std::size_t>(camera) >= model_.cameras.size())
          fail("cameras", "\"" + wanted + "\"",
               "no such camera (the file has " + std::to_string(model_.cameras.size()) + ")");
      } else {
        for (std::size_t i = 0; i < model_.cameras.size(); ++i) {
          if (model_.cameras[i].name != wanted) continue;
          if (camera >= 0)
            fail("cameras", "\"" + wanted + "\"", "more than one camera has this name");
          camera = static_cast<int>(i);
        }
        if (camera < 0) fail("cameras", "\"" + wanted + "\"", "no camera has this name");
      }
      for (int node : order) {
        if (model_.nodes[static_cast<std::size_t>(node)].camera == camera) {
          cameraNode = node;
          break;
        }
      }
      if (cameraNode < 0)
        fail(at(std::string("cameras"), static_cast<std::size_t>(camera)), "\"" + wanted + "\"",
             "no node of the scene carries this camera");
    } else {
      for (int node : order) {
        if (model_.nodes[static_cast<std::size_t>(node)].camera >= 0) {
          cameraNode = node;
          break;
        }
      }
    }
    const auto [low, high] = bounds();
    if (cameraNode < 0) {
      frameBounds(low, high);
      return;
    }
    const auto n = static_cast<std::size_t>(cameraNode);
    const int cameraIndex = model_.nodes[n].camera;
    if (static_cast<std::size_t>(cameraIndex) >= model_.cameras.size())
      fail(at(at(std::string("nodes"), n), "camera"), std::to_string(cameraIndex),
           "no such camera");
    const tg::Camera& camera = model_.cameras[static_cast<std::size_t>(cameraIndex)];
    const std::string field = at(std::string("cameras"), static_cast<std::size_t>(cameraIndex));
    const glm::dmat4& world = out_.nodes[n].world;
    const glm::dvec3 eye(world[3]);
    const glm::dvec3 forward = glm::dmat3(world) * glm::dvec3(0.0, 0.0, -1.0);
    const glm::dvec3 up = glm::dmat3(world) * glm::dvec3(0.0, 1.0, 0.0);
    if (!(glm::length(forward) > 0.0) || !(glm::length(up) > 0.0))
      fail(at(std::string("nodes"), n), "(world transform)",
           "the camera's orientation is undefined");
    Camera& c = out_.scene.camera;
    c.position = glm::vec3(eye);
    c.target = glm::vec3(eye + glm::normalize(forward));
    c.up = glm::vec3(glm::normalize(up));
    // How far the scene reaches from the eye: a far plane for glTF's infinite projection.
    double reach = 0.0;
    for (int k = 0; k < 8; ++k) {
      const glm::dvec3 corner((k & 1) ? high.x : low.x, (k & 2) ? high.y : low.y,
                              (k & 4) ? high.z : low.z);
      reach = std::max(reach, glm::length(corner - eye));
    }
    if (camera.type == "perspective") {
      const tg::PerspectiveCamera& p = camera.perspective;
      const double fov = p.yfov * 180.0 / std::numbers::pi;
      if (!std::isfinite(fov) || !(fov > 0.0) || !(fov < 180.0))
        fail(at(field, "perspective.yfov"), detail::numberText(p.yfov),
             "must be in (0, pi) radians");
      if (!std::isfinite(p.znear) || !(p.znear > 0.0))
        fail(at(field, "perspective.znear"), detail::numberText(p.znear), "must be > 0");
      c.projection = Camera::Projection::Perspective;
      c.fovYDegrees = static_cast<float>(fov);
      c.nearPlane = static_cast<float>(p.znear);
      if (p.zfar > 0.0) {
        if (!std::isfinite(p.zfar) || !(p.zfar > p.znear))
          fail(at(field, "perspective.zfar"), detail::numberText(p.zfar),
               "must be greater than znear");
        c.farPlane = static_cast<float>(p.zfar);
      } else {
        c.farPlane = static_cast<float>(std::max(2.0 * reach, 2.0 * p.znear));
      }
    } else if (camera.type == "orthographic") {
      const tg::OrthographicCamera& o = camera.orthographic;
      if (!std::isfinite(o.ymag) || o.ymag == 0.0)
        fail(at(field, "orthographic.ymag"), detail::numberText(o.ymag), "must be non-zero");
      if (!std::isfinite(o.znear) || o.znear < 0.0)
        fail(at(field, "orthographic.znear"), detail::numberText(o.znear), "must be >= 0");
      if (!std::isfinite(o.zfar) || !(o.zfar > o.znear))
        fail(at(field, "orthographic.zfar"), detail::numberText(o.zfar),
             "must be greater than znear");
      c.projection = Camera::Projection::Orthographic;
      c.orthoHeight = static_cast<float>(2.0 * std::abs(o.ymag));
      // Facet's near plane must be positive; glTF allows 0.
      c.nearPlane = static_cast<float>(o.znear > 0.0 ? o.znear : o.zfar * 1e-6);
      c.farPlane = static_cast<float>(o.zfar);
    } else {
      fail(at(field, "type"), "\"" + camera.type + "\"", "expected perspective or orthographic");
    }
    out_.cameraFromFile = true;
    detail::checkCamera(c, source_, field);
  }

  std::pair<glm::dvec3, glm::dvec3> bounds() const {
    glm::dvec3 low(std::numeric_limits<double>::max()), high(-std::numeric_limits<double>::max());
    for (const Object& object : out_.scene.objects) {
      const glm::dmat4 model(object.model);
      for (const glm::vec3& p : object.mesh->positions) {
        const glm::dvec3 w(model * glm::dvec4(glm::dvec3(p), 1.0));
        low = glm::min(low, w);
        high = glm::max(high, w);
      }
    }
    return {low, high};
  }

  // The default view: from the front (+Z), 30 degrees to the right and 25 above, at the distance
  // where the bounding sphere fits the 45-degree field of view.
  void frameBounds(const glm::dvec3& low, const glm::dvec3& high) {
    const glm::dvec3 centre = (low + high) * 0.5;
    double radius = glm::length(high - low) * 0.5;
    if (!(radius > 1e-9) || !std::isfinite(radius)) radius = 1.0;
    const double degree = std::numbers::pi / 180.0;
    const double fov = 45.0;
    const double distance = radius / std::sin(fov * 0.5 * degree) * 1.05;
    const glm::dvec3 direction(std::sin(30.0 * degree) * std::cos(25.0 * degree),
                               std::sin(25.0 * degree),
                               std::cos(30.0 * degree) * std::cos(25.0 * degree));
    Camera& c = out_.scene.camera;
    c.projection = Camera::Projection::Perspective;
    c.fovYDegrees = static_cast<float>(fov);
    c.position = glm::vec3(centre + direction * distance);
    c.target = glm::vec3(centre);
    c.up = glm::vec3(0.0f, 1.0f, 0.0f);
    c.nearPlane = static_cast<float>(std::max(distance - 1.5 * radius, 0.01 * distance));
    c.farPlane = static_cast<float>(distance + 1.5 * radius);
    detail::checkCamera(c, source_, "(framing camera)");
  }

  void addHeadlight() {
    // A key light beside the camera: a point light up and to the right of the eye, as far from
    // it as the eye is from the model's centre, so that flat faces shade across their width
    // (a directional light gives a plane one colour).
    Light light;
    light.attachment = LightAttachment::Camera;
    const auto [low, high] = bounds();
    double distance = glm::length(glm::dvec3(out_.scene.camera.position) - (low + high) * 0.5);
    if (!(distance > 0.0) || !std::isfinite(distance)) distance = 1.0;
    light.position =
        glm::vec4(glm::vec3(glm::normalize(glm::dvec3(0.3, 0.5, 1.0)) * distance), 1.0f);
    light.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    out_.scene.lights.push_back(light);
    out_.scene.globalAmbient = glm::vec4(0.1f, 0.1f, 0.1f, 1.0f);
    warn("the file has no lights: a headlight and a global ambient of 0.1 were added");
  }

  void reportUnused() {
    if (!model_.animations.empty()) warn("animations are ignored (the scene is drawn at rest)");
    // Extensions the file uses that change nothing Facet reads (it draws without them).
    static const std::set<std::string> kRead = {"KHR_lights_punctual",
                                                "KHR_materials_emissive_strength",
                                                "KHR_texture_transform", "KHR_mesh_quantization"};
    std::string ignored;
    for (const std::string& name : model_.extensionsUsed)
      if (!kRead.count(name)) ignored += (ignored.empty() ? "" : ", ") + name;
    if (!ignored.empty()) warn("extensions ignored (drawn without them): " + ignored);
  }

  const tg::Model& model_;
  const std::string& source_;
  const GltfOptions& options_;
  GltfModel& out_;
  gltf::LoadWork& work_;
  std::size_t primitivesToDraw_ = 0;
  std::string sceneField_ = "scenes";
  std::string sceneValue_ = "(none)";
  std::vector<std::vector<std::unique_ptr<ConvertedPrimitive>>> primitives_;
  gltf::TextureTable textures_;
  bool quantization_ = false;    // the file uses KHR_mesh_quantization
  std::set<int> boundsChecked_;  // POSITION accessors whose min and max were compared
  std::map<int, MaterialPlan> plans_;
  std::map<int, MaterialFactors> factors_;
  std::map<std::pair<int, int>, std::shared_ptr<const SurfaceMaterial>> surfaces_;
  std::uint64_t verticesRead_ = 0;
  std::uint64_t indicesRead_ = 0;
  std::uint64_t trianglesMade_ = 0;
  std::uint64_t instancedTriangles_ = 0;
};

}  // namespace

bool isGltfPath(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".gltf" || extension == ".glb";
}

GltfModel parseGltf(const std::uint8_t* bytes, std::size_t size, const std::string& source,
                    const std::filesystem::path& baseDir, const GltfOptions& options) {
  return gltf::parseGltfCounted(bytes, size, source, baseDir, options, nullptr);
}

GltfModel gltf::parseGltfCounted(const std::uint8_t* bytes, std::size_t size,
                                 const std::string& source, const std::filesystem::path& baseDir,
                                 const GltfOptions& options, LoadWork* work) {
  LoadWork uncounted;
  LoadWork& counted = work ? *work : uncounted;
  GltfModel result;
  if (size > options.limits.maxFileBytes) {
    throw InputError(source, "file", std::to_string(size) + " bytes",
                     "too large for a glTF file (limit " +
                         std::to_string(options.limits.maxFileBytes) + " bytes)");
  }
  gltf::FileGuard guard(source, baseDir, options);
  const bool binary = gltf::looksLikeGlb(bytes, size);
  gltf::GlbLayout glb;
  std::optional<std::string> amended;
  if (binary) {
    glb = gltf::checkGlb(bytes, size, source);
    amended =
        gltf::precheckDocument(reinterpret_cast<const char*>(bytes + glb.jsonOffset),
                               glb.jsonLength, source, options.limits, true, glb.binLength,
                               guard.allowsParentSegments(), result.warnings, &counted.jsonValues);
  } else {
    amended = gltf::precheckDocument(reinterpret_cast<const char*>(bytes), size, source,
                                     options.limits, false, 0, guard.allowsParentSegments(),
                                     result.warnings, &counted.jsonValues);
  }
  // Valid glTF that tinygltf 2.7 refuses goes to it amended (precheck.hpp); the checks above
  // were made on the file as written.
  std::vector<std::uint8_t> rebuilt;
  std::size_t glbLength = glb.length;
  if (amended) {
    if (binary) {
      rebuilt = gltf::rebuildGlb(bytes, glb, *amended);
    } else {
      rebuilt.assign(amended->begin(), amended->end());
    }
    bytes = rebuilt.data();
    size = rebuilt.size();
    glbLength = rebuilt.size();
  }

  tg::TinyGLTF loader;
  std::vector<gltf::EmbeddedImage> images;
  loader.SetImageLoader(&recordImage, &images);
  loader.SetFsCallbacks(guard.callbacks());
  tg::Model model;
  std::string error, warning;
  bool loaded = false;
  try {
    loaded = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes,
                                                  static_cast<unsigned int>(glbLength),
                                                  guard.baseDirText())
                    : loader.LoadASCIIFromString(
                          &model, &error, &warning, reinterpret_cast<const char*>(bytes),
                          static_cast<unsigned int>(size), guard.baseDirText());
  } catch (const std::exception& e) {
    throw InputError(source, "(document)", "", std::string("glTF: ") + e.what());
  }
  if (!guard.refusal().empty()) {
    throw InputError(source, "uri", "\"" + guard.refusedPath() + "\"", guard.refusal());
  }
  if (!loaded) throw InputError(source, "(document)", "", "glTF: " + trimmed(error));
  if (!warning.empty()) result.warnings.push_back(source + ": " + trimmed(warning));

  Converter(model, source, options, result, counted, guard, images).run();
  return result;
}

GltfModel loadGltf(const std::filesystem::path& path, const GltfOptions& options) {
  const std::string source = path.string();
  const std::vector<std::uint8_t> bytes =
      gltf::readFileCapped(path, options.limits.maxFileBytes, source);
  std::filesystem::path baseDir = path.parent_path();
  if (baseDir.empty()) baseDir = ".";
  return parseGltf(bytes.data(), bytes.size(), source, baseDir, options);
}

}  // namespace facet
