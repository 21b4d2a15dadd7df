// SPDX-License-Identifier: MIT
#include "gltf/node_tree.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

#include <glm/gtc/quaternion.hpp>

#include "geometry/number_text.hpp"
#include "scene_rules/scene_checks.hpp"

namespace facet::gltf {

std::vector<int> NodeTree::roots() {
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

glm::dmat4 NodeTree::localTransform(int index) const {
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
      fail(at(prefix, "rotation"), "length " + geometry::numberText(length),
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
std::vector<int> NodeTree::traverse(const std::vector<int>& rootNodes) {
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
void NodeTree::countPrimitivesToDraw(std::size_t i) {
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

void NodeTree::addNodeMeshes(int nodeIndex, PrimitiveConverter& primitives) {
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
    const ConvertedPrimitive& converted = primitives.primitive(node.mesh, p);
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
    object.mesh = mirror ? primitives.mirroredMesh(node.mesh, p) : converted.mesh;
    object.model = glm::mat4(model);
    detail::checkModelMatrix(object.model, source_,
                             at(std::string("nodes"), i) + " (world transform)");
    object.material = converted.mapped.material;
    object.twoSided = converted.mapped.twoSided;
    object.cull = converted.mapped.cull;
    if (out_.nodes[i].object < 0)
      out_.nodes[i].object = static_cast<int>(out_.scene.objects.size());
    out_.objectMaterials.push_back(converted.gltfMaterial);
    out_.objectNodes.push_back(nodeIndex);
    out_.scene.objects.push_back(std::move(object));
    ++work_.objectsMade;
  }
}

}  // namespace facet::gltf
