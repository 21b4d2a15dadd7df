// The automatic choice's estimate of each method's error: a small CPU raster of one object in one
// view that shades every interior pixel as each method would and as the true surface does, and
// scores them as the study scores the rendered images (p99 over the interior of the largest
// per-channel difference, in 1/255, both sides rounded to 8 bits).
//
// It is the model's main input, not an oracle: the proof that the choice keeps its tolerance is
// made against the analytic ray cast of the oracle (oracle/), which shares no code with this file.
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
// Cap on the raster (about 1024 x 1024): a larger image is estimated at the largest size of the
// same shape under the cap. The error away from the outline hardly depends on the image's size
// (the study's sizes are 128 to 512), and the raster's memory stays under ~50 MB.
inline constexpr long kMaxRasterPixels = 1L << 20;

// `mesh` is a tessellation of `object.shape` (the object's own mesh is not read). Where the
// shape has no true surface of its own (a cube, a mesh from a file), the truth is the mesh with
// its vertex normals shaded per pixel, so Phong's estimate is 0 there. A glTF material
// (Material::surface) is shaded by its own rule (surface.glsl's, from its factors and COLOR_0;
// its textures are not read), the lecture's materials by lighting.glsl's. The object is estimated
// alone: other objects do not hide it, and a translucent one is scored as if opaque. Triangles
// are clipped to the near and far planes as the device clips them; an object out of view gets
// zero everywhere (nothing of it is seen, so any method is as good).
ErrorEstimate estimateErrors(const Scene& scene, const Object& object, const Mesh& mesh, int width,
                             int height);

}  // namespace facet::detail
