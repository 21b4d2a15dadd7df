// SPDX-License-Identifier: MIT
#include "gltf/mirrored_mesh.hpp"

#include <utility>

namespace facet::gltf {

Mesh mirroredMesh(const Mesh& mesh) {
  Mesh mirrored = mesh;
  for (glm::vec3& v : mirrored.positions) v.x = -v.x;
  for (glm::vec3& n : mirrored.normals) n.x = -n.x;
  for (glm::vec4& t : mirrored.tangents) {
    t.x = -t.x;
    t.w = -t.w;
  }
  for (std::size_t t = 0; t + 2 < mirrored.indices.size(); t += 3)
    std::swap(mirrored.indices[t + 1], mirrored.indices[t + 2]);
  return mirrored;
}

}  // namespace facet::gltf
