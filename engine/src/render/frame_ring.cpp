// SPDX-License-Identifier: MIT
#include "render/frame_ring.hpp"

#include <algorithm>

#include "gpu_layout.hpp"
#include "vk/check.hpp"

namespace facet::render {

std::vector<FrameSlot> makeFrameSlots(const vk::Context& context, VkCommandPool pool,
                                      DescriptorAllocator& allocator,
                                      VkDescriptorSetLayout frameSetLayout, int count) {
  const VkDevice device = context.device();
  std::vector<FrameSlot> slots(static_cast<std::size_t>(count));
  for (FrameSlot& slot : slots) {
    VkCommandBufferAllocateInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    cmdInfo.commandPool = pool;
    cmdInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    cmdInfo.commandBufferCount = 1;
    FACET_VK_CHECK(vkAllocateCommandBuffers(device, &cmdInfo, &slot.commandBuffer));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    FACET_VK_CHECK(vkCreateFence(device, &fenceInfo, nullptr, &fence));
    slot.fence = vk::Fence(device, fence);
    slot.frameBuffer =
        vk::Buffer(context, sizeof(gpu::FrameData), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    slot.frameSet = allocator.allocate(frameSetLayout);
  }
  return slots;
}

void ensureObjectCapacity(const vk::Context& context, FrameSlot& slot, std::size_t count,
                          VkDeviceSize stride) {
  const VkDeviceSize needed = std::max<std::size_t>(count, 1) * stride;
  if (slot.objectBuffer.get() != VK_NULL_HANDLE && slot.objectBuffer.size() >= needed) return;
  slot.objectBuffer =
      vk::Buffer(context, std::max<VkDeviceSize>(needed, 2 * slot.objectBuffer.size()),
                 VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  const VkDevice device = context.device();
  writeBufferDescriptor(device, slot.frameSet.get(), 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                        slot.frameBuffer.get());
  // The object binding: a dynamic uniform buffer whose window is one
  // ObjectData.
  writeBufferDescriptor(device, slot.frameSet.get(), 1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC,
                        slot.objectBuffer.get(), sizeof(gpu::ObjectData));
}

void waitForFrame(VkDevice device, FrameSlot& slot) {
  VkFence fence = slot.fence.get();
  const VkResult waited = vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX);
  FACET_VK_CHECK(vkResetFences(device, 1, &fence));  // before a throw, for the next frame
  FrameRing<FrameSlot>::release(slot);
  FACET_VK_CHECK_RESULT("vkWaitForFences", waited);
}

}  // namespace facet::render
