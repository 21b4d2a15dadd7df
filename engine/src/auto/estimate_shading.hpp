// SPDX-License-Identifier: MIT
// The shading equation of SHADING_MODEL.md as lighting.glsl's shade() evaluates it, in double,
// and for glTF materials as surface.glsl's shadeSurface and shadeSplit evaluate it (their factors;
// textures are not read):
// what the automatic choice's estimate (error_estimate.hpp) shades its sample with, for each
// method and for the true surface. Not the oracle's: oracle/ shares no code with this file.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "facet/scene.hpp"
#include "facet/texture.hpp"

namespace facet::detail {

inline constexpr double kZeroLength2 = 1e-12;  // as ZERO_LENGTH2 in lighting.glsl

class ShadingEquation {
 public:
  explicit ShadingEquation(const Scene& scene);

  // `clampResult` false: lighting.glsl's shadeUnclamped (what Gouraud interpolates by default).
  glm::dvec3 shade(const glm::dvec3& p, const glm::dvec3& rawNormal, const Material& m,
                   bool clampResult = true) const;

  // A glTF material at one point (docs/SHADING_MODEL.md, "Textured surfaces"): its factors, the
  // base colour s already multiplied by the vertex colour where the method does so.
  struct SurfacePoint {
    glm::dvec3 kd{0.0}, ks{0.0}, ke{0.0};
    double roughness = 1.0, shininess = 0.0;
  };
  static SurfacePoint surfacePoint(const SurfaceMaterial& surface, const glm::dvec3& baseColour);

  // surface.glsl's shadeSurface (Phong, per fragment), clamped.
  glm::dvec3 shadeSurface(const glm::dvec3& p, const glm::dvec3& rawNormal,
                          const SurfacePoint& m) const;
  // surface.glsl's shadeSplit (Gouraud per vertex, Flat per triangle): the parts D and S, each
  // in [0, 65504] (in [0, 1] with `clampAtVertex`), combined per fragment by combineSplit.
  void shadeSplit(const glm::dvec3& p, const glm::dvec3& rawNormal, const SurfacePoint& m,
                  bool clampAtVertex, glm::dvec3& d, glm::dvec3& s) const;
  // clamp(D c + S mix(1, c, metallic) + k_e), c the fragment's vertex colour.
  static glm::dvec3 combineSplit(const SurfaceMaterial& surface, const glm::dvec3& d,
                                 const glm::dvec3& s, const glm::dvec3& vertexColour);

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

  // The direction to a light at p, its attenuation times its spot factor, and whether p is at
  // the light (where only its ambient term counts).
  struct LightAt {
    glm::dvec3 l{0.0};
    double factor = 1.0;
    bool atPoint = false;
  };
  static LightAt lightAt(const EyeLight& light, const glm::dvec3& p);

  // The unit normal (where it is defined), the direction to the eye and N.V at p, as both of
  // surface.glsl's functions start.
  struct ViewAt {
    bool hasNormal = false;
    glm::dvec3 n{0.0}, v{0.0, 0.0, 1.0};
    double mu = 0.0;  // N.V clamped to [0, 1]; 0 without a normal
  };
  static ViewAt viewAt(const glm::dvec3& p, const glm::dvec3& rawNormal);
  // The Blinn-Phong highlight (N.H)^shininess for a light in direction l with N.L = ln, or 0
  // where the contract leaves it out (no normal, the light behind, H undefined).
  static double highlight(const ViewAt& view, const glm::dvec3& l, double ln, double shininess);

  glm::dvec3 globalAmbient_;
  std::vector<EyeLight> lights_;
};

}  // namespace facet::detail
