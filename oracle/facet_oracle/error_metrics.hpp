// How far a rendered image is from the true surface (a rayCast of the same scene and size): the
// numbers the speed / accuracy study reports and the automatic method's tolerance is stated in.
//
// Per pixel, the error is the largest of |actual - truth| over R, G and B, in 1/255, with the
// truth rounded to 8 bits first (so a perfect 8-bit image scores 0). Pixels are split in two:
//  - interior: the ray cast's `interior` (the 5x5 neighbourhood on one smooth piece of the same
//    object) and covered in the actual image too;
//  - silhouette: every other pixel that either image covers (the polygonal outline, pixels the
//    mesh leaves uncovered or covers beyond the true surface).
// A pixel of the actual image is "covered" when it differs from `background` (the study renders
// on a background with alpha 0, which no opaque surface has).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "facet/image.hpp"
#include "facet_oracle/ray_caster.hpp"
#include "facet_oracle/reference_renderer.hpp"

namespace facet::oracle {

struct ErrorStats {
  long interiorPixels = 0;
  long silhouettePixels = 0;
  long coverageMismatch = 0;  // pixels covered by exactly one of the two images
  // Interior, per-pixel error (max over channels):
  double mean = 0.0, rmse = 0.0, p99 = 0.0, max = 0.0;
  double shareOver2 = 0.0;  // share of interior pixels over 2/255
  // Interior, per channel (R, G, B):
  std::array<double, 3> channelMean{}, channelP99{}, channelMax{};
  // Silhouette:
  double silhouetteMean = 0.0, silhouetteP99 = 0.0, silhouetteShareOver2 = 0.0;
  // Interior and silhouette together: every pixel either image covers (what a viewer sees
  // first, the faceted outline included).
  double coveredMean = 0.0, coveredP99 = 0.0;
};

// `object` restricts the interior to one object's pixels (-1: all objects).
ErrorStats measureError(const facet::Image& actual, const RayCastImage& truth,
                        const glm::vec4& background, int object = -1);

// A mesh has no truer surface than itself: against a CPU reference of the same meshes
// (renderReference, e.g. Phong on them), per object of the scene, the error of `actual` over the
// object's pixels 2 or more pixels from its outline (the 5 x 5 neighbourhood shows only that
// object) and not near a depth tie: the largest per-channel 8-bit difference from the reference's
// `rgba8`. `p99` is -1 where an object has fewer than 50 such pixels (a sliver: no interior).
struct ObjectError {
  long pixels = 0;
  double p99 = -1.0, mean = 0.0;
};
std::vector<ObjectError> objectErrors(const facet::Image& actual, const ReferenceImage& reference,
                                      std::size_t objects);

}  // namespace facet::oracle
