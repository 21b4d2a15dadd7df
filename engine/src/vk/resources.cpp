#include "vk/resources.hpp"

#include <cstring>

#include "vk/check.hpp"

namespace facet::vk {

Buffer::Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage) : size_(size) {
  VkDevice device = context.device();
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer));
  buffer_ = BufferHandle(device, buffer);

  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device, buffer, &requirements);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = requirements.size;
  alloc.memoryTypeIndex = context.findMemoryType(
      requirements.memoryTypeBits,
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
      VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkAllocateMemory(device, &alloc, nullptr, &memory));
  memory_ = DeviceMemory(device, memory);
  FACET_VK_CHECK(vkBindBufferMemory(device, buffer, memory, 0));
  FACET_VK_CHECK(vkMapMemory(device, memory, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

void Buffer::write(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
  std::memcpy(static_cast<char*>(mapped_) + offset, data, bytes);
}

Image2D::Image2D(const Context& context, std::uint32_t width, std::uint32_t height, VkFormat format,
                 VkImageUsageFlags usage, VkImageAspectFlags aspect, VkSampleCountFlagBits samples,
                 std::uint32_t mipLevels)
    : format_(format), width_(width), height_(height), mipLevels_(mipLevels) {
  VkDevice device = context.device();
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = mipLevels;
  info.arrayLayers = 1;
  info.samples = samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreateImage(device, &info, nullptr, &image));
  image_ = ImageHandle(device, image);

  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(device, image, &requirements);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = requirements.size;
  alloc.memoryTypeIndex =
      context.findMemoryType(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkAllocateMemory(device, &alloc, nullptr, &memory));
  memory_ = DeviceMemory(device, memory);
  FACET_VK_CHECK(vkBindImageMemory(device, image, memory, 0));

  VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = image;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = format;
  viewInfo.subresourceRange = {aspect, 0, mipLevels, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreateImageView(device, &viewInfo, nullptr, &view));
  view_ = ImageView(device, view);
}

}  // namespace facet::vk
