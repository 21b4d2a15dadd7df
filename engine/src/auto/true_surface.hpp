// SPDX-License-Identifier: MIT
// The true surface behind a pixel of the estimate's raster (error_estimate.hpp): the sphere,
// torus and plane analytically, the teapot's Bezier patch by Newton's method.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "facet/mesh.hpp"
#include "facet/scene.hpp"

namespace facet::detail {

// The true surface seen through a pixel: where the ray through the mesh point `p` (object
// space, unit direction `ray` away from the eye) meets the shape's own surface nearest to p, with
// the unit normal there. False where the shape has no surface of its own (the mesh is its own
// truth) or the search fails (the caller then takes the mesh point as the truth).
struct TrueSurface {
  const Shape& shape;
  const Mesh& mesh;
  bool teapotLayout = false;
  int side = 0;  // teapot: vertices per patch side (level + 1)

  TrueSurface(const Shape& s, const Mesh& m);
  // `corners` are the mesh triangle's vertex indices and `b` the point's weights in it.
  bool at(const glm::dvec3& p, const glm::dvec3& ray, const std::uint32_t* corners,
          const glm::dvec3& b, glm::dvec3& position, glm::dvec3& normal) const;
};

}  // namespace facet::detail
