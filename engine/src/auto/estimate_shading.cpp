// SPDX-License-Identifier: MIT
#include "auto/estimate_shading.hpp"

#include <algorithm>
#include <cmath>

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

glm::dvec3 ShadingEquation::shade(const glm::dvec3& p, const glm::dvec3& rawNormal,
                                  const Material& m, bool clampResult) const {
  glm::dvec3 colour = rgb(m.emission) + rgb(m.ambient) * globalAmbient_;
  const double n2 = glm::dot(rawNormal, rawNormal);
  const bool hasNormal = n2 >= kZeroLength2;
  const glm::dvec3 n = hasNormal ? rawNormal / std::sqrt(n2) : glm::dvec3(0.0);
  const double p2 = glm::dot(p, p);
  const glm::dvec3 v = p2 > 0.0 ? -p / std::sqrt(p2) : glm::dvec3(0.0, 0.0, 1.0);
  const bool specular = m.hasSpecular();
  for (const EyeLight& light : lights_) {
    glm::dvec3 l = light.position;
    double attenuation = 1.0, spot = 1.0;
    bool atPoint = false;
    if (light.kind != Kind::Directional) {
      const glm::dvec3 toLight = light.position - p;
      const double d = glm::length(toLight);
      atPoint = d < kLightAtPoint;
      l = d > 0.0 ? toLight / d : glm::dvec3(0.0);
      if (light.attenuated) {
        const glm::dvec3& abc = light.attenuation;
        attenuation = 1.0 / std::max(abc.x + d * (abc.y + abc.z * d), 1e-30);
      }
      if (light.gltf && light.range > 0.0) {
        const double r = d / light.range;
        attenuation *= std::clamp(1.0 - (r * r) * (r * r), 0.0, 1.0);
      }
      if (light.kind == Kind::Spot) {
        const double c = glm::dot(-l, light.spotDirection);
        if (light.gltf) {
          const double t = std::clamp(
              (c - light.cosCutoff) / std::max(light.cosInner - light.cosCutoff, 0.001), 0.0, 1.0);
          spot = t * t;
        } else {
          spot = c >= light.cosCutoff ? definedPow(c, light.exponent) : 0.0;
        }
      }
    }
    const glm::dvec3 ambient = rgb(m.ambient) * light.ambient;
    const double ln = glm::dot(l, n);
    glm::dvec3 term =
        ambient + (hasNormal ? std::max(ln, 0.0) : 0.0) * rgb(m.diffuse) * light.diffuse;
    if (specular) {
      const glm::dvec3 h = l + v;
      const double h2 = glm::dot(h, h);
      if (hasNormal && ln > 0.0 && h2 >= kZeroLength2) {
        term += definedPow(glm::dot(n, h / std::sqrt(h2)), m.shininess) * rgb(m.specular) *
                light.specular;
      }
    }
    colour += atPoint ? ambient : attenuation * spot * term;
  }
  return clampResult ? glm::clamp(colour, 0.0, 1.0) : glm::clamp(colour, 0.0, 65504.0);
}

}  // namespace facet::detail
