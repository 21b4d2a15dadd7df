// SPDX-License-Identifier: MIT
#include "texture/surface_cache.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <future>
#include <optional>
#include <stdexcept>
#include <string>

#include "facet/errors.hpp"
#include "gpu_layout.hpp"
#include "texture/mip_chain.hpp"
#include "vk/check.hpp"

namespace facet::texture {
namespace {

VkSamplerAddressMode addressMode(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::Repeat:
      return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case TextureWrap::ClampToEdge:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case TextureWrap::MirroredRepeat:
      return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
  }
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

VkFilter filter(TextureFilter f) {
  return f == TextureFilter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
}

// The bindings of set 2 (shaders/surface.glsl), each with its colour space.
struct Slot {
  const std::optional<TextureBinding>& binding;
  bool srgb;
};
std::array<Slot, 5> slots(const SurfaceMaterial& m) {
  return {{{m.baseColor, true},
           {m.metallicRoughness, false},
           {m.normal, false},
           {m.occlusion, false},
           {m.emissive, true}}};
}

void checkImage(const TextureImage& image) {
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw InputError(image.name.empty() ? "<texture>" : image.name, "pixels",
                     std::to_string(image.width) + " x " + std::to_string(image.height) + ", " +
                         std::to_string(image.rgba.size()) + " bytes",
                     "expected width * height * 4 bytes of RGBA");
}

}  // namespace

std::uint32_t surfaceFeatures(const SurfaceMaterial& m) {
  std::uint32_t bits = gpu::kSurfaceDraw;
  if (m.baseColor) bits |= gpu::kSurfaceBaseColor;
  if (m.metallicRoughness) bits |= gpu::kSurfaceMetallicRoughness;
  if (m.normal) bits |= gpu::kSurfaceNormal;
  if (m.occlusion) bits |= gpu::kSurfaceOcclusion;
  if (m.emissive) bits |= gpu::kSurfaceEmissive;
  if (m.alphaMode == AlphaMode::Mask) bits |= gpu::kSurfaceMask;
  if (m.alphaMode == AlphaMode::Blend) bits |= gpu::kSurfaceBlend;
  return bits;
}

SurfaceCache::SurfaceCache(const vk::Context& context, VkDescriptorSetLayout layout,
                           float maxAnisotropy)
    : context_(context), layout_(layout), maxAnisotropy_(maxAnisotropy) {
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  poolInfo.queueFamilyIndex = context.queueFamily();
  VkCommandPool pool = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreateCommandPool(context.device(), &poolInfo, nullptr, &pool));
  commandPool_ = vk::CommandPool(context.device(), pool);
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreateFence(context.device(), &fenceInfo, nullptr, &fence));
  fence_ = vk::Fence(context.device(), fence);
  auto white = std::make_shared<TextureImage>();
  white->name = "<no texture>";
  white->width = 1;
  white->height = 1;
  white->rgba = {255, 255, 255, 255};
  white_ = std::move(white);
}

SurfaceCache::~SurfaceCache() {
  if (context_.device() != VK_NULL_HANDLE) vkDeviceWaitIdle(context_.device());
}

VkDescriptorSet SurfaceCache::allocate(VkDescriptorPool& poolUsed) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (pools_.empty() || attempt == 1) {
      constexpr std::uint32_t kSetsPerPool = 64;
      const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 5 * kSetsPerPool};
      VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
      info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
      info.maxSets = kSetsPerPool;
      info.poolSizeCount = 1;
      info.pPoolSizes = &size;
      VkDescriptorPool pool = VK_NULL_HANDLE;
      FACET_VK_CHECK(vkCreateDescriptorPool(context_.device(), &info, nullptr, &pool));
      pools_.emplace_back(context_.device(), pool);
    }
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pools_.back().get();
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout_;
    VkDescriptorSet set = VK_NULL_HANDLE;
    const VkResult result = vkAllocateDescriptorSets(context_.device(), &info, &set);
    if (result == VK_SUCCESS) {
      poolUsed = pools_.back().get();
      return set;
    }
    if (result != VK_ERROR_OUT_OF_POOL_MEMORY && result != VK_ERROR_FRAGMENTED_POOL)
      FACET_VK_CHECK_RESULT("vkAllocateDescriptorSets", result);
  }
  throw VulkanError("vkAllocateDescriptorSets failed on a fresh pool");
}

