// One point of a Bezier patch set, exactly as tessellateBezierPatches evaluates its vertices: the
// true surface behind a tessellated teapot (for the automatic choice's error estimate).
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "facet/mesh.hpp"

namespace facet::geometry {

struct BezierSample {
  glm::dvec3 position;
  glm::dvec3 du, dv;  // the derivatives along u and v
  glm::dvec3 normal;  // unit, outward; zero where the whole patch is degenerate
};

// Patch `index` at (u, v) in [0, 1]^2, converted to Y-up as tessellateBezierPatches does when
// `zUpToYUp` is set.
BezierSample evaluateBezierPatch(const BezierPatchSet& patches, std::size_t index, double u,
                                 double v, bool zUpToYUp);

}  // namespace facet::geometry
