// SPDX-License-Identifier: MIT
#include "gltf/primitives.hpp"

#include <array>
#include <optional>
#include <string>
#include <utility>

#include "geometry/corner_normals.hpp"
#include "gltf/mirrored_mesh.hpp"

namespace facet::gltf {

namespace {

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

// Smooth normals compare the faces around each position; past this many comparisons a
// primitive is refused (a hostile file with every triangle at one point).
constexpr std::uint64_t kSmoothWork = std::uint64_t{1} << 28;

// How a note on an accessor's wrong min or max ends (accessor_bounds.cpp): Facet reads neither.
constexpr const char* kVerticesBound = "Facet's bounds and framing use the vertices";
constexpr const char* kElementsDrawn = "Facet uses the elements, not min and max";

}  // namespace

PrimitiveConverter::PrimitiveConverter(const ConvertContext& context, AccessorReader& accessors,
                                       MaterialMapper& materials)
    : ConvertPart(context),
      accessors_(accessors),
      materials_(materials),
      primitives_(model_.meshes.size()) {}

const ConvertedPrimitive& PrimitiveConverter::primitive(int meshIndex, std::size_t p) {
  auto& cache = primitives_[static_cast<std::size_t>(meshIndex)];
  const tg::Mesh& mesh = model_.meshes[static_cast<std::size_t>(meshIndex)];
  if (cache.empty()) cache.resize(mesh.primitives.size());
  if (!cache[p]) {
    ++work_.primitivesConverted;
    cache[p] = convert(meshIndex, p);
  }
  return *cache[p];
}

std::unique_ptr<ConvertedPrimitive> PrimitiveConverter::convert(int meshIndex, std::size_t p) {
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
  // glTF allows a primitive without POSITION (the validator warns): it has nothing to draw.
  const auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) {
    warn(at(prefix, "attributes.POSITION") + " = (missing): skipped: no vertices to draw");
    return result;
  }
  Mesh source;
  source.positions = accessors_.readVectors<3>(position->second, at(prefix, "attributes.POSITION"),
                                               kPositionRule, 0, "positions");
  accessors_.checkDeclaredBounds(position->second, at(prefix, "attributes.POSITION"), kPositionRule,
                                 kVerticesBound);
  const std::size_t vertexCount = source.positions.size();
  const auto attribute = [&](const char* name) {
    const auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? -1 : it->second;
  };
  if (const int normal = attribute("NORMAL"); normal >= 0) {
    source.normals = accessors_.readVectors<3>(normal, at(prefix, "attributes.NORMAL"), kNormalRule,
                                               vertexCount, "normals");
    accessors_.checkDeclaredBounds(normal, at(prefix, "attributes.NORMAL"), kNormalRule,
                                   kElementsDrawn);
  }

  const MaterialPlan& plan = materials_.materialPlan(prim.material, prefix);
  if (const int colour = attribute("COLOR_0"); colour >= 0) {
    source.colors = accessors_.readColours(colour, at(prefix, "attributes.COLOR_0"), vertexCount);
    accessors_.checkDeclaredBounds(colour, at(prefix, "attributes.COLOR_0"), kColourRule,
                                   kElementsDrawn);
  }
  // Texture coordinates and tangents only where a texture of the material reads them.
  const std::array<int, 2> texcoord{attribute("TEXCOORD_0"), attribute("TEXCOORD_1")};
  for (int set = 0; set < 2; ++set) {
    if (texcoord[static_cast<std::size_t>(set)] < 0 || !plan.readsSet(set)) continue;
    std::vector<glm::vec2>& out = set == 0 ? source.texcoords0 : source.texcoords1;
    const int accessor = texcoord[static_cast<std::size_t>(set)];
    const std::string usedAt = at(prefix, "attributes.TEXCOORD_" + std::to_string(set));
    out = accessors_.readVectors<2>(accessor, usedAt, kTexcoordRule, vertexCount,
                                    "texture coordinates");
    accessors_.checkDeclaredBounds(accessor, usedAt, kTexcoordRule, kElementsDrawn);
  }
  // glTF: without normals, given tangents are ignored (flat normals get generated tangents).
  if (const int tangent = attribute("TANGENT");
      tangent >= 0 && plan.uses[kNormal] && !source.normals.empty()) {
    source.tangents =
        accessors_.readTangents(tangent, at(prefix, "attributes.TANGENT"), vertexCount);
    accessors_.checkDeclaredBounds(tangent, at(prefix, "attributes.TANGENT"), kTangentRule,
                                   kElementsDrawn);
  }

  // The vertex indices of the draw order, then the triangle list.
  std::vector<std::uint32_t> order;
  if (prim.indices >= 0) {
    order = accessors_.readIndices(prim.indices, at(prefix, "indices"), vertexCount);
    accessors_.checkDeclaredBounds(prim.indices, at(prefix, "indices"), kIndexRule, kElementsDrawn);
  } else {
    order.reserve(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) order.push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::uint32_t> triangles;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    // The validator only warns (MESH_PRIMITIVE_INCOMPATIBLE_MODE): the whole triangles are
    // drawn.
    if (const std::size_t left = order.size() % 3; left != 0) {
      warn(prefix + ": " + std::to_string(order.size()) +
           " vertices in a triangle list, not a multiple of 3: the last " + std::to_string(left) +
           " ignored");
      order.resize(order.size() - left);
    }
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
  const MaterialFactors& f = materials_.factors(prim.material, prefix);
  const bool hasColours = !source.colors.empty();
  // Every glTF material is a surface material: its textures and COLOR_0 apply per fragment,
  // and its mapping onto the lecture's equation (docs/GLTF.md, "Materials") is the glTF one,
  // which lecture materials never use.
  const std::shared_ptr<const SurfaceMaterial> surface = materials_.surfaceMaterial(
      prim.material, plan, f, !source.texcoords0.empty(), !source.texcoords1.empty(), prefix);
  const bool perFragmentAlpha = surface && (surface->baseColor || hasColours);
  const bool drawn = materials_.mapMaterial(f, surface, perFragmentAlpha, result->mapped);
  if (!drawn || triangles.empty()) return result;

  source.indices = std::move(triangles);
  Mesh mesh;
  if (!source.normals.empty()) {
    mesh = std::move(source);
  } else if (options_.missingNormals == GltfNormals::Smooth) {
    std::optional<Mesh> smooth =
        geometry::smoothMesh(source, options_.creaseAngleDegrees, kSmoothWork);
    if (!smooth)
      fail(prefix, std::to_string(source.indices.size() / 3) + " triangles",
           "too many triangles share a position for smooth normals; use flat normals");
    mesh = std::move(*smooth);
  } else {
    mesh = geometry::flatMesh(source);
  }
  // A normal map needs tangents: the file's, or MikkTSpace's rule's (docs/GLTF.md).
  if (surface && surface->normal && mesh.tangents.empty())
    generateTangents(mesh, surface->normal->texCoord);
  result->mesh = std::make_shared<const Mesh>(std::move(mesh));
  return result;
}

std::shared_ptr<const Mesh> PrimitiveConverter::mirroredMesh(int meshIndex, std::size_t p) {
  ConvertedPrimitive& converted = *primitives_[static_cast<std::size_t>(meshIndex)][p];
  if (!converted.mirrored)
    converted.mirrored = std::make_shared<const Mesh>(gltf::mirroredMesh(*converted.mesh));
  return converted.mirrored;
}

}  // namespace facet::gltf
