// SPDX-License-Identifier: MIT
// glTF primitives to Facet meshes, each converted once and shared by every node that instances
// its mesh: the topology (triangles, strips, fans) to a triangle list, the attributes read
// through the accessor reader (texture coordinates and tangents only where a texture reads
// them), the material mapped, normals generated where the file has none
// (geometry/corner_normals.hpp), tangents where a
// normal map needs them, and the mirrored copy a mirroring node draws.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "facet/mesh.hpp"
#include "gltf/accessors.hpp"
#include "gltf/convert_context.hpp"
#include "gltf/materials.hpp"

namespace facet::gltf {

// What one glTF primitive becomes (shared by every node that instances its mesh).
struct ConvertedPrimitive {
  std::shared_ptr<const Mesh> mesh;      // null: nothing to draw (no triangles, or masked out)
  std::shared_ptr<const Mesh> mirrored;  // made when a mirroring node first uses it
  MappedMaterial mapped;
  int gltfMaterial = -1;
};

class PrimitiveConverter : ConvertPart {
 public:
  PrimitiveConverter(const ConvertContext& context, AccessorReader& accessors,
                     MaterialMapper& materials);

  // Primitive `p` of mesh `meshIndex`, converted on first use.
  const ConvertedPrimitive& primitive(int meshIndex, std::size_t p);
  // The primitive's mesh reflected in x (mirrored_mesh.hpp), made once per primitive.
  std::shared_ptr<const Mesh> mirroredMesh(int meshIndex, std::size_t p);

 private:
  std::unique_ptr<ConvertedPrimitive> convert(int meshIndex, std::size_t p);

  AccessorReader& accessors_;
  MaterialMapper& materials_;
  std::vector<std::vector<std::unique_ptr<ConvertedPrimitive>>> primitives_;  // per mesh
  std::uint64_t trianglesMade_ = 0;
};

}  // namespace facet::gltf