VkSampler SurfaceCache::sampler(const TextureSampler& s) {
  const SamplerKey key{static_cast<int>(s.wrapU),
                       static_cast<int>(s.wrapV),
                       static_cast<int>(s.magFilter),
                       static_cast<int>(s.minFilter),
                       s.mipmaps,
                       static_cast<int>(s.mipFilter)};
  if (auto found = samplers_.find(key); found != samplers_.end()) return found->second.get();
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = filter(s.magFilter);
  info.minFilter = filter(s.minFilter);
  info.addressModeU = addressMode(s.wrapU);
  info.addressModeV = addressMode(s.wrapV);
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.minLod = 0.0f;
  if (s.mipmaps) {
    info.mipmapMode = s.mipFilter == TextureFilter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST
                                                            : VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.maxLod = VK_LOD_CLAMP_NONE;
  } else {
    // glTF's NEAREST / LINEAR minification: level 0 only. maxLod 0.25 with nearest mip selection
    // keeps level 0 while still telling minification (lambda > 0) from magnification, which a
    // maxLod of 0 would not (the Vulkan spec's own advice for this case).
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.maxLod = 0.25f;
  }
  const float limit = context_.properties().limits.maxSamplerAnisotropy;
  if (context_.samplerAnisotropyEnabled() && maxAnisotropy_ > 1.0f && s.mipmaps) {
    info.anisotropyEnable = VK_TRUE;
    info.maxAnisotropy = std::min(maxAnisotropy_, limit);
  }
  VkSampler created = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreateSampler(context_.device(), &info, nullptr, &created));
  return samplers_.emplace(key, vk::Sampler(context_.device(), created)).first->second.get();
}

void SurfaceCache::uploadAll(
    const std::vector<std::pair<std::shared_ptr<const TextureImage>, bool>>& missing,
    Uploads& uploads) {
  if (missing.empty()) return;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& entry : missing) checkImage(*entry.first);
  // The mip chains are CPU work, one task per texture, while nothing else waits on them.
  std::vector<std::future<std::vector<MipLevel>>> chains;
  for (const auto& [image, srgb] : missing) {
    const TextureImage* source = image.get();
    const bool encoded = srgb;
    chains.push_back(std::async(std::launch::async,
                                [source, encoded] { return buildMipChain(*source, encoded); }));
  }

  VkDevice device = context_.device();
  VkCommandBufferAllocateInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cmdInfo.commandPool = commandPool_.get();
  cmdInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cmdInfo.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkAllocateCommandBuffers(device, &cmdInfo, &cmd));
  struct FreeCommandBuffer {
    VkDevice device;
    VkCommandPool pool;
    VkCommandBuffer cmd;
    ~FreeCommandBuffer() { vkFreeCommandBuffers(device, pool, 1, &cmd); }
  } freeLater{device, commandPool_.get(), cmd};
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  FACET_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));

  std::vector<vk::Buffer> staging;
  std::vector<std::pair<TextureKey, GpuTexture>> made;
  for (std::size_t t = 0; t < missing.size(); ++t) {
    const auto& [image, srgb] = missing[t];
    const std::vector<MipLevel> chain = chains[t].get();  // levels 1 .. n
    // Level 0 is the image's own bytes; the chain's levels follow it in the staging buffer.
    std::vector<std::pair<const std::vector<std::uint8_t>*, VkExtent3D>> levels;
    levels.push_back(
        {&image->rgba,
         {static_cast<std::uint32_t>(image->width), static_cast<std::uint32_t>(image->height), 1}});
    for (const MipLevel& level : chain)
      levels.push_back(
          {&level.rgba,
           {static_cast<std::uint32_t>(level.width), static_cast<std::uint32_t>(level.height), 1}});
    VkDeviceSize bytes = 0;
    for (const auto& level : levels) bytes += level.first->size();
    staging.emplace_back(context_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    std::vector<VkBufferImageCopy> regions;
    VkDeviceSize offset = 0;
    for (std::size_t l = 0; l < levels.size(); ++l) {
      staging.back().write(levels[l].first->data(), levels[l].first->size(), offset);
      VkBufferImageCopy region{};
      region.bufferOffset = offset;
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, static_cast<std::uint32_t>(l), 0, 1};
      region.imageExtent = levels[l].second;
      regions.push_back(region);
      offset += levels[l].first->size();
    }
    GpuTexture gpu;
    gpu.source = image;
    gpu.image = vk::Image2D(context_, static_cast<std::uint32_t>(image->width),
                            static_cast<std::uint32_t>(image->height),
                            srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM,
                            VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                            VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT,
                            static_cast<std::uint32_t>(levels.size()));
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_NONE;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    barrier.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = gpu.image.get();
    barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0,
                                static_cast<std::uint32_t>(levels.size()), 0, 1};
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dependency);
    vkCmdCopyBufferToImage(cmd, staging.back().get(), gpu.image.get(),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           static_cast<std::uint32_t>(regions.size()), regions.data());
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
    barrier.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    barrier.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    vkCmdPipelineBarrier2(cmd, &dependency);
    made.emplace_back(TextureKey{image.get(), srgb}, std::move(gpu));
  }
  FACET_VK_CHECK(vkEndCommandBuffer(cmd));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  VkFence fence = fence_.get();
  FACET_VK_CHECK(vkQueueSubmit(context_.queue(), 1, &submit, fence));
  const VkResult waited = vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX);
  FACET_VK_CHECK(vkResetFences(device, 1, &fence));
  FACET_VK_CHECK_RESULT("vkWaitForFences", waited);
  for (auto& [key, gpu] : made) textures_.insert_or_assign(key, std::move(gpu));
  uploads.textures += static_cast<int>(made.size());
  uploads.ms +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

