// SPDX-License-Identifier: MIT
// The shading equation of SHADING_MODEL.md as lighting.glsl's shade() evaluates it, in double:
// what the automatic choice's estimate (error_estimate.hpp) shades its sample with, for each
// method and for the true surface. Not the oracle's: oracle shares no code with this file.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "facet/scene.hpp"

namespace facet::detail {

inline constexpr double kZeroLength2 = 1e-12;  // as ZERO_LENGTH2 in lighting.glsl

class ShadingEquation {
 public:
  explicit ShadingEquation(const Scene& scene);

  // `clampResult` false: lighting.glsl's shadeUnclamped (what Gouraud interpolates by default).
  glm::dvec3 shade(const glm::dvec3& p, const glm::dvec3& rawNormal, const Material& m,
                   bool clampResult = true) const;

 private:
  enum class Kind { Directional, Point, Spot };

  struct EyeLight {
    Kind kind = Kind::Point;
    glm::dvec3 position{0.0};  // eye space; a directional light's unit direction
    glm::dvec3 ambient{0.0}, diffuse{0.0}, specular{0.0};
    glm::dvec3 attenuation{1.0, 0.0, 0.0};
    bool attenuated = false;
    bool gltf = false;
    glm::dvec3 spotDirection{0.0, 0.0, -1.0};
    double cosCutoff = -1.0, exponent = 0.0, cosInner = 1.0, range = 0.0;
  };

  glm::dvec3 globalAmbient_;
  std::vector<EyeLight> lights_;
};

}  // namespace facet::detail
