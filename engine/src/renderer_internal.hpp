// Engine-internal access to the Renderer for code that adds its own Vulkan work to a frame (the
// window's presenter): semaphores for the submission and commands recorded after the draws.
#pragma once

#include <functional>
#include <vector>

#include <vulkan/vulkan.h>

#include "facet/renderer.hpp"
#include "vk/context.hpp"

namespace facet::detail {

struct SubmitHooks {
  std::vector<VkSemaphoreSubmitInfo> waits;
  std::vector<VkSemaphoreSubmitInfo> signals;
  // Recorded after the draws. The colour target is then in TRANSFER_SRC_OPTIMAL, its writes made
  // visible to the transfer stages; the hook must leave it in that layout.
  std::function<void(VkCommandBuffer, VkImage color, VkExtent2D extent)> afterRendering;
};

struct RendererAccess {
  static const vk::Context& context(const Renderer& renderer);
  static FrameId submit(Renderer& renderer, const Scene& scene, const RenderSettings& settings,
                        bool readback, const SubmitHooks& hooks);
  // Waits for a frame submitted without read-back and frees its slot.
  static FrameStats wait(Renderer& renderer, FrameId frame);
};

}  // namespace facet::detail