VkDescriptorSet SurfaceCache::set(const std::shared_ptr<const SurfaceMaterial>& material,
                                  Uploads& uploads) {
  if (auto found = sets_.find(material.get());
      found != sets_.end() && !found->second.source.expired())
    return found->second.set;

  // Every texture of the material that is not on the device yet, uploaded in one submission.
  std::vector<std::pair<std::shared_ptr<const TextureImage>, bool>> missing;
  auto need = [&](const std::shared_ptr<const TextureImage>& image, bool srgb) {
    auto found = textures_.find({image.get(), srgb});
    if (found != textures_.end() && !found->second.source.expired()) return;
    for (const auto& entry : missing)
      if (entry.first == image && entry.second == srgb) return;
    missing.emplace_back(image, srgb);
  };
  need(white_, false);
  for (const Slot& slot : slots(*material))
    if (slot.binding) {
      if (!slot.binding->image)
        throw InputError("<material>", "texture", "(none)", "a texture binding has no image");
      need(slot.binding->image, slot.srgb);
    }
  uploadAll(missing, uploads);

  if (auto stale = sets_.find(material.get()); stale != sets_.end()) {
    vkFreeDescriptorSets(context_.device(), stale->second.pool, 1, &stale->second.set);
    sets_.erase(stale);
  }
  MaterialSet entry;
  entry.source = material;
  entry.set = allocate(entry.pool);
  std::array<VkDescriptorImageInfo, 5> infos{};
  std::array<VkWriteDescriptorSet, 5> writes{};
  const std::array<Slot, 5> bound = slots(*material);
  for (std::uint32_t b = 0; b < 5; ++b) {
    const Slot& slot = bound[b];
    const bool present = slot.binding.has_value();
    const GpuTexture& gpu = textures_.at(present ? TextureKey{slot.binding->image.get(), slot.srgb}
                                                 : TextureKey{white_.get(), false});
    infos[b].sampler = sampler(present ? slot.binding->sampler : TextureSampler{});
    infos[b].imageView = gpu.image.view();
    infos[b].imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[b].dstSet = entry.set;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
    writes[b].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    writes[b].pImageInfo = &infos[b];
  }
  vkUpdateDescriptorSets(context_.device(), 5, writes.data(), 0, nullptr);
  return sets_.emplace(material.get(), entry).first->second.set;
}

void SurfaceCache::sweep() {
  for (auto it = sets_.begin(); it != sets_.end();) {
    if (it->second.source.expired()) {
      vkFreeDescriptorSets(context_.device(), it->second.pool, 1, &it->second.set);
      it = sets_.erase(it);
    } else {
      ++it;
    }
  }
  for (auto it = textures_.begin(); it != textures_.end();) {
    if (it->second.source.expired() && it->first.first != white_.get())
      it = textures_.erase(it);
    else
      ++it;
  }
}

}  // namespace facet::texture
