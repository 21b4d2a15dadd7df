// The shading equation of docs SHADING_MODEL.md, written once more, in double precision and
// independently of the GLSL: the per-point lighting that the reference rasterizer and the ray
// caster both evaluate, exposed on its own so that unit tests can check hand-computed values.
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "facet/scene.hpp"

namespace facet::oracle {

// Thresholds for the cases where the algebra is undefined; the shaders use the same numbers.
inline constexpr double kZeroNormalSquared = 1e-12;    // dot(N, N) below: the normal is zero-length
inline constexpr double kLightAtPointDistance = 1e-6;  // d below: the light sits at the point
inline constexpr double kZeroHalfVectorSquared = 1e-12;  // dot(L+V, L+V) below: H undefined

// A light carried to eye space. `light` points into the Scene it came from (for its colours,
// attenuation and cone), so an EyeLight lives no longer than that Scene.
struct EyeLight {
  glm::dvec4 position;       // homogeneous; w = 0 for a directional light
  glm::dvec3 spotDirection;  // unit (or zero when the given direction was zero)
  const facet::Light* light;
};

// Every light of the scene in eye space, in scene order:
//  World  - View * position (w kept), spot direction by the upper 3x3 of View;
//  Camera - as given;
//  Node   - View * objects[node].model * position, spot direction by the upper 3x3 of that.
// The spot direction is normalised after the transform. Throws std::invalid_argument for a Node
// light whose node index is not an object of the scene (validateScene rejects such scenes).
std::vector<EyeLight> eyeSpaceLights(const facet::Scene& scene);

// The material at one point, in double precision: a facet::Material's constants, or what a
// surface material (surface_material.hpp) gives at a fragment. `alpha` is the result's alpha.
// glTF materials only (docs/GLTF.md, "Materials"): the highlight is normalised, times
// (beta + 2) / 8, and the ambient terms use (k_a + E_spec(N.V, r, k_s)) * occlusion, E_spec the
// ambient light the specular lobe reflects (shadeSplit counts E_spec's terms in S, the specular
// part). Lecture materials have none of it.
struct GltfLobe {
  double roughness = 1.0;
  double occlusion = 1.0;
};
struct PointMaterial {
  glm::dvec3 ambient{0.0};   // k_a
  glm::dvec3 diffuse{0.0};   // k_d
  glm::dvec3 specular{0.0};  // k_s
  glm::dvec3 emission{0.0};  // k_e
  double shininess = 0.0;    // beta
  double alpha = 1.0;
  std::optional<GltfLobe> gltf;
};
// E_spec of docs/GLTF.md: k_s (1 - 0.72 r^2.3 mu^0.31) + (1 - k_s) (1 - mu)^5 (1 - r)^1.5,
// mu = max(N.V, 0) with N the unit normal (0 for a zero normal).
glm::dvec3 gltfAmbientSpecular(const glm::dvec3& ks, double roughness, double mu);
// The material's constants as they are (floats widened exactly); alpha = k_d.a.
PointMaterial pointMaterial(const facet::Material& m);

// The equation at eye-space point P with normal N (need not be unit; a zero or near-zero normal,
// dot(N,N) < 1e-12, gives ambient and emission only). Returns rgb clamped to [0, 1] and a = k_d.a.
// Never returns NaN or Inf, whatever the input (non-finite intermediate values, possible only
// for inputs that validateScene rejects, end as 0 or 1).
//
// Readings of the contract worth stating:
//  - spot cones apply to point lights only (w != 0); a directional light has spot = 1, as
//    facet::Light::spot() has it;
//  - a point light's position is xyz / w (w = 1 after validation);
//  - V = normalize(-P) falls back to +Z when P is the eye itself (never a rendered fragment:
//    the near plane clips it).
glm::dvec4 shade(const glm::dvec3& P, const glm::dvec3& N, const facet::Material& m,
                 const std::vector<EyeLight>& lights, const glm::dvec4& globalAmbient);

// The equation without its final clamp to [0, 1] (what Gouraud interpolates, SHADING_MODEL.md):
// rgb in [0, kMaxUnclamped] (the bound the shaders apply too, so that an extreme attenuation
// stays finite), a = k_d.a.
constexpr double kMaxUnclamped = 65504.0;
glm::dvec4 shadeUnclamped(const glm::dvec3& P, const glm::dvec3& N, const facet::Material& m,
                          const std::vector<EyeLight>& lights, const glm::dvec4& globalAmbient);
glm::dvec4 shadeUnclamped(const glm::dvec3& P, const glm::dvec3& N, const PointMaterial& m,
                          const std::vector<EyeLight>& lights, const glm::dvec4& globalAmbient);

// The equation kept in the two parts that Gouraud and Flat carry for a textured surface
// (SHADING_MODEL.md, "Textured surfaces"): `diffuse` D = k_e + k_a A_scene + every light's
// att spot (k_a I_a + diffuse k_d I_d), `specular` S = every light's att spot specular k_s I_s.
// With m.emission = 0 (the contract's k_e = 0 there) D is exactly the ambient and diffuse
// part. Neither is clamped to [0, 1]; each is bounded to [0, kMaxUnclamped] like
// shadeUnclamped's colour. The same terms as shadeUnclamped, summed in another order.
struct SplitLighting {
  glm::dvec3 diffuse{0.0};   // D
  glm::dvec3 specular{0.0};  // S
};
SplitLighting shadeSplit(const glm::dvec3& P, const glm::dvec3& N, const PointMaterial& m,
                         const std::vector<EyeLight>& lights, const glm::dvec4& globalAmbient);

// Each channel clamped to [0, 1] (NaN -> 0).
glm::dvec4 clampColor(const glm::dvec4& c);

}  // namespace facet::oracle
