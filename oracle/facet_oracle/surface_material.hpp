// The per-fragment material of a textured glTF surface (docs/SHADING_MODEL.md, "Textured
// surfaces"), written once more in double precision: what the base colour, metallic-roughness,
// occlusion, emissive and normal textures and COLOR_0 make of k_a, k_d, k_s, k_e, beta, alpha
// and N at one fragment, for Phong (the textures enter the equation) and for Gouraud and Flat
// (the equation runs on the factors, split into D and S, and the textures modulate it per
// fragment). The roughness-to-shininess rule is re-derived from docs/GLTF.md, not called.
#pragma once

#include <array>
#include <optional>

#include <glm/glm.hpp>

#include "facet/texture.hpp"
#include "facet_oracle/shading.hpp"

namespace facet::oracle {

// docs/GLTF.md: shininess = 2 / alpha^2 - 2 with alpha = roughness^2 (roughness clamped to
// [0, 1]), capped at 8192 (reached from alpha^2 <= 2 / (8192 + 2)).
inline constexpr double kMaxGltfShininess = 8192.0;
double gltfShininess(double roughness);

// What a fragment knows of its surface: both texture-coordinate sets (as the mesh gives them,
// before any KHR_texture_transform) interpolated perspective-correct, their screen-space
// derivatives per pixel, and COLOR_0. A set the mesh lacks reads (0, 0); no COLOR_0 reads 1.
struct SurfaceCoordinates {
  std::array<glm::dvec2, 2> uv{};
  std::array<glm::dvec2, 2> dUVdx{};
  std::array<glm::dvec2, 2> dUVdy{};
  glm::dvec4 color{1.0};
};

// A binding sampled at its set's coordinates; `absent` where the material has no such texture.
glm::dvec4 sampleSurfaceTexture(const std::optional<facet::TextureBinding>& binding,
                                const SurfaceCoordinates& at, bool srgb,
                                const glm::dvec4& absent = glm::dvec4(1.0));

// s = baseColorFactor * t_base(uv) * COLOR_0 (linear RGBA).
glm::dvec4 surfaceBaseColor(const facet::SurfaceMaterial& m, const SurfaceCoordinates& at);

// The alpha a fragment is written with for base-colour alpha `a` (= s.a): a for BLEND; 1 for
// OPAQUE; for MASK 1, or no value (the fragment is discarded) where a < alphaCutoff.
std::optional<double> surfaceAlpha(const facet::SurfaceMaterial& m, double a);

// Phong's per-fragment material, s the fragment's surfaceBaseColor:
//   m = metallicFactor t_mr.b, r = roughnessFactor t_mr.g, k_d = s.rgb (1 - m),
//   k_s = mix(0.04, s.rgb, m), k_a = k_d occ with occ = 1 + occlusionStrength (t_occ.r - 1),
//   k_e = emissiveFactor t_emissive.rgb, beta = gltfShininess(r), alpha from surfaceAlpha
//   (1 for a MASK fragment that is kept; a discarded one never gets here).
PointMaterial surfacePhongMaterial(const facet::SurfaceMaterial& m, const SurfaceCoordinates& at,
                                   const glm::dvec4& s);

// The tangent-space normal n_t = (2 t_n.rgb - 1) (normalScale, normalScale, 1), or no value
// without a normal texture.
std::optional<glm::dvec3> surfaceTangentNormal(const facet::SurfaceMaterial& m,
                                               const SurfaceCoordinates& at);

// Normal mapping: N_g = normalize(normal); T = normalize(t.xyz - N_g (N_g . t.xyz));
// B = sign(t.w) cross(N_g, T) (w < 0 gives -1, else +1); N = T n.x + B n.y + N_g n.z, not
// normalised. N = N_g where T cannot be made (|t.xyz - N_g (N_g . t.xyz)|^2 < 1e-12); a
// zero-length normal (dot < kZeroNormalSquared) is returned as it is, so the equation's
// zero-normal rule applies unchanged.
glm::dvec3 perturbNormal(const glm::dvec3& normal, const glm::dvec4& tangent,
                         const glm::dvec3& tangentNormal);

// The material Gouraud and Flat light with: k_a = k_d = baseColorFactor.rgb (1 -
// metallicFactor), k_s = mix(0.04, baseColorFactor.rgb, metallicFactor), beta =
// gltfShininess(roughnessFactor), k_e = 0, alpha = baseColorFactor.a.
PointMaterial surfaceFactorMaterial(const facet::SurfaceMaterial& m);

// Gouraud's and Flat's fragment for lighting parts D and S (interpolated or per triangle),
// c = t_base(uv) COLOR_0:
//   rgb = clamp(D c.rgb + S mix(1, c.rgb, metallicFactor) + emissiveFactor t_emissive.rgb)
//   a   = surfaceAlpha(baseColorFactor.a c.a)
// No value where MASK discards the fragment.
std::optional<glm::dvec4> surfaceSplitColor(const facet::SurfaceMaterial& m,
                                            const SplitLighting& lighting,
                                            const SurfaceCoordinates& at);

}  // namespace facet::oracle
