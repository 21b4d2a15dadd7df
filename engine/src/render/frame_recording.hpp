// SPDX-License-Identifier: MIT
// Records one frame's command buffer from plain handles: layout transitions,
// dynamic rendering with clear (and the 4x resolve), a viewport with negative
// height (NDC +Y up, counter-clockwise on screen is front, as in OpenGL), the
// draws, then the hook's commands and the copy of the colour image to the host
// buffer. Knows nothing of scenes: the draw list and the caches have already
// turned the scene into the handles below.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>
#include <glm/glm.hpp>

#include "render/render_target.hpp"
#include "renderer_internal.hpp"

namespace facet::render {

struct RecordedDraw {
  VkPipeline pipeline = VK_NULL_HANDLE;
  std::uint32_t objectOffset = 0;               // into the dynamic object uniform buffer
  VkDescriptorSet meshSet = VK_NULL_HANDLE;     // set 1
  VkDescriptorSet surfaceSet = VK_NULL_HANDLE;  // set 2, textured surfaces only
  VkBuffer vertices = VK_NULL_HANDLE;           // binding 0: gpu::Vertex
  VkBuffer surfaceVertices = VK_NULL_HANDLE;    // binding 1: gpu::SurfaceVertex (surfaces)
  VkBuffer indices = VK_NULL_HANDLE;
  std::uint32_t indexCount = 0;
  // Flat by vertex pulling: the vertex shader reads its triangle from the
  // storage buffers, one invocation per corner, in a non-indexed draw.
  bool pulled = false;
};

struct FrameRecording {
  VkCommandBuffer commandBuffer = VK_NULL_HANDLE;
  const RenderTarget* target = nullptr;
  glm::vec4 background{0.0f};
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkDescriptorSet frameSet = VK_NULL_HANDLE;  // set 0
  bool readback = false;                      // copy the colour image to target->readback
  const detail::SubmitHooks* hooks = nullptr;
};

// Resets and records `frame.commandBuffer`; the draws in the order given.
void recordFrame(const FrameRecording& frame, const std::vector<RecordedDraw>& draws);

}  // namespace facet::render
