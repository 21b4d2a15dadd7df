// SPDX-License-Identifier: MIT
// What the automatic choice reads of one object in one view (engine-internal: the study and the
// tests reach it through facet_engine_internal; users see only facet/auto_method.hpp).
#pragma once

#include <array>
#include <cstdint>

#include "facet/mesh.hpp"
#include "facet/scene.hpp"

namespace facet {

// One object in one view. The model reads the estimate, the triangles and the covered pixels;
// the turns, the sharpness and the sizes describe the configuration (the study records them, and
// the shininess is where the highlight shows).
struct AutoFeatures {
  double normalTurn = 0.0;  // radians the surface normal turns along one mesh edge (p99)
  double lightTurn = 0.0;   // radians the direction to the nearest point light turns along one edge
  double viewTurn = 0.0;    // the same for the direction to the eye (0 for orthographic views)
  double shininess = 0.0;   // the material's, where it has specular; else 0
  double spotSharpness = 0.0;   // the sharpest spot cone lighting the object (0: none)
  double screenRadiusPx = 0.0;  // the bounding sphere's radius on screen
  double edgePx = 0.0;          // a typical (p95) mesh edge on screen
  double coveredPixels = 0.0;   // pi * screenRadiusPx^2, clipped to the image
  std::uint64_t triangles = 0;
  ShapeKind kind = ShapeKind::Mesh;
  // The estimate (auto/error_estimate.hpp), by ShadingMethod: p99 in 1/255 over the interior of
  // this tessellation in this view, and how many interior pixels it saw.
  std::array<double, 3> estimatedP99{};
  long estimatedInterior = 0;
  // How far the projected polygonal outline lies from the true surface's, in pixels: the largest
  // gap and the 99th percentile along the outline (a geometric estimate from the tessellation and
  // the size on screen; 0 for planes, cubes and meshes, which have no truer outline).
  double outlinePx = 0.0;
  double outlineP99Px = 0.0;
};

// The spot cone's edge treated as a lobe of this sharpness (a spot exponent counts as itself).
inline constexpr double kSpotEdgeSharpness = 30.0;

// `mesh` is a tessellation of `object.shape` (the object's own mesh is not read).
AutoFeatures measureFeatures(const Scene& scene, const Object& object, const Mesh& mesh, int width,
                             int height);

}  // namespace facet
