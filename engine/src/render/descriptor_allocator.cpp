// SPDX-License-Identifier: MIT
#include "render/descriptor_allocator.hpp"

#include "facet/errors.hpp"
#include "vk/check.hpp"

namespace facet::render {

void DescriptorSet::reset() noexcept {
  if (set_ != VK_NULL_HANDLE) vkFreeDescriptorSets(device_, pool_, 1, &set_);
  set_ = VK_NULL_HANDLE;
}

DescriptorSet DescriptorAllocator::allocate(VkDescriptorSetLayout layout) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (pools_.empty() || attempt == 1) {
      const VkDescriptorPoolSize sizes[] = {
          {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kSetsPerPool},
          {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, kSetsPerPool},
          {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * kSetsPerPool}};
      VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
      info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
      info.maxSets = kSetsPerPool;
      info.poolSizeCount = 3;
      info.pPoolSizes = sizes;
      VkDescriptorPool pool = VK_NULL_HANDLE;
      FACET_VK_CHECK(vkCreateDescriptorPool(device_, &info, nullptr, &pool));
      pools_.emplace_back(device_, pool);
    }
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pools_.back().get();
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    const VkResult result = vkAllocateDescriptorSets(device_, &info, &set);
    if (result == VK_SUCCESS) return DescriptorSet(device_, info.descriptorPool, set);
    if (result != VK_ERROR_OUT_OF_POOL_MEMORY && result != VK_ERROR_FRAGMENTED_POOL)
      FACET_VK_CHECK_RESULT("vkAllocateDescriptorSets", result);
  }
  throw VulkanError("vkAllocateDescriptorSets failed on a fresh pool");
}

void writeBufferDescriptor(VkDevice device, VkDescriptorSet set, std::uint32_t binding,
                           VkDescriptorType type, VkBuffer buffer, VkDeviceSize range) {
  VkDescriptorBufferInfo info{buffer, 0, range};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pBufferInfo = &info;
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

}  // namespace facet::render
