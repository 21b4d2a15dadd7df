// The documented mappings from glTF's quantities to the lecture's (docs/GLTF.md): roughness to
// shininess, a smooth cone to a cutoff and exponent.
#include <algorithm>
#include <cmath>

#include "facet/gltf.hpp"

namespace facet {

float shininessFromRoughness(float roughness) {
  // Beckmann's distribution with alpha = roughness^2 has the same curvature at its peak as a
  // Blinn-Phong lobe of exponent 2 / alpha^2 - 2 (Walter et al. 2007, "Microfacet Models for
  // Refraction", eq. 30). Roughness 1 gives 0 (no highlight shape); 0 would be infinite.
  const double r = std::clamp(static_cast<double>(roughness), 0.0, 1.0);
  const double alpha = r * r;
  const double alpha2 = alpha * alpha;
  const double cap = static_cast<double>(kGltfMaxShininess);
  if (alpha2 <= 2.0 / (cap + 2.0)) return kGltfMaxShininess;
  return static_cast<float>(std::max(2.0 / alpha2 - 2.0, 0.0));
}

float spotExponentFromCone(float innerRadians, float outerRadians) {
  // glTF's cone is t^2 with t linear in the cosine from the outer angle (0) to the inner one
  // (1); it is 1/2 where t = 1/sqrt(2). The lecture's cos^e is 1/2 there when
  // e = ln(1/2) / ln(cos).
  const double cosOuter = std::cos(static_cast<double>(outerRadians));
  const double cosInner = std::cos(static_cast<double>(innerRadians));
  const double cosHalf = cosOuter + (cosInner - cosOuter) / std::sqrt(2.0);
  if (!(cosHalf > 0.0) || !(cosHalf < 1.0)) return 0.0;
  return static_cast<float>(std::log(0.5) / std::log(cosHalf));
}

}  // namespace facet
