// SPDX-License-Identifier: MIT
// When a triangle's normal counts as zero: the one rule behind every normal Facet generates
// (computeVertexNormals in vertex_normals.cpp, glTF's flat and crease-angle normals in
// corner_normals.cpp). A degenerate face contributes nothing to a vertex normal, and a corner of
// one gets the zero normal (SHADING_MODEL.md: no diffuse or specular there).
//
// The rule has one parameter, because its two users have always drawn the line in different
// places and each keeps its output:
// - RoundingNoise (computeVertexNormals): also a face whose cross product is no longer than
//   kDegenerateRelativeArea times its longest edge squared, whose direction is rounding noise
//   (the south-pole row of a UV sphere, whose positions differ by ~1e-16).
// - ZeroArea (glTF's generated normals): only a cross product that is exactly zero; a file's
//   triangle keeps the direction its positions give, however thin.
// Either way a cross product that is not finite is degenerate.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace facet::geometry {

enum class DegenerateFace {
  ZeroArea,       // |cross| == 0
  RoundingNoise,  // |cross| <= kDegenerateRelativeArea * (longest edge)^2
};

inline constexpr double kDegenerateRelativeArea = 1e-12;

struct FaceNormal {
  glm::dvec3 cross{0.0};  // (b - a) x (c - a): along the normal (counter-clockwise), twice the area
  double doubleArea = 0.0;  // |cross|
  bool degenerate = true;

  // The unit normal; zero for a degenerate face.
  glm::dvec3 unit() const { return degenerate ? glm::dvec3(0.0) : cross / doubleArea; }
};

inline FaceNormal faceNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                             DegenerateFace rule) {
  FaceNormal face;
  face.cross = glm::cross(b - a, c - a);
  face.doubleArea = glm::length(face.cross);
  if (!std::isfinite(face.doubleArea)) return face;
  double threshold = 0.0;
  if (rule == DegenerateFace::RoundingNoise) {
    const double longestEdgeSquared =
        std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
    threshold = kDegenerateRelativeArea * longestEdgeSquared;
  }
  face.degenerate = !(face.doubleArea > threshold);
  return face;
}

}  // namespace facet::geometry
