// SPDX-License-Identifier: MIT
// The device side of textured surfaces: each TextureImage uploaded once per colour space (sRGB
// for base colour and emissive, linear for data) with its CPU-built mip chain, one sampler per
// distinct glTF sampler, and one descriptor set (set 2 of the pipeline layout) per
// SurfaceMaterial. Entries live while their material or image does; the renderer keeps the
// materials of a frame in flight alive until the frame is collected, then sweeps.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "facet/texture.hpp"
#include "vk/context.hpp"
#include "vk/handle.hpp"
#include "vk/resources.hpp"

namespace facet::texture {

// SURFACE_FEATURES of a material (gpu_layout.hpp's bits), kSurfaceDraw included.
std::uint32_t surfaceFeatures(const SurfaceMaterial& material);

class SurfaceCache {
 public:
  SurfaceCache(const vk::Context& context, VkDescriptorSetLayout layout, float maxAnisotropy);
  ~SurfaceCache();
  SurfaceCache(const SurfaceCache&) = delete;
  SurfaceCache& operator=(const SurfaceCache&) = delete;

  struct Uploads {
    int textures = 0;  // textures uploaded by this call
    double ms = 0.0;   // mip chains and uploads, wall clock
  };
  // The descriptor set of `material`, uploading (and waiting for) what is not on the device yet.
  // Must not be called while a command buffer that uses the cache's queue is being recorded by
  // another thread (the renderer is single-threaded).
  VkDescriptorSet set(const std::shared_ptr<const SurfaceMaterial>& material, Uploads& uploads);
  // Frees the sets of materials and the textures of images nobody holds any more.
  void sweep();

 private:
  struct GpuTexture {
    std::weak_ptr<const TextureImage> source;
    vk::Image2D image;
  };
  struct MaterialSet {
    std::weak_ptr<const SurfaceMaterial> source;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
  };
  using TextureKey = std::pair<const TextureImage*, bool>;  // image, sRGB
  using SamplerKey = std::tuple<int, int, int, int, bool, int>;

  const GpuTexture& texture(const std::shared_ptr<const TextureImage>& image, bool srgb,
                            Uploads& uploads);
  void uploadAll(const std::vector<std::pair<std::shared_ptr<const TextureImage>, bool>>& missing,
                 Uploads& uploads);
  VkSampler sampler(const TextureSampler& sampler);
  VkDescriptorSet allocate(VkDescriptorPool& pool);

  const vk::Context& context_;
  VkDescriptorSetLayout layout_;
  float maxAnisotropy_;
  vk::CommandPool commandPool_;
  vk::Fence fence_;
  std::vector<vk::DescriptorPool> pools_;
  std::map<TextureKey, GpuTexture> textures_;
  std::map<SamplerKey, vk::Sampler> samplers_;
  std::unordered_map<const SurfaceMaterial*, MaterialSet> sets_;
  std::shared_ptr<const TextureImage> white_;  // bound where a material has no such texture
};

}  // namespace facet::texture
