// SPDX-License-Identifier: MIT
#include "render/light_packing.hpp"

#include <cmath>

namespace facet::render {

std::uint32_t lightKind(const Light& light) {
  if (light.directional()) return 0;
  return light.spot() ? 2 : 1;
}

FrameUniforms packFrame(const Scene& scene, float aspect) {
  FrameUniforms out;
  gpu::FrameData& frame = out.data;
  frame.projection = scene.camera.projectionZeroToOne(aspect);
  frame.globalAmbient = scene.globalAmbient;
  out.lights.count = static_cast<std::uint32_t>(scene.lights.size());
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    const EyeSpaceLight eye = toEyeSpace(scene, light);
    gpu::LightData& l = frame.lights[i];
    // A directional light's L is constant: normalised here, in double
    // precision.
    l.position = eye.position.w == 0.0
                     ? glm::vec4(glm::vec3(glm::normalize(glm::dvec3(eye.position))), 0.0f)
                     : glm::vec4(eye.position);
    l.ambient = light.ambient;
    l.diffuse = light.diffuse;
    l.specular = light.specular;
    l.attenuation = glm::vec4(light.attenuation, 0.0f);
    const double cutoff = glm::radians(static_cast<double>(light.spotCutoffDegrees));
    // cos(90 degrees) is exactly 0, not 6e-17, so that dot(-L, s) = 0 is inside
    // the cone.
    const double cosCutoff = light.spotCutoffDegrees == 90.0f ? 0.0 : std::cos(cutoff);
    l.spot = glm::vec4(glm::vec3(eye.spotDirection), static_cast<float>(cosCutoff));
    const double cosInner = std::cos(glm::radians(static_cast<double>(light.spotInnerDegrees)));
    l.spotParams = glm::vec4(light.spotExponent, static_cast<float>(cosInner), light.range, 0.0f);
    out.lights.kinds |= lightKind(light) << (2 * i);
    if (light.attenuation != glm::vec3(1.0f, 0.0f, 0.0f)) out.lights.attenuated |= 1u << i;
    if (light.falloff == LightFalloff::Gltf) out.lights.gltfFalloff |= 1u << i;
  }
  return out;
}

}  // namespace facet::render
