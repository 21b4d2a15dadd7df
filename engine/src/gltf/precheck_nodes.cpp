// SPDX-License-Identifier: MIT
// The nodes' part of the precheck: each node's references and transform (a matrix given with
// TRS, a matrix that is no TRS, a rotation that is no unit quaternion: notes), and the trees
// they form in the whole file (a cycle, a second parent, a scene listing a child: refused).
#include <algorithm>
#include <cmath>

#include "geometry/number_text.hpp"
#include "gltf/precheck_checker.hpp"

namespace facet::gltf::precheck {

namespace {

// An array of numbers that checkNode has found finite.
std::vector<double> numbersOf(const Json& value) {
  std::vector<double> out;
  for (const Json& x : value) out.push_back(x.get<double>());
  return out;
}

// glTF: a node's matrix must be decomposable to translation, rotation and scale: its bottom row
// (0, 0, 0, 1) and its three columns orthogonal (a rotation times a scale; a zero column is a
// scale of 0), to 1e-4 of the columns' lengths: exporters write float data.
bool isTrsMatrix(const std::vector<double>& m) {
  if (m[3] != 0.0 || m[7] != 0.0 || m[11] != 0.0 || m[15] != 1.0) return false;
  for (int a = 0; a < 3; ++a) {
    for (int b = a + 1; b < 3; ++b) {
      double dot = 0.0, la = 0.0, lb = 0.0;
      for (int r = 0; r < 3; ++r) {
        dot += m[static_cast<std::size_t>(a * 4 + r)] * m[static_cast<std::size_t>(b * 4 + r)];
        la += m[static_cast<std::size_t>(a * 4 + r)] * m[static_cast<std::size_t>(a * 4 + r)];
        lb += m[static_cast<std::size_t>(b * 4 + r)] * m[static_cast<std::size_t>(b * 4 + r)];
      }
      if (std::abs(dot) > 1e-4 * std::sqrt(la * lb)) return false;
    }
  }
  return true;
}

}  // namespace

void Checker::checkNode(const Json& node, const std::string& prefix) {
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
  // NODE_MATRIX_TRS, NODE_MATRIX_NON_TRS, ROTATION_NON_UNIT: drawn as Facet reads them, each
  // kind noted once (report()).
  if (const Json* m = find(node, "matrix")) {
    std::string trs;
    for (const char* key : {"translation", "rotation", "scale"})
      if (find(node, key)) trs += std::string(trs.empty() ? "" : "/") + key;
    if (!trs.empty()) matrixAndTrs_.push_back(prefix + " (" + trs + ")");
    if (!isTrsMatrix(numbersOf(*m)))
      nonTrsMatrix_.push_back(at(prefix, "matrix") + " = " + quoted(*m));
  }
  if (const Json* r = find(node, "rotation")) {
    const std::vector<double> q = numbersOf(*r);
    const double length = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    // A quaternion stored as floats and normalised is unit length to about 1e-7.
    if (std::abs(length - 1.0) > 1e-5 && length > 1e-6)
      nonUnitRotation_.push_back(at(prefix, "rotation") + " = " + quoted(*r) + " (length " +
                                 geometry::numberText(length) + ")");
  }
  if (const Json* extensions = find(node, "extensions")) {
    if (const Json* punctual = find(*extensions, "KHR_lights_punctual")) {
      const std::string field = at(prefix, "extensions.KHR_lights_punctual.light");
      const Json* light = find(*punctual, "light");
      if (!light) throw InputError(source_, field, "(missing)", "the node's light is required");
      index(*light, field, "lights");
    }
  }
}

// glTF's nodes form trees, whether a scene draws them or not: a node has at most one parent
// (NODE_PARENT_OVERRIDE, a child listed twice included), no node is its own ancestor
// (NODE_LOOP), and a scene lists only root nodes (SCENE_NON_ROOT_NODE). Linear in the nodes:
// every node not reached from a root (a node without a parent) lies on a cycle or below one.
void Checker::checkNodeTrees(const Json& nodes, const Json& scenes) const {
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const auto name = [](std::size_t i) { return at(std::string("nodes"), i); };
  std::vector<std::size_t> parent(nodes.size(), kNone);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Json* children = find(nodes[i], "children");
    if (!children) continue;
    for (std::size_t c = 0; c < children->size(); ++c) {
      const auto child = (*children)[c].get<std::size_t>();
      if (parent[child] != kNone)
        fail(at(at(name(i), "children"), c), (*children)[c],
             name(child) + " already has a parent (" + name(parent[child]) +
                 "): a node may have one parent (glTF's nodes form trees)");
      parent[child] = i;
    }
  }
  // From every root down; what is left unreached hangs from a cycle.
  std::vector<char> reached(nodes.size(), 0);
  std::vector<std::size_t> stack;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (parent[i] == kNone) stack.push_back(i);
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    reached[i] = 1;
    if (const Json* children = find(nodes[i], "children"))
      for (const Json& child : *children) stack.push_back(child.get<std::size_t>());
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (reached[i]) continue;
    // Up the parents until a node repeats: that one is on the cycle.
    std::vector<char> onPath(nodes.size(), 0);
    std::size_t n = i;
    while (!onPath[n]) {
      onPath[n] = 1;
      n = parent[n];
    }
    std::vector<std::size_t> cycle{n};
    for (std::size_t k = parent[n]; k != n; k = parent[k]) cycle.push_back(k);
    // Parent to child, from the cycle's first node in the file.
    std::reverse(cycle.begin(), cycle.end());
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    std::string text;
    for (std::size_t k : cycle) text += name(k) + " -> ";
    throw InputError(
        source_, name(cycle.front()), "(its own ancestor)",
        "the children form a cycle (" + text + name(cycle.front()) + "): glTF's nodes form trees");
  }
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const Json* roots = find(scenes[s], "nodes");
    if (!roots) continue;
    for (std::size_t r = 0; r < roots->size(); ++r) {
      const auto node = (*roots)[r].get<std::size_t>();
      if (parent[node] != kNone)
        fail(at(at(at(std::string("scenes"), s), "nodes"), r), (*roots)[r],
             name(node) + " is a child of " + name(parent[node]) +
                 ": a scene lists root nodes only (its parent's transform would be lost)");
    }
  }
}

}  // namespace facet::gltf::precheck
