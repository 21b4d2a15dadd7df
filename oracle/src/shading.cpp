#include "facet_oracle/shading.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "facet_oracle/transforms.hpp"

namespace facet::oracle {

namespace {

glm::dvec3 rgb(const glm::vec4& c) {
  return glm::dvec3(toDouble(c));
}

glm::dvec3 normalizedOrZero(const glm::dvec3& v) {
  const double len2 = glm::dot(v, v);
  // `> 0` and finite: a NaN or overflowing vector becomes zero instead of spreading.
  return (len2 > 0.0 && std::isfinite(len2)) ? v / std::sqrt(len2) : glm::dvec3(0.0);
}

// x^e with the contract's conventions: x^0 = 1 (also for x = 0), a base <= 0 with e > 0 gives 0.
double powClamped(double base, double exponent) {
  if (exponent == 0.0) return 1.0;
  if (!(base > 0.0)) return 0.0;
  return std::pow(std::min(base, 1.0), exponent);  // a cosine rounded above 1 stays 1
}

// 1 / (a + b d + c d^2). A denominator that is not positive (all-zero coefficients, or a = 0 with
// the light at the point) is out of contract; a huge finite factor keeps 0 * att = 0 and lets the
// final clamp saturate what is lit.
double attenuation(const facet::Light& light, double d) {
  constexpr double kMaxAttenuation = 1e30;
  const glm::dvec3 k = toDouble(light.attenuation);
  const double denominator = k.x + k.y * d + k.z * d * d;
  return denominator > 1.0 / kMaxAttenuation ? 1.0 / denominator : kMaxAttenuation;
}

// KHR_lights_punctual's range window: (1 - (d / range)^4) clamped to [0, 1]; range 0 is none.
double gltfRangeWindow(const facet::Light& light, double d) {
  const double range = static_cast<double>(light.range);
  if (!(range > 0.0)) return 1.0;
  const double ratio4 = std::pow(d / range, 4.0);
  return std::clamp(1.0 - ratio4, 0.0, 1.0);
}

// KHR_lights_punctual's cone: the square of the cosine's position between the outer cone
// (0) and the inner cone (1), over a width of at least 0.001 (as the specification's sample).
double gltfSpotFactor(const facet::Light& light, double cosine) {
  const double degree = std::numbers::pi / 180.0;
  const double cosOuter = std::cos(static_cast<double>(light.spotCutoffDegrees) * degree);
  const double cosInner = std::cos(static_cast<double>(light.spotInnerDegrees) * degree);
  const double t = std::clamp((cosine - cosOuter) / std::max(cosInner - cosOuter, 0.001), 0.0, 1.0);
  return t * t;
}

double spotFactor(const facet::Light& light, const glm::dvec3& L, const glm::dvec3& s) {
  const double cutoff = static_cast<double>(light.spotCutoffDegrees);
  if (cutoff == 180.0) return 1.0;
  const double cosine = glm::dot(-L, s);
  if (light.falloff == facet::LightFalloff::Gltf) return gltfSpotFactor(light, cosine);
  // The cone's edge at exactly 90 degrees is dot = 0 (std::cos gives 6e-17 there).
  const double edge = cutoff == 90.0 ? 0.0 : std::cos(cutoff * std::numbers::pi / 180.0);
  if (!(cosine >= edge)) return 0.0;
  return powClamped(std::max(cosine, 0.0), static_cast<double>(light.spotExponent));
}

double clampChannel(double v) {
  return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
}  // NaN -> 0

}  // namespace

std::vector<EyeLight> eyeSpaceLights(const facet::Scene& scene) {
  const glm::dmat4 view = viewMatrix(scene.camera);
  std::vector<EyeLight> out;
  out.reserve(scene.lights.size());
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const facet::Light& light = scene.lights[i];
    glm::dmat4 frame(1.0);  // attachment frame -> eye
    switch (light.attachment) {
      case facet::LightAttachment::World:
        frame = view;
        break;
      case facet::LightAttachment::Camera:
        break;
      case facet::LightAttachment::Node:
        if (light.node < 0 || static_cast<std::size_t>(light.node) >= scene.objects.size()) {
          throw std::invalid_argument("lights[" + std::to_string(i) + "].node = " +
                                      std::to_string(light.node) + ": not an object index");
        }
        frame = view * toDouble(scene.objects[static_cast<std::size_t>(light.node)].model);
        break;
    }
    // Homogeneous: a directional light (w = 0) is only rotated, a point light also moved.
    const glm::dvec4 position = frame * toDouble(light.position);
    const glm::dvec3 spot = normalizedOrZero(glm::dmat3(frame) * toDouble(light.spotDirection));
    out.push_back({position, spot, &light});
  }
  return out;
}

