// Buffers and images with their own memory. Facet allocates few, long-lived resources (one per
// mesh, per render target, per frame), so each gets a dedicated allocation.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "vk/context.hpp"
#include "vk/handle.hpp"

namespace facet::vk {

// A buffer in host-visible, coherent memory (device-local too where the device offers it),
// persistently mapped.
class Buffer {
 public:
  Buffer() = default;
  Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage);

  VkBuffer get() const { return buffer_.get(); }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }
  void write(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);

 private:
  DeviceMemory memory_;  // destroyed after the buffer (members die in reverse order)
  BufferHandle buffer_;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

// A 2D colour or depth attachment, or a sampled texture with its mip levels, in device-local
// memory, with one view over every level.
class Image2D {
 public:
  Image2D() = default;
  Image2D(const Context& context, std::uint32_t width, std::uint32_t height, VkFormat format,
          VkImageUsageFlags usage, VkImageAspectFlags aspect,
          VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT, std::uint32_t mipLevels = 1);

  VkImage get() const { return image_.get(); }
  VkImageView view() const { return view_.get(); }
  VkFormat format() const { return format_; }
  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  std::uint32_t mipLevels() const { return mipLevels_; }

 private:
  DeviceMemory memory_;  // destroyed after the image and view (members die in reverse order)
  ImageHandle image_;
  ImageView view_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  std::uint32_t mipLevels_ = 1;
};

}  // namespace facet::vk
