// Everything that makes one pipeline differ from another: the specialization constants of the
// shader pair and the fixed-function state. Plain data, hashed bytewise, so it has no padding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>

#include <vulkan/vulkan.h>

namespace facet {

struct PipelineKey {
  std::uint32_t method = 2;       // spec constant 0: ShadingMethod
  std::uint32_t lightCount = 0;   // spec constant 1
  std::uint32_t lightKinds = 0;   // spec constant 2: 2 bits per light (0 dir, 1 point, 2 spot)
  std::uint32_t twoSided = 0;     // spec constant 3
  std::uint32_t specular = 1;     // spec constant 4
  std::uint32_t cullMode = 0;     // VkCullModeFlags
  std::uint32_t blend = 0;        // translucent: blending on, depth write off
  std::uint32_t colorFormat = 0;  // VkFormat
  std::uint32_t flatInGeometryStage = 0;  // spec constant 5; adds flat.geom to the pipeline
  std::uint32_t lightAttenuated = 0;      // spec constant 6: bit i when light i attenuates
  std::uint32_t lightGltfFalloff = 0;     // spec constant 7: bit i when light i uses glTF's falloff
  // Phong: the size of the flat-input array carrying the fragment stage's data (0: the fragment
  // stage reads the uniform blocks). Picks the shader modules, not a constant.
  std::uint32_t packedSlots = 0;
  std::uint32_t gouraudClampVertex = 0;  // spec constant 8: GouraudClamp::Vertex (Gouraud only)
  std::uint32_t samples = 1;             // VkSampleCountFlagBits of the colour and depth targets
  // spec constant 9: SURFACE_FEATURES (gpu_layout.hpp), with kSurfaceDraw picking the surface
  // modules; 0 for lecture materials.
  std::uint32_t surface = 0;

  bool operator==(const PipelineKey& other) const {
    return std::memcmp(this, &other, sizeof(PipelineKey)) == 0;
  }
};
static_assert(sizeof(PipelineKey) == 15 * sizeof(std::uint32_t), "PipelineKey must not pad");

struct PipelineKeyHash {
  std::size_t operator()(const PipelineKey& key) const noexcept {
    // FNV-1a over the bytes: the key is small and padding-free.
    const auto* bytes = reinterpret_cast<const unsigned char*>(&key);
    std::size_t hash = 1469598103934665603ull;
    for (std::size_t i = 0; i < sizeof(PipelineKey); ++i)
      hash = (hash ^ bytes[i]) * 1099511628211ull;
    return hash;
  }
};

}  // namespace facet
