// The automatic choice's estimate of each method's error: a small CPU raster of one object in one
// view that shades every interior pixel as each method would and as the true surface does, and
// scores them as the study scores the rendered images (p99 over the interior of the largest
// per-channel difference, in 1/255, both sides rounded to 8 bits).
//
// It is the model's main input, not an oracle: the proof that the choice keeps its tolerance is
// made against the analytic ray cast of tests/oracle, which shares no code with this file.
#pragma once

#include <array>

#include "facet/mesh.hpp"
#include "facet/scene.hpp"

namespace facet::detail {

struct ErrorEstimate {
  std::array<double, 3> p99{};  // by ShadingMethod
  long interiorPixels = 0;      // interior pixels of the raster (counted on the sample)
  long shadedPixels = 0;        // of which shaded
};

// Cap on the covered pixels tested and shaded per estimate; where the object covers more, every
// n-th covered pixel in row order is.
inline constexpr long kMaxShadedPixels = 24000;

// `mesh` is a tessellation of `object.shape` (the object's own mesh is not read). Where the
// shape has no true surface of its own (a cube, a mesh from a file), the truth is the mesh with
// its vertex normals shaded per pixel, so Phong's estimate is 0 there.
ErrorEstimate estimateErrors(const Scene& scene, const Object& object, const Mesh& mesh, int width,
                             int height);

}  // namespace facet::detail