namespace {

// The sum over the lights, handed to `add` term by term: add(factor, ambient, diffuse,
// specular) for each light, factor = att * spot and each term a product k * I (diffuse and
// specular already times their cosine factors), or add(1, ambient, 0, 0) for a light at the
// point. Shared by the combined and the split equation, so that both see the same terms.
template <typename Add>
void forEachLightTerm(const glm::dvec3& P, const glm::dvec3& N, const PointMaterial& m,
                      const std::vector<EyeLight>& lights, Add&& add) {
  const double nn = glm::dot(N, N);
  const bool hasNormal = nn >= kZeroNormalSquared;  // false for NaN as well
  const glm::dvec3 n = hasNormal ? N / std::sqrt(nn) : glm::dvec3(0.0);
  glm::dvec3 V = normalizedOrZero(-P);
  if (V == glm::dvec3(0.0)) V = glm::dvec3(0.0, 0.0, 1.0);

  for (const EyeLight& eyeLight : lights) {
    const facet::Light& light = *eyeLight.light;
    const glm::dvec3 ambientTerm = m.ambient * rgb(light.ambient);
    glm::dvec3 L(0.0);
    double att = 1.0;
    double spot = 1.0;
    if (eyeLight.position.w == 0.0) {
      L = normalizedOrZero(glm::dvec3(eyeLight.position));
    } else {
      const glm::dvec3 toLight = glm::dvec3(eyeLight.position) / eyeLight.position.w - P;
      const double d = glm::length(toLight);
      att = attenuation(light, d);
      if (light.falloff == facet::LightFalloff::Gltf) att *= gltfRangeWindow(light, d);
      if (!(d >= kLightAtPointDistance)) {
        // L undefined: the light gives its ambient term only, unattenuated (at d = 0 the
        // attenuation 1 / a may be infinite when a = 0), and no cone.
        add(std::nullopt, ambientTerm, glm::dvec3(0.0), glm::dvec3(0.0));
        continue;
      }
      L = toLight / d;
      spot = spotFactor(light, L, eyeLight.spotDirection);
    }

    double diffuse = 0.0;
    double specular = 0.0;
    if (hasNormal) {
      const double nl = glm::dot(L, n);
      diffuse = std::max(nl, 0.0);
      const glm::dvec3 h = L + V;
      const double hh = glm::dot(h, h);
      if (nl > 0.0 && hh >= kZeroHalfVectorSquared) {
        specular = powClamped(std::max(glm::dot(n, h / std::sqrt(hh)), 0.0), m.shininess);
      }
    }
    add(att * spot, ambientTerm, diffuse * m.diffuse * rgb(light.diffuse),
        specular * m.specular * rgb(light.specular));
  }
}

// The colour is bounded (NaN -> 0) so that an extreme attenuation stays finite.
double bounded(double v) {
  return v > 0.0 ? (v < kMaxUnclamped ? v : kMaxUnclamped) : 0.0;
}

glm::dvec3 bounded(const glm::dvec3& c) {
  return {bounded(c.r), bounded(c.g), bounded(c.b)};
}

// What a glTF lobe makes of `m` at this point (docs/GLTF.md, "Materials"): the material with
// k_a times the occlusion and the highlight normalised, and, apart, the ambient the specular
// lobe reflects, E_spec * occlusion (Phong adds it to k_a; Gouraud and Flat carry it in S).
struct Lobe {
  PointMaterial material;
  glm::dvec3 ambientSpecular{0.0};
};
Lobe lobe(const glm::dvec3& P, const glm::dvec3& N, const PointMaterial& m) {
  if (!m.gltf) return {m, glm::dvec3(0.0)};
  const double nn = glm::dot(N, N);
  glm::dvec3 V = normalizedOrZero(-P);
  if (V == glm::dvec3(0.0)) V = glm::dvec3(0.0, 0.0, 1.0);
  const double mu =
      nn >= kZeroNormalSquared ? std::clamp(glm::dot(N / std::sqrt(nn), V), 0.0, 1.0) : 0.0;
  Lobe out{m, gltfAmbientSpecular(m.specular, m.gltf->roughness, mu) * m.gltf->occlusion};
  out.material.ambient = m.ambient * m.gltf->occlusion;
  out.material.specular = m.specular * ((m.shininess + 2.0) / 8.0);
  out.material.gltf.reset();
  return out;
}

}  // namespace

