// SPDX-License-Identifier: MIT
#include "auto/estimate_shading.hpp"

#include <algorithm>
#include <cmath>

#include "facet/gltf.hpp"

namespace facet::detail {

namespace {

constexpr double kLightAtPoint = 1e-6;

// x^e with x^0 = 1, a non-positive base giving 0 and the base clamped to 1 (definedPow).
double definedPow(double x, double e) {
  if (e == 0.0) return 1.0;
  return x > 0.0 ? std::pow(std::min(x, 1.0), e) : 0.0;
}

glm::dvec3 rgb(const glm::vec4& v) {
  return glm::dvec3(v.r, v.g, v.b);
}

}  // namespace

ShadingEquation::ShadingEquation(const Scene& scene) : globalAmbient_(rgb(scene.globalAmbient)) {
  for (const Light& light : scene.lights) {
    const EyeSpaceLight eye = toEyeSpace(scene, light);
    EyeLight l;
    l.kind = light.directional() ? Kind::Directional : light.spot() ? Kind::Spot : Kind::Point;
    l.position =
        light.directional() ? glm::normalize(glm::dvec3(eye.position)) : glm::dvec3(eye.position);
    l.ambient = rgb(light.ambient);
    l.diffuse = rgb(light.diffuse);
    l.specular = rgb(light.specular);
    l.attenuation = glm::dvec3(light.attenuation);
    l.attenuated = light.attenuation != glm::vec3(1.0f, 0.0f, 0.0f);
    l.gltf = light.falloff == LightFalloff::Gltf;
    l.spotDirection = eye.spotDirection;
    l.cosCutoff = light.spotCutoffDegrees == 90.0f
                      ? 0.0
                      : std::cos(glm::radians(static_cast<double>(light.spotCutoffDegrees)));
    l.exponent = light.spotExponent;
    l.cosInner = std::cos(glm::radians(static_cast<double>(light.spotInnerDegrees)));
    l.range = light.range;
    lights_.push_back(l);
  }
}

ShadingEquation::LightAt ShadingEquation::lightAt(const EyeLight& light, const glm::dvec3& p) {
  LightAt out;
  out.l = light.position;
  double attenuation = 1.0, spot = 1.0;
  if (light.kind != Kind::Directional) {
    const glm::dvec3 toLight = light.position - p;
    const double d = glm::length(toLight);
    out.atPoint = d < kLightAtPoint;
    out.l = d > 0.0 ? toLight / d : glm::dvec3(0.0);
    if (light.attenuated) {
      const glm::dvec3& abc = light.attenuation;
      attenuation = 1.0 / std::max(abc.x + d * (abc.y + abc.z * d), 1e-30);
    }
    if (light.gltf && light.range > 0.0) {
      const double r = d / light.range;
      attenuation *= std::clamp(1.0 - (r * r) * (r * r), 0.0, 1.0);
    }
    if (light.kind == Kind::Spot) {
      const double c = glm::dot(-out.l, light.spotDirection);
      if (light.gltf) {
        const double t = std::clamp(
            (c - light.cosCutoff) / std::max(light.cosInner - light.cosCutoff, 0.001), 0.0, 1.0);
        spot = t * t;
      } else {
        spot = c >= light.cosCutoff ? definedPow(c, light.exponent) : 0.0;
      }
    }
  }
  out.factor = attenuation * spot;
  return out;
}

glm::dvec3 ShadingEquation::shade(const glm::dvec3& p, const glm::dvec3& rawNormal,
                                  const Material& m, bool clampResult) const {
  glm::dvec3 colour = rgb(m.emission) + rgb(m.ambient) * globalAmbient_;
  const ViewAt view = viewAt(p, rawNormal);
  const bool specular = m.hasSpecular();
  for (const EyeLight& light : lights_) {
    const LightAt at = lightAt(light, p);
    const glm::dvec3& l = at.l;
    const glm::dvec3 ambient = rgb(m.ambient) * light.ambient;
    const double ln = glm::dot(l, view.n);
    glm::dvec3 term =
        ambient + (view.hasNormal ? std::max(ln, 0.0) : 0.0) * rgb(m.diffuse) * light.diffuse;
    if (specular) term += highlight(view, l, ln, m.shininess) * rgb(m.specular) * light.specular;
    colour += at.atPoint ? ambient : at.factor * term;
  }
  return clampResult ? glm::clamp(colour, 0.0, 1.0) : glm::clamp(colour, 0.0, 65504.0);
}

namespace {

// surface.glsl's ambientSpecular: E_spec, the light the specular lobe reflects of an ambient.
glm::dvec3 ambientSpecular(const glm::dvec3& ks, double roughness, double mu) {
  const double r = std::clamp(roughness, 0.0, 1.0), m = std::clamp(mu, 0.0, 1.0);
  const double lobe = 1.0 - 0.72 * definedPow(r, 2.3) * definedPow(m, 0.31);
  const double rim = definedPow(1.0 - m, 5.0) * definedPow(1.0 - r, 1.5);
  return ks * lobe + (glm::dvec3(1.0) - ks) * rim;
}

}  // namespace

ShadingEquation::SurfacePoint ShadingEquation::surfacePoint(const SurfaceMaterial& surface,
                                                            const glm::dvec3& baseColour) {
  SurfacePoint out;
  const double metallic = std::clamp(static_cast<double>(surface.metallicFactor), 0.0, 1.0);
  out.ks = glm::mix(glm::dvec3(0.04), baseColour, metallic);
  out.kd = baseColour * (1.0 - metallic) * (glm::dvec3(1.0) - out.ks);
  out.ke = glm::dvec3(surface.emissiveFactor);
  out.roughness = surface.roughnessFactor;
  out.shininess = shininessFromRoughness(surface.roughnessFactor);
  return out;
}

ShadingEquation::ViewAt ShadingEquation::viewAt(const glm::dvec3& p, const glm::dvec3& rawNormal) {
  ViewAt view;
  const double n2 = glm::dot(rawNormal, rawNormal);
  view.hasNormal = n2 >= kZeroLength2;
  if (view.hasNormal) view.n = rawNormal / std::sqrt(n2);
  const double p2 = glm::dot(p, p);
  if (p2 > 0.0) view.v = -p / std::sqrt(p2);
  if (view.hasNormal) view.mu = std::clamp(glm::dot(view.n, view.v), 0.0, 1.0);
  return view;
}

double ShadingEquation::highlight(const ViewAt& view, const glm::dvec3& l, double ln,
                                  double shininess) {
  const glm::dvec3 h = l + view.v;
  const double h2 = glm::dot(h, h);
  if (!view.hasNormal || !(ln > 0.0) || !(h2 >= kZeroLength2)) return 0.0;
  return definedPow(glm::dot(view.n, h / std::sqrt(h2)), shininess);
}

glm::dvec3 ShadingEquation::shadeSurface(const glm::dvec3& p, const glm::dvec3& rawNormal,
                                         const SurfacePoint& m) const {
  const ViewAt view = viewAt(p, rawNormal);
  const bool hasNormal = view.hasNormal;
  const glm::dvec3& n = view.n;
  const glm::dvec3 ka = m.kd + ambientSpecular(m.ks, m.roughness, view.mu);
  const glm::dvec3 ks = m.ks * ((m.shininess + 2.0) / 8.0);
  glm::dvec3 colour = m.ke + ka * globalAmbient_;
  for (const EyeLight& light : lights_) {
    const LightAt at = lightAt(light, p);
    const glm::dvec3 ambient = ka * light.ambient;
    const double ln = glm::dot(at.l, n);
    const glm::dvec3 term = ambient + (hasNormal ? std::max(ln, 0.0) : 0.0) * m.kd * light.diffuse +
                            highlight(view, at.l, ln, m.shininess) * ks * light.specular;
    colour += at.atPoint ? ambient : at.factor * term;
  }
  return glm::clamp(colour, 0.0, 1.0);
}

void ShadingEquation::shadeSplit(const glm::dvec3& p, const glm::dvec3& rawNormal,
                                 const SurfacePoint& m, bool clampAtVertex, glm::dvec3& d,
                                 glm::dvec3& s) const {
  const ViewAt view = viewAt(p, rawNormal);
  const bool hasNormal = view.hasNormal;
  const glm::dvec3& n = view.n;
  const glm::dvec3 lobeAmbient = ambientSpecular(m.ks, m.roughness, view.mu);
  const double norm = (m.shininess + 2.0) / 8.0;
  d = m.kd * globalAmbient_;
  s = lobeAmbient * globalAmbient_;
  for (const EyeLight& light : lights_) {
    const LightAt at = lightAt(light, p);
    const glm::dvec3 ambient = m.kd * light.ambient;
    const double ln = glm::dot(at.l, n);
    const glm::dvec3 diffuseTerm =
        ambient + (hasNormal ? std::max(ln, 0.0) : 0.0) * m.kd * light.diffuse;
    const glm::dvec3 specularTerm =
        highlight(view, at.l, ln, m.shininess) * norm * m.ks * light.specular;
    d += at.atPoint ? ambient : at.factor * diffuseTerm;
    s += at.atPoint ? lobeAmbient * light.ambient
                    : at.factor * (specularTerm + lobeAmbient * light.ambient);
  }
  const double high = clampAtVertex ? 1.0 : 65504.0;
  d = glm::clamp(d, 0.0, high);
  s = glm::clamp(s, 0.0, high);
}

glm::dvec3 ShadingEquation::combineSplit(const SurfaceMaterial& surface, const glm::dvec3& d,
                                         const glm::dvec3& s, const glm::dvec3& vertexColour) {
  const double metallic = surface.metallicFactor;
  return glm::clamp(d * vertexColour + s * glm::mix(glm::dvec3(1.0), vertexColour, metallic) +
                        glm::dvec3(surface.emissiveFactor),
                    0.0, 1.0);
}

}  // namespace facet::detail
