// SPDX-License-Identifier: MIT
// One object's slot of the per-object uniform buffer (gpu::ObjectData): its
// matrices, front and back materials, the Phong fragment stage's packed data
// and, for textured surfaces, the material's factors and texture transforms.
// Pure CPU: no device.
#pragma once

#include "facet/scene.hpp"
#include "gpu_layout.hpp"
#include "render/draw_list.hpp"

namespace facet::render {

gpu::MaterialData toGpu(const Material& material);

// `frame` is the frame's uniforms (packFrame), from which Phong's per-light
// products are made.
gpu::ObjectData objectData(const Object& object, const Draw& draw, const gpu::FrameData& frame);

}  // namespace facet::render