glm::dvec3 gltfAmbientSpecular(const glm::dvec3& ks, double roughness, double mu) {
  const double r = std::clamp(roughness, 0.0, 1.0);
  const double m = std::clamp(mu, 0.0, 1.0);
  const double lobe = 1.0 - 0.72 * std::pow(r, 2.3) * std::pow(m, 0.31);
  const double rim = std::pow(1.0 - m, 5.0) * std::pow(1.0 - r, 1.5);
  return ks * lobe + (glm::dvec3(1.0) - ks) * rim;
}

PointMaterial pointMaterial(const facet::Material& m) {
  return {rgb(m.ambient),
          rgb(m.diffuse),
          rgb(m.specular),
          rgb(m.emission),
          static_cast<double>(m.shininess),
          static_cast<double>(m.diffuse.a)};
}

glm::dvec4 shadeUnclamped(const glm::dvec3& P, const glm::dvec3& N, const PointMaterial& given,
                          const std::vector<EyeLight>& lights, const glm::dvec4& globalAmbient) {
  Lobe l = lobe(P, N, given);
  l.material.ambient += l.ambientSpecular;
  const PointMaterial& m = l.material;
  glm::dvec3 color = m.emission + m.ambient * glm::dvec3(globalAmbient);
  forEachLightTerm(P, N, m, lights,
                   [&](std::optional<double> factor, const glm::dvec3& ambient,
                       const glm::dvec3& diffuse, const glm::dvec3& specular) {
                     if (!factor) {
                       color += ambient;
                     } else {
                       color += *factor * (ambient + diffuse + specular);
                     }
                   });
  // Alpha clamped: that changes nothing for a validated material and keeps an invalid one from
  // producing a non-finite or out-of-range value.
  return {bounded(color), clampChannel(m.alpha)};
}

glm::dvec4 shadeUnclamped(const glm::dvec3& P, const glm::dvec3& N, const facet::Material& m,
                          const std::vector<EyeLight>& lights, const glm::dvec4& globalAmbient) {
  return shadeUnclamped(P, N, pointMaterial(m), lights, globalAmbient);
}

namespace {

SplitLighting splitTerms(const glm::dvec3& P, const glm::dvec3& N, const PointMaterial& m,
                         const std::vector<EyeLight>& lights, const glm::dvec4& globalAmbient) {
  SplitLighting out{m.emission + m.ambient * glm::dvec3(globalAmbient), glm::dvec3(0.0)};
  forEachLightTerm(P, N, m, lights,
                   [&](std::optional<double> factor, const glm::dvec3& ambient,
                       const glm::dvec3& diffuse, const glm::dvec3& specular) {
                     if (!factor) {
                       out.diffuse += ambient;
                     } else {
                       out.diffuse += *factor * (ambient + diffuse);
                       out.specular += *factor * specular;
                     }
                   });
  return out;
}

}  // namespace

SplitLighting shadeSplit(const glm::dvec3& P, const glm::dvec3& N, const PointMaterial& given,
                         const std::vector<EyeLight>& lights, const glm::dvec4& globalAmbient) {
  const Lobe l = lobe(P, N, given);
  SplitLighting out = splitTerms(P, N, l.material, lights, globalAmbient);
  if (given.gltf) {
    // The ambient the specular lobe reflects is specular: S, every ambient term with E_spec.
    PointMaterial ambientOnly;
    ambientOnly.ambient = l.ambientSpecular;
    out.specular += splitTerms(P, N, ambientOnly, lights, globalAmbient).diffuse;
  }
  return {bounded(out.diffuse), bounded(out.specular)};
}

glm::dvec4 clampColor(const glm::dvec4& c) {
  return {clampChannel(c.r), clampChannel(c.g), clampChannel(c.b), clampChannel(c.a)};
}

glm::dvec4 shade(const glm::dvec3& P, const glm::dvec3& N, const facet::Material& m,
                 const std::vector<EyeLight>& lights, const glm::dvec4& globalAmbient) {
  return clampColor(shadeUnclamped(P, N, m, lights, globalAmbient));
}

}  // namespace facet::oracle
