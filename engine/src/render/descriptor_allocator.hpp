// SPDX-License-Identifier: MIT
// Descriptor sets with one owner each. DescriptorAllocator owns the pools (of
// uniform, dynamic uniform and storage buffer descriptors, 64 sets each,
// created as they fill up); DescriptorSet is a move-only handle that frees its
// set into the pool it came from when it is destroyed, so no caller keeps a map
// from sets to pools. Every DescriptorSet must be destroyed before the
// allocator that made it (destroying a pool frees its sets).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/handle.hpp"

namespace facet::render {

class DescriptorSet {
 public:
  DescriptorSet() = default;
  DescriptorSet(VkDevice device, VkDescriptorPool pool, VkDescriptorSet set) noexcept
      : device_(device), pool_(pool), set_(set) {}
  ~DescriptorSet() { reset(); }

  DescriptorSet(const DescriptorSet&) = delete;
  DescriptorSet& operator=(const DescriptorSet&) = delete;
  DescriptorSet(DescriptorSet&& other) noexcept
      : device_(other.device_),
        pool_(other.pool_),
        set_(std::exchange(other.set_, VK_NULL_HANDLE)) {}
  DescriptorSet& operator=(DescriptorSet&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      pool_ = other.pool_;
      set_ = std::exchange(other.set_, VK_NULL_HANDLE);
    }
    return *this;
  }

  VkDescriptorSet get() const noexcept { return set_; }
  VkDescriptorPool pool() const noexcept { return pool_; }
  explicit operator bool() const noexcept { return set_ != VK_NULL_HANDLE; }
  // Hands the set back without freeing it (it then lives until its pool is
  // destroyed).
  VkDescriptorSet release() noexcept { return std::exchange(set_, VK_NULL_HANDLE); }
  void reset() noexcept;

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

class DescriptorAllocator {
 public:
  static constexpr std::uint32_t kSetsPerPool = 64;

  explicit DescriptorAllocator(VkDevice device) : device_(device) {}
  DescriptorAllocator(const DescriptorAllocator&) = delete;
  DescriptorAllocator& operator=(const DescriptorAllocator&) = delete;

  // A set of `layout` (of buffer descriptors only) from the newest pool, or
  // from a new pool when that one is full or fragmented.
  DescriptorSet allocate(VkDescriptorSetLayout layout);
  std::size_t poolCount() const { return pools_.size(); }

 private:
  VkDevice device_;
  std::vector<vk::DescriptorPool> pools_;
};

// Points `binding` of `set` at the whole of `buffer` (range VK_WHOLE_SIZE) or
// its first `range` bytes.
void writeBufferDescriptor(VkDevice device, VkDescriptorSet set, std::uint32_t binding,
                           VkDescriptorType type, VkBuffer buffer,
                           VkDeviceSize range = VK_WHOLE_SIZE);

}  // namespace facet::render
