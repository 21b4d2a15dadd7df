// SPDX-License-Identifier: MIT
#include "render/frame_recording.hpp"

#include <array>

#include "vk/check.hpp"
#include "vk/commands.hpp"

namespace facet::render {

void recordFrame(const FrameRecording& frame, const std::vector<RecordedDraw>& draws) {
  const RenderTarget& target = *frame.target;
  VkCommandBuffer cmd = frame.commandBuffer;
  const detail::SubmitHooks* hooks = frame.hooks;
  const bool readback = frame.readback;
  FACET_VK_CHECK(vkResetCommandBuffer(cmd, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  FACET_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));

  // The slot's previous frame either copied the image out or (renderOnly) only
  // wrote it.
  vk::imageBarrier(
      cmd, target.color.get(), VK_IMAGE_ASPECT_COLOR_BIT,
      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
      VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
      VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT,
      VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  if (target.samples > 1) {
    vk::imageBarrier(cmd, target.multisample.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT,
                     VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  }
  vk::imageBarrier(
      cmd, target.depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
      VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);

  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = target.color.view();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {
      {frame.background.r, frame.background.g, frame.background.b, frame.background.a}};
  if (target.samples > 1) {
    // Drawn into the multisampled image, averaged into the single-sampled one
    // at the end of the pass; the samples themselves need not be stored.
    color.imageView = target.multisample.view();
    color.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
    color.resolveImageView = target.color.view();
    color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = target.depth.view();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  const VkExtent2D extent = target.extent();
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &rendering);

  // Negative height: NDC +Y up lands at the top row, as in OpenGL
  // (SHADING_MODEL.md spaces).
  const VkViewport viewport{0.0f,
                            static_cast<float>(target.height),
                            static_cast<float>(target.width),
                            -static_cast<float>(target.height),
                            0.0f,
                            1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);

  VkPipeline bound = VK_NULL_HANDLE;
  for (const RecordedDraw& draw : draws) {
    if (draw.pipeline != bound) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
      bound = draw.pipeline;
    }
    const std::array<VkDescriptorSet, 3> sets = {frame.frameSet, draw.meshSet, draw.surfaceSet};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, frame.layout, 0,
                            draw.surfaceSet != VK_NULL_HANDLE ? 3 : 2, sets.data(), 1,
                            &draw.objectOffset);
    if (draw.pulled) {
      vkCmdDraw(cmd, draw.indexCount, 1, 0, 0);
    } else {
      const VkDeviceSize zero = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, &draw.vertices, &zero);
      if (draw.surfaceSet != VK_NULL_HANDLE)
        vkCmdBindVertexBuffers(cmd, 1, 1, &draw.surfaceVertices, &zero);
      vkCmdBindIndexBuffer(cmd, draw.indices, 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(cmd, draw.indexCount, 1, 0, 0, 0);
    }
  }
  vkCmdEndRendering(cmd);

  const bool hooked = hooks != nullptr && hooks->afterRendering;
  if (readback || hooked) {
    vk::imageBarrier(cmd, target.color.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  }
  if (hooked) hooks->afterRendering(cmd, target.color.get(), extent);
  if (readback) vk::copyImageToHost(cmd, target.color.get(), extent, target.readback.get());
  FACET_VK_CHECK(vkEndCommandBuffer(cmd));
}

}  // namespace facet::render
