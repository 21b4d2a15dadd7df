// SPDX-License-Identifier: MIT
// The frame uniforms (gpu::FrameData): the projection, the global ambient term
// and every light carried to eye space by its attachment, plus the per-light
// bits the pipeline key specializes on. Pure CPU: no device.
#pragma once

#include <cstdint>

#include "facet/scene.hpp"
#include "gpu_layout.hpp"

namespace facet::render {

// The lights as the specialization constants see them
// (shaders/spec_constants.h).
struct LightBits {
  std::uint32_t count = 0;
  std::uint32_t kinds = 0;        // 2 bits per light, light i at bits 2i..2i+1
  std::uint32_t attenuated = 0;   // bit i: light i's attenuation is not (1, 0, 0)
  std::uint32_t gltfFalloff = 0;  // bit i: light i uses LightFalloff::Gltf
};

struct FrameUniforms {
  gpu::FrameData data{};
  LightBits lights;
};

// 0 directional, 1 point, 2 spot: LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT of
// lighting.glsl.
std::uint32_t lightKind(const Light& light);

// The frame's uniforms for an image of `aspect` = width / height. Requires a
// valid scene (validateScene): at most kMaxLights lights, node attachments
// naming an object.
FrameUniforms packFrame(const Scene& scene, float aspect);

}  // namespace facet::render
