#include "facet_oracle/surface_material.hpp"

#include <algorithm>
#include <cmath>

#include "facet_oracle/texture_sampling.hpp"
#include "facet_oracle/transforms.hpp"

namespace facet::oracle {

namespace {

// Where the tangent cannot be made orthogonal to the normal (SHADING_MODEL.md).
constexpr double kZeroTangentSquared = 1e-12;
// glTF's dielectric specular reflectance.
constexpr double kDielectricSpecular = 0.04;

glm::dvec3 mixVec(const glm::dvec3& a, const glm::dvec3& b, double t) {
  return a * (1.0 - t) + b * t;
}

}  // namespace

double gltfShininess(double roughness) {
  const double r = std::clamp(roughness, 0.0, 1.0);
  const double alpha = r * r;
  const double alpha2 = alpha * alpha;
  if (alpha2 <= 2.0 / (kMaxGltfShininess + 2.0)) return kMaxGltfShininess;
  return std::max(2.0 / alpha2 - 2.0, 0.0);
}

glm::dvec4 sampleSurfaceTexture(const std::optional<facet::TextureBinding>& binding,
                                const SurfaceCoordinates& at, bool srgb, const glm::dvec4& absent) {
  if (!binding || !binding->image) return absent;
  const std::size_t set = binding->texCoord == 1 ? 1 : 0;
  return sampleTexture(*binding, at.uv[set], at.dUVdx[set], at.dUVdy[set], srgb);
}

glm::dvec4 surfaceBaseColor(const facet::SurfaceMaterial& m, const SurfaceCoordinates& at) {
  return toDouble(m.baseColorFactor) * sampleSurfaceTexture(m.baseColor, at, true) * at.color;
}

std::optional<double> surfaceAlpha(const facet::SurfaceMaterial& m, double a) {
  switch (m.alphaMode) {
    case facet::AlphaMode::Opaque:
      return 1.0;
    case facet::AlphaMode::Mask:
      if (a < static_cast<double>(m.alphaCutoff)) return std::nullopt;
      return 1.0;
    case facet::AlphaMode::Blend:
      return std::clamp(a, 0.0, 1.0);
  }
  return 1.0;
}

PointMaterial surfacePhongMaterial(const facet::SurfaceMaterial& m, const SurfaceCoordinates& at,
                                   const glm::dvec4& s) {
  const glm::dvec4 mr = sampleSurfaceTexture(m.metallicRoughness, at, false);
  const double metallic = static_cast<double>(m.metallicFactor) * mr.b;
  const double roughness = static_cast<double>(m.roughnessFactor) * mr.g;
  const double occlusion = 1.0 + static_cast<double>(m.occlusionStrength) *
                                     (sampleSurfaceTexture(m.occlusion, at, false).r - 1.0);
  const glm::dvec3 base(s);

  PointMaterial out;
  // docs/GLTF.md, "Materials": F0 = k_s; the diffuse keeps what the Fresnel term leaves.
  out.specular = mixVec(glm::dvec3(kDielectricSpecular), base, metallic);
  out.diffuse = base * (1.0 - metallic) * (glm::dvec3(1.0) - out.specular);
  out.ambient = out.diffuse;
  out.gltf = GltfLobe{roughness, occlusion};
  out.emission =
      toDouble(m.emissiveFactor) * glm::dvec3(sampleSurfaceTexture(m.emissive, at, true));
  out.shininess = gltfShininess(roughness);
  out.alpha = surfaceAlpha(m, s.a).value_or(1.0);
  return out;
}

std::optional<glm::dvec3> surfaceTangentNormal(const facet::SurfaceMaterial& m,
                                               const SurfaceCoordinates& at) {
  if (!m.normal || !m.normal->image) return std::nullopt;
  const glm::dvec3 t(sampleSurfaceTexture(m.normal, at, false));
  const double scale = static_cast<double>(m.normalScale);
  return (2.0 * t - 1.0) * glm::dvec3(scale, scale, 1.0);
}

glm::dvec3 perturbNormal(const glm::dvec3& normal, const glm::dvec4& tangent,
                         const glm::dvec3& tangentNormal) {
  const double nn = glm::dot(normal, normal);
  if (!(nn >= kZeroNormalSquared)) return normal;
  const glm::dvec3 n = normal / std::sqrt(nn);
  const glm::dvec3 t0(tangent);
  const glm::dvec3 t1 = t0 - n * glm::dot(n, t0);
  const double tt = glm::dot(t1, t1);
  if (!(tt >= kZeroTangentSquared) || !std::isfinite(tt)) return n;
  const glm::dvec3 t = t1 / std::sqrt(tt);
  const glm::dvec3 b = (tangent.w < 0.0 ? -1.0 : 1.0) * glm::cross(n, t);
  return t * tangentNormal.x + b * tangentNormal.y + n * tangentNormal.z;
}

PointMaterial surfaceFactorMaterial(const facet::SurfaceMaterial& m) {
  const glm::dvec3 base(toDouble(m.baseColorFactor));
  const double metallic = static_cast<double>(m.metallicFactor);
  PointMaterial out;
  out.specular = mixVec(glm::dvec3(kDielectricSpecular), base, metallic);
  out.diffuse = base * (1.0 - metallic) * (glm::dvec3(1.0) - out.specular);
  out.ambient = out.diffuse;
  out.gltf = GltfLobe{static_cast<double>(m.roughnessFactor), 1.0};
  out.emission = glm::dvec3(0.0);
  out.shininess = gltfShininess(static_cast<double>(m.roughnessFactor));
  out.alpha = static_cast<double>(m.baseColorFactor.a);
  return out;
}

std::optional<glm::dvec4> surfaceSplitColor(const facet::SurfaceMaterial& m,
                                            const SplitLighting& lighting,
                                            const SurfaceCoordinates& at) {
  const std::optional<double> alpha = surfaceAlpha(m, surfaceBaseColor(m, at).a);
  if (!alpha) return std::nullopt;
  const glm::dvec3 c =
      glm::dvec3(sampleSurfaceTexture(m.baseColor, at, true)) * glm::dvec3(at.color);
  const glm::dvec3 emission =
      toDouble(m.emissiveFactor) * glm::dvec3(sampleSurfaceTexture(m.emissive, at, true));
  const glm::dvec3 rgb =
      lighting.diffuse * c +
      lighting.specular * mixVec(glm::dvec3(1.0), c, static_cast<double>(m.metallicFactor)) +
      emission;
  return clampColor(glm::dvec4(rgb, *alpha));
}

}  // namespace facet::oracle
