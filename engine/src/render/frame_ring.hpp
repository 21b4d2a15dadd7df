// SPDX-License-Identifier: MIT
// Frames in flight. FrameRing is the bookkeeping alone (which slot is free,
// which frame a slot holds; frame ids count up from 1 and are never reused, 0
// marks a free slot), a template so a unit test can run it without a device.
// FrameSlot is what one frame in flight owns on the device: while its fence is
// unsignalled nothing in it may change.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "facet/renderer.hpp"
#include "facet/texture.hpp"
#include "render/descriptor_allocator.hpp"
#include "render/render_target.hpp"
#include "vk/context.hpp"
#include "vk/handle.hpp"
#include "vk/resources.hpp"

namespace facet::render {

// `Slot` has a member `std::uint64_t id`, 0 when the slot is free.
template <typename Slot>
class FrameRing {
 public:
  FrameRing() = default;
  explicit FrameRing(std::vector<Slot> slots) : slots_(std::move(slots)) {}

  std::size_t size() const { return slots_.size(); }
  bool hasFree() const {
    for (const Slot& slot : slots_)
      if (slot.id == 0) return true;
    return false;
  }
  // The first free slot; throws std::logic_error when every slot holds an
  // uncollected frame.
  Slot& acquire() {
    for (Slot& slot : slots_)
      if (slot.id == 0) return slot;
    throw std::logic_error("all " + std::to_string(slots_.size()) +
                           " frames in flight are uncollected; collect one first");
  }
  // Marks `slot` as holding a new frame and returns the frame's id.
  std::uint64_t occupy(Slot& slot) {
    slot.id = ++lastId_;
    return slot.id;
  }
  // The slot holding frame `id`; throws std::logic_error for a frame never
  // submitted or already collected.
  Slot& slotOf(std::uint64_t id) {
    for (Slot& slot : slots_)
      if (slot.id == id && id != 0) return slot;
    throw std::logic_error("frame " + std::to_string(id) + " was never submitted or is collected");
  }
  static void release(Slot& slot) { slot.id = 0; }

  auto begin() { return slots_.begin(); }
  auto end() { return slots_.end(); }

 private:
  std::vector<Slot> slots_;
  std::uint64_t lastId_ = 0;
};

struct FrameSlot {
  VkCommandBuffer commandBuffer = VK_NULL_HANDLE;  // freed with the pool
  vk::Fence fence;
  vk::Buffer frameBuffer;   // gpu::FrameData
  vk::Buffer objectBuffer;  // one gpu::ObjectData slot of the object stride per
                            // scene object
  DescriptorSet frameSet;   // set 0: frameBuffer, and objectBuffer as a dynamic
                            // uniform buffer
  RenderTarget target;
  // Keeps every mesh the frame draws alive (and its GPU copy out of the sweep)
  // until it is done.
  std::vector<std::shared_ptr<const Mesh>> meshesInUse;
  // ... and every surface material (with its textures) it samples.
  std::vector<std::shared_ptr<const SurfaceMaterial>> surfacesInUse;
  FrameStats stats;
  std::chrono::steady_clock::time_point submittedAt;
  std::uint64_t id = 0;  // the frame it holds; 0 when free
  bool readback = false;
};

// `count` slots, each with a command buffer from `pool`, an unsignalled fence,
// its frame uniform buffer and its set of `frameSetLayout`.
std::vector<FrameSlot> makeFrameSlots(const vk::Context& context, VkCommandPool pool,
                                      DescriptorAllocator& allocator,
                                      VkDescriptorSetLayout frameSetLayout, int count);

// Grows the slot's object buffer to hold `count` objects of `stride` bytes
// (keeping at least twice its old size) and points the slot's set at it.
void ensureObjectCapacity(const vk::Context& context, FrameSlot& slot, std::size_t count,
                          VkDeviceSize stride);

// Waits for the slot's fence, resets it for the next frame and frees the slot
// (even when the wait failed, which then throws VulkanError).
void waitForFrame(VkDevice device, FrameSlot& slot);

}  // namespace facet::render
