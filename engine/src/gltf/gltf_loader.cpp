// glTF to Scene: the container and JSON are checked first (precheck.cpp), tinygltf parses with
// Facet's file callbacks (file_guard.cpp) and an image loader that only records, and then every
// accessor is bounds-checked here before a single element is read.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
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

struct ImageRecord {
  int index;
  std::string mimeType;
  int bytes;
};

// tinygltf's image hook: note that the image exists, never look at its bytes.
bool recordImage(tg::Image* image, const int index, std::string*, std::string*, int, int,
                 const unsigned char*, int size, void* records) {
  static_cast<std::vector<ImageRecord>*>(records)->push_back({index, image->mimeType, size});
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
struct AccessorView {
  const std::uint8_t* data = nullptr;  // null: no buffer view, every element is zero
  std::size_t count = 0;
  std::size_t stride = 0;
  int componentType = 0;
  int components = 0;
  bool normalized = false;

  double component(std::size_t element, int c) const {
    if (!data) return 0.0;
    const std::uint8_t* p =
        data + element * stride + static_cast<std::size_t>(c) * componentBytes(componentType);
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
  std::uint32_t index(std::size_t element) const {
    if (!data) return 0;
    const std::uint8_t* p = data + element * stride;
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

struct VertexKey {
  std::uint32_t position;
  std::array<std::uint32_t, 3> normal;
  bool operator==(const VertexKey& other) const {
    return position == other.position && normal == other.normal;
  }
};
struct VertexKeyHash {
  std::size_t operator()(const VertexKey& key) const noexcept {
    std::size_t hash = key.position * 0x9E3779B97F4A7C15ull;
    for (std::uint32_t n : key.normal) hash = (hash ^ n) * 1099511628211ull;
    return hash;
  }
};

class Converter {
 public:
  Converter(const tg::Model& model, const std::string& source, const GltfOptions& options,
            GltfModel& out, gltf::LoadWork& work)
      : model_(model), source_(source), options_(options), out_(out), work_(work) {}

  void run() {
    out_.nodes.resize(model_.nodes.size());
    for (std::size_t i = 0; i < model_.nodes.size(); ++i) out_.nodes[i].name = model_.nodes[i].name;
    for (const tg::Material& material : model_.materials)
      out_.materialNames.push_back(material.name);
    const std::vector<int> order = traverse(roots());
    primitives_.resize(model_.meshes.size());
    for (int node : order) addNodeMeshes(node);
    if (out_.scene.objects.empty()) {
      throw InputError(source_, sceneField_, sceneValue_,
                       "the scene has no triangles to draw (no node with a triangle mesh)");
    }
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

  AccessorView view(int accessorIndex, const std::string& usedAt, std::initializer_list<int> types,
                    std::initializer_list<int> componentTypes, bool requireUnnormalized) const {
    if (accessorIndex < 0 || static_cast<std::size_t>(accessorIndex) >= model_.accessors.size())
      fail(usedAt, std::to_string(accessorIndex), "no such accessor");
    const tg::Accessor& accessor = model_.accessors[static_cast<std::size_t>(accessorIndex)];
    const std::string field = at(std::string("accessors"), static_cast<std::size_t>(accessorIndex));
    if (accessor.sparse.isSparse)
      fail(at(field, "sparse"), "{...}", "sparse accessors are not supported");
    if (std::find(types.begin(), types.end(), accessor.type) == types.end()) {
      std::string allowed;
      for (int t : types) allowed += (allowed.empty() ? "" : " or ") + std::string(typeName(t));
      fail(at(field, "type"), typeName(accessor.type),
           "used as " + usedAt + ", which must be " + allowed);
    }
    if (std::find(componentTypes.begin(), componentTypes.end(), accessor.componentType) ==
        componentTypes.end()) {
      fail(at(field, "componentType"), std::to_string(accessor.componentType),
           "not a component type allowed for " + usedAt);
    }
    if (requireUnnormalized && accessor.normalized)
      fail(at(field, "normalized"), "true", "not allowed for " + usedAt);
    if (accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !accessor.normalized &&
        !requireUnnormalized) {
      fail(at(field, "normalized"), "false",
           usedAt + " with integer components must be normalized");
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
      return v;  // glTF: an accessor without a buffer view is all zeros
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
    if (bv.byteOffset > bufferSize || bv.byteLength > bufferSize - bv.byteOffset) {
      fail(viewField,
           "bytes " + std::to_string(bv.byteOffset) + " + " + std::to_string(bv.byteLength),
           "past the end of buffer " + std::to_string(bv.buffer) + " (" +
               std::to_string(bufferSize) + " bytes)");
    }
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
    return v;
  }

  void spendVertices(std::uint64_t count, const std::string& field) {
    verticesRead_ += count;
    if (verticesRead_ > options_.limits.maxVertices) {
      fail(field, std::to_string(count) + " elements",
           "the model's vertices exceed the limit of " +
               std::to_string(options_.limits.maxVertices));
    }
  }

  std::vector<glm::vec3> readVec3(int accessorIndex, const std::string& usedAt) {
    const AccessorView v =
        view(accessorIndex, usedAt, {TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false);
    spendVertices(v.count, usedAt);
    std::vector<glm::vec3> values(v.count);
    for (std::size_t e = 0; e < v.count; ++e) {
      for (int c = 0; c < 3; ++c) {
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
      fail(at(prefix, "mode"), std::to_string(mode) + " (" + modeName(mode) + ")",
           "points and lines are not drawn: Facet renders triangles only");
    }
    if (!prim.targets.empty()) warn(prefix + ": morph targets are ignored");
    const auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end())
      fail(at(prefix, "attributes.POSITION"), "(missing)", "a primitive needs positions");
    const std::vector<glm::vec3> positions =
        readVec3(position->second, at(prefix, "attributes.POSITION"));

    std::vector<glm::vec3> normals;
    if (const auto normal = prim.attributes.find("NORMAL"); normal != prim.attributes.end()) {
      normals = readVec3(normal->second, at(prefix, "attributes.NORMAL"));
      if (normals.size() != positions.size())
        fail(at(prefix, "attributes.NORMAL"), std::to_string(normals.size()) + " normals",
             "needs one per position (" + std::to_string(positions.size()) + ")");
    }

    glm::dvec4 colour(1.0);
    if (const auto c0 = prim.attributes.find("COLOR_0"); c0 != prim.attributes.end())
      colour = averageColour(c0->second, at(prefix, "attributes.COLOR_0"), positions.size());

    // The vertex indices of the draw order, then the triangle list.
    std::vector<std::uint32_t> order;
    if (prim.indices >= 0) {
      const AccessorView v =
          view(prim.indices, at(prefix, "indices"), {TINYGLTF_TYPE_SCALAR},
               {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
               true);
      indicesRead_ += v.count;
      if (indicesRead_ > 3 * options_.limits.maxTriangles + 2)
        fail(at(prefix, "indices"), std::to_string(v.count) + " indices",
             "the model's indices exceed the limit of 3 x " +
                 std::to_string(options_.limits.maxTriangles));
      order.reserve(v.count);
      for (std::size_t e = 0; e < v.count; ++e) {
        order.push_back(v.index(e));
        if (order[e] >= positions.size())
          fail(at(std::string("accessors"), static_cast<std::size_t>(prim.indices)),
               "element " + std::to_string(e) + " = " + std::to_string(order[e]),
               "index out of range for " + std::to_string(positions.size()) + " positions (" +
                   at(prefix, "indices") + ")");
      }
    } else {
      order.reserve(positions.size());
      for (std::size_t i = 0; i < positions.size(); ++i)
        order.push_back(static_cast<std::uint32_t>(i));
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
    const bool drawn = mapMaterial(prim.material, colour, prefix, *result);
    if (!drawn || triangles.empty()) return result;

    Mesh mesh;
    if (!normals.empty()) {
      mesh.positions = positions;
      mesh.normals = normals;
      mesh.indices = std::move(triangles);
    } else if (options_.missingNormals == GltfNormals::Smooth) {
      mesh = smoothMesh(positions, triangles, prefix);
    } else {
      mesh = flatMesh(positions, triangles);
    }
    result->mesh = std::make_shared<const Mesh>(std::move(mesh));
    return result;
  }

  // The mesh reflected in x with its winding reversed: drawn under world * diag(-1, 1, 1) it
  // covers what the original covers under a mirroring world, with counter-clockwise in front.
  std::shared_ptr<const Mesh> mirroredMesh(int meshIndex, std::size_t p) {
    ConvertedPrimitive& converted = *primitives_[static_cast<std::size_t>(meshIndex)][p];
    if (!converted.mirrored) {
      Mesh mirrored = *converted.mesh;
      for (glm::vec3& v : mirrored.positions) v.x = -v.x;
      for (glm::vec3& n : mirrored.normals) n.x = -n.x;
      for (std::size_t t = 0; t + 2 < mirrored.indices.size(); t += 3)
        std::swap(mirrored.indices[t + 1], mirrored.indices[t + 2]);
      converted.mirrored = std::make_shared<const Mesh>(std::move(mirrored));
    }
    return converted.mirrored;
  }

  // Facet's material is one per object, so COLOR_0 enters as the primitive's mean colour.
  glm::dvec4 averageColour(int accessorIndex, const std::string& usedAt, std::size_t vertexCount) {
    const AccessorView v =
        view(accessorIndex, usedAt, {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
             {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
             false);
    if (v.count != vertexCount)
      fail(usedAt, std::to_string(v.count) + " colours",
           "needs one per position (" + std::to_string(vertexCount) + ")");
    spendVertices(v.count, usedAt);
    glm::dvec4 sum(0.0), first(0.0);
    bool varies = false;
    for (std::size_t e = 0; e < v.count; ++e) {
      glm::dvec4 c(1.0);
      for (int k = 0; k < v.components; ++k) {
        c[k] = v.component(e, k);
        if (!std::isfinite(c[k]) || c[k] < 0.0 || c[k] > 1.0)
          fail(at(std::string("accessors"), static_cast<std::size_t>(accessorIndex)),
               "element " + std::to_string(e), "a colour component must be in [0, 1]");
      }
      if (e == 0) first = c;
      varies = varies || glm::any(glm::greaterThan(glm::abs(c - first), glm::dvec4(0.5 / 255.0)));
      sum += c;
    }
    if (varies)
      warn(usedAt +
           " varies across the primitive: its mean colour is used (per-vertex colour is not "
           "supported)");
    return sum / static_cast<double>(v.count);
  }

  static Mesh flatMesh(const std::vector<glm::vec3>& positions,
                       const std::vector<std::uint32_t>& triangles) {
    Mesh mesh;
    mesh.positions.reserve(triangles.size());
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
      const glm::dvec3 a(positions[triangles[t]]), b(positions[triangles[t + 1]]),
          c(positions[triangles[t + 2]]);
      const glm::dvec3 cross = glm::cross(b - a, c - a);
      const double length = glm::length(cross);
      const glm::vec3 normal =
          length > 0.0 && std::isfinite(length) ? glm::vec3(cross / length) : glm::vec3(0.0f);
      for (int k = 0; k < 3; ++k) {
        mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
        mesh.positions.push_back(positions[triangles[t + static_cast<std::size_t>(k)]]);
        mesh.normals.push_back(normal);
      }
    }
    return mesh;
  }

  // The lecture's vertex normal (the normalised sum of the unit normals of the faces around a
  // vertex), over the faces that share the vertex's position and meet this corner's face at
  // no more than the crease angle.
  Mesh smoothMesh(const std::vector<glm::vec3>& positions,
                  const std::vector<std::uint32_t>& triangles, const std::string& prefix) const {
    // Weld equal positions (glTF files split vertices at seams and creases).
    std::map<std::array<float, 3>, std::uint32_t> welded;
    std::vector<std::uint32_t> weldOf(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const std::array<float, 3> key{positions[i].x, positions[i].y, positions[i].z};
      weldOf[i] = welded.emplace(key, static_cast<std::uint32_t>(welded.size())).first->second;
    }
    const std::size_t faceCount = triangles.size() / 3;
    std::vector<glm::dvec3> faceNormal(faceCount);
    std::vector<std::vector<std::uint32_t>> facesAt(welded.size());
    std::uint64_t work = 0;
    for (std::size_t f = 0; f < faceCount; ++f) {
      const glm::dvec3 a(positions[triangles[3 * f]]), b(positions[triangles[3 * f + 1]]),
          c(positions[triangles[3 * f + 2]]);
      const glm::dvec3 cross = glm::cross(b - a, c - a);
      const double length = glm::length(cross);
      faceNormal[f] = length > 0.0 && std::isfinite(length) ? cross / length : glm::dvec3(0.0);
      for (int k = 0; k < 3; ++k) {
        auto& list = facesAt[weldOf[triangles[3 * f + static_cast<std::size_t>(k)]]];
        work += list.size();
        list.push_back(static_cast<std::uint32_t>(f));
      }
    }
    if (work > (std::uint64_t{1} << 28))
      fail(prefix, std::to_string(faceCount) + " triangles",
           "too many triangles share a position for smooth normals; use flat normals");
    const double cosCrease =
        std::cos(static_cast<double>(options_.creaseAngleDegrees) * std::numbers::pi / 180.0);
    Mesh mesh;
    std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> vertices;
    for (std::size_t f = 0; f < faceCount; ++f) {
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t original = triangles[3 * f + static_cast<std::size_t>(k)];
        glm::dvec3 sum(0.0);
        for (std::uint32_t g : facesAt[weldOf[original]]) {
          if (faceNormal[g] == glm::dvec3(0.0)) continue;
          if (g == f || glm::dot(faceNormal[g], faceNormal[f]) >= cosCrease) sum += faceNormal[g];
        }
        const double length = glm::length(sum);
        const glm::vec3 normal = length > 1e-12 ? glm::vec3(sum / length) : glm::vec3(0.0f);
        VertexKey key{weldOf[original], {}};
        std::memcpy(key.normal.data(), &normal, sizeof(normal));
        auto [it, inserted] =
            vertices.emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
        if (inserted) {
          mesh.positions.push_back(positions[original]);
          mesh.normals.push_back(normal);
        }
        mesh.indices.push_back(it->second);
      }
    }
    return mesh;
  }

  // ---- Materials ---------------------------------------------------------------------------

  // Returns false when the primitive is not drawn (alphaMode MASK with alpha under the cut-off).
  bool mapMaterial(int index, const glm::dvec4& colour, const std::string& usedAt,
                   ConvertedPrimitive& out) {
    static const tg::Material kDefault;
    if (index >= static_cast<int>(model_.materials.size()))
      fail(at(usedAt, "material"), std::to_string(index), "no such material");
    const tg::Material& m =
        index < 0 ? kDefault : model_.materials[static_cast<std::size_t>(index)];
    const std::string field = index < 0
                                  ? std::string("(default material)")
                                  : at(std::string("materials"), static_cast<std::size_t>(index));
    const tg::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    auto unit = [&](double v, const std::string& name) {
      if (!std::isfinite(v) || v < 0.0 || v > 1.0)
        fail(name, detail::numberText(v), "must be in [0, 1]");
      return v;
    };
    if (pbr.baseColorFactor.size() != 4)
      fail(at(field, "pbrMetallicRoughness.baseColorFactor"),
           std::to_string(pbr.baseColorFactor.size()) + " numbers", "expected 4");
    glm::dvec4 base;
    for (int c = 0; c < 4; ++c)
      base[c] = unit(pbr.baseColorFactor[static_cast<std::size_t>(c)],
                     at(field, "pbrMetallicRoughness.baseColorFactor"));
    base *= colour;
    const double metallic =
        unit(pbr.metallicFactor, at(field, "pbrMetallicRoughness.metallicFactor"));
    const double roughness =
        unit(pbr.roughnessFactor, at(field, "pbrMetallicRoughness.roughnessFactor"));
    glm::dvec3 emissive(0.0);
    if (!m.emissiveFactor.empty()) {
      if (m.emissiveFactor.size() != 3)
        fail(at(field, "emissiveFactor"), std::to_string(m.emissiveFactor.size()) + " numbers",
             "expected 3");
      for (int c = 0; c < 3; ++c)
        emissive[c] =
            unit(m.emissiveFactor[static_cast<std::size_t>(c)], at(field, "emissiveFactor"));
    }
    if (const auto strength = m.extensions.find("KHR_materials_emissive_strength");
        strength != m.extensions.end() && strength->second.Has("emissiveStrength") &&
        strength->second.Get("emissiveStrength").IsNumber()) {
      const double s = strength->second.Get("emissiveStrength").GetNumberAsDouble();
      if (!std::isfinite(s) || s < 0.0)
        fail(at(field, "extensions.KHR_materials_emissive_strength.emissiveStrength"),
             detail::numberText(s), "must be >= 0");
      emissive *= s;
      if (glm::any(glm::greaterThan(emissive, glm::dvec3(1.0)))) {
        warn(field + ": emission over 1 is clamped to 1 (the lecture's colours are in [0, 1])");
        emissive = glm::min(emissive, glm::dvec3(1.0));
      }
    }
    if (pbr.baseColorTexture.index >= 0 || pbr.metallicRoughnessTexture.index >= 0 ||
        m.normalTexture.index >= 0 || m.occlusionTexture.index >= 0 ||
        m.emissiveTexture.index >= 0) {
      texturedMaterials_.insert(index);
    }

    Material& material = out.material;
    const glm::dvec3 diffuse = glm::dvec3(base) * (1.0 - metallic);
    const glm::dvec3 specular = glm::mix(glm::dvec3(0.04), glm::dvec3(base), metallic);
    material.diffuse = glm::vec4(glm::vec3(diffuse), 1.0f);
    material.ambient = glm::vec4(glm::vec3(diffuse), 1.0f);
    material.specular = glm::vec4(glm::vec3(specular), 1.0f);
    material.emission = glm::vec4(glm::vec3(emissive), 1.0f);
    material.shininess = shininessFromRoughness(static_cast<float>(roughness));
    if (m.alphaMode == "BLEND") {
      material.diffuse.a = static_cast<float>(base.a);
    } else if (m.alphaMode == "MASK") {
      if (!std::isfinite(m.alphaCutoff) || m.alphaCutoff < 0.0)
        fail(at(field, "alphaCutoff"), detail::numberText(m.alphaCutoff), "must be >= 0");
      // Without textures, alpha is one value per primitive: the whole primitive passes the
      // cut-off or none of it does.
      if (base.a < m.alphaCutoff) return false;
    } else if (m.alphaMode != "OPAQUE") {
      fail(at(field, "alphaMode"), "\"" + m.alphaMode + "\"", "expected OPAQUE, MASK or BLEND");
    }
    out.twoSided = m.doubleSided;
    out.cull = m.doubleSided ? CullMode::None : CullMode::Back;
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
    Light light;
    light.attachment = LightAttachment::Camera;
    light.position = glm::vec4(glm::normalize(glm::vec3(0.3f, 0.5f, 1.0f)), 0.0f);
    light.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    out_.scene.lights.push_back(light);
    out_.scene.globalAmbient = glm::vec4(0.1f, 0.1f, 0.1f, 1.0f);
    warn("the file has no lights: a headlight and a global ambient of 0.1 were added");
  }

  void reportUnused() {
    if (!texturedMaterials_.empty() || !model_.images.empty()) {
      warn("textures are not supported: " + std::to_string(texturedMaterials_.size()) +
           " material(s) drawn with their factors only; " + std::to_string(model_.images.size()) +
           " image(s) recorded, none decoded");
    }
    if (!model_.animations.empty()) warn("animations are ignored (the scene is drawn at rest)");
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
  std::set<int> texturedMaterials_;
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
  if (binary) {
    glb = gltf::checkGlb(bytes, size, source);
    gltf::precheckDocument(reinterpret_cast<const char*>(bytes + glb.jsonOffset), glb.jsonLength,
                           source, options.limits, true, glb.binLength,
                           guard.allowsParentSegments(), result.warnings, &counted.jsonValues);
  } else {
    gltf::precheckDocument(reinterpret_cast<const char*>(bytes), size, source, options.limits,
                           false, 0, guard.allowsParentSegments(), result.warnings,
                           &counted.jsonValues);
  }

  tg::TinyGLTF loader;
  std::vector<ImageRecord> images;
  loader.SetImageLoader(&recordImage, &images);
  loader.SetFsCallbacks(guard.callbacks());
  tg::Model model;
  std::string error, warning;
  bool loaded = false;
  try {
    loaded = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes,
                                                  static_cast<unsigned int>(glb.length),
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

  Converter(model, source, options, result, counted).run();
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
