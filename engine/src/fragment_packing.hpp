// The Phong fragment stage's per-draw data, computed once per object and frame on the CPU and
// delivered as flat varyings, so that the fragment shader reads no uniform block (lavapipe
// gathers every uniform read per fragment lane). The layout is the one shaders/lighting.glsl
// documents above lightBase(); the two must change together.
#pragma once

#include <cstdint>

#include "gpu_layout.hpp"

namespace facet::gpu {

// What the layout depends on: the pipeline's specialization constants.
struct PackingShape {
  std::uint32_t lightCount = 0;
  std::uint32_t lightKinds = 0;        // 2 bits per light: 0 directional, 1 point, 2 spot
  std::uint32_t lightAttenuated = 0;   // bit per light
  std::uint32_t lightGltfFalloff = 0;  // bit per light
  bool twoSided = false;
  bool specular = true;
};

// The number of vec4 slots the layout needs (may exceed kMaxPackedSlots: then the fragment stage
// reads the uniform blocks instead).
std::uint32_t packedSlotCount(const PackingShape& shape);

// The smallest compiled flat-input array that holds `count` slots, or 0 when none does.
std::uint32_t packedInterfaceSize(std::uint32_t count);

// Fills object.packed from the frame's eye-space lights and the object's two materials.
// Requires packedSlotCount(shape) <= kMaxPackedSlots.
void packFragmentData(const PackingShape& shape, const FrameData& frame, ObjectData& object);

}  // namespace facet::gpu
