// SPDX-License-Identifier: MIT
// The glTF scene's node tree: which scene is drawn (by option, the file's "scene", scene 0, or
// every root node), each node's local and world transform, the walk that visits each node once
// without recursion, and the objects each node's mesh becomes (instances share the converted
// primitives; a mirroring node draws the mirrored mesh). The instancing limits are checked here:
// primitives to draw against maxObjects before any is converted, and the triangles of all
// instances against maxTriangles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gltf/convert_context.hpp"
#include "gltf/primitives.hpp"

namespace facet::gltf {

class NodeTree : ConvertPart {
 public:
  explicit NodeTree(const ConvertContext& context) : ConvertPart(context) {}

  // The root nodes of the scene to draw.
  std::vector<int> roots();
  // Every node under `rootNodes`, parents first; sets each GltfNode's world transform.
  std::vector<int> traverse(const std::vector<int>& rootNodes);
  // The node's mesh's primitives as objects of the scene.
  void addNodeMeshes(int nodeIndex, PrimitiveConverter& primitives);

  // The scene roots() chose, as a message names it ("scenes[0]", "\"Main\"").
  const std::string& sceneField() const { return sceneField_; }
  const std::string& sceneValue() const { return sceneValue_; }

 private:
  glm::dmat4 localTransform(int index) const;
  void countPrimitivesToDraw(std::size_t i);

  std::size_t primitivesToDraw_ = 0;
  std::uint64_t instancedTriangles_ = 0;
  std::string sceneField_ = "scenes";
  std::string sceneValue_ = "(none)";
};

}  // namespace facet::gltf
