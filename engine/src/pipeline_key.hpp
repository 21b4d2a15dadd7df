// Everything that makes one pipeline differ from another: the specialization constants of the
// shader pair and the fixed-function state. Plain data of 4-byte fields, hashed and compared
// bytewise, so it must have no padding (checked below). The key also writes its own
// specialization data, with the constant IDs of shaders/spec_constants.h, which the shaders
// include too.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include <vulkan/vulkan.h>

#include "facet/scene.hpp"
#include "gpu_layout.hpp"
#include "spec_constants.h"

namespace facet {

namespace pipeline {

enum class Sides : std::uint32_t {
  One,  // back faces are lit as front faces (with N as given)
  Two,  // back faces use -N and the back material
};
enum class Specular : std::uint32_t {
  Off,  // no material of the draw has k_s: the specular path is compiled out
  On,
};
enum class Blend : std::uint32_t {
  Opaque,       // depth writes on, no blending
  Translucent,  // source-alpha blending, depth writes off
};
enum class FlatAssembly : std::uint32_t {
  VertexPulling,  // the vertex shader pulls its triangle (flat), or a method that needs neither
  GeometryStage,  // flat.geom assembles the triangle (adds the geometry stage)
};
enum class Samples : std::uint32_t {
  One = VK_SAMPLE_COUNT_1_BIT,
  Four = VK_SAMPLE_COUNT_4_BIT,
};

}  // namespace pipeline

// The specialization data of one key: a map entry per constant of shaders/spec_constants.h and
// the values they point at. info() points into this object: keep it alive while it is used.
struct SpecializationData {
  std::array<VkSpecializationMapEntry, FACET_SC_COUNT> entries{};
  std::array<std::uint32_t, FACET_SC_COUNT> values{};

  VkSpecializationInfo info() const {
    return {static_cast<std::uint32_t>(entries.size()), entries.data(), sizeof(values),
            values.data()};
  }
};

struct PipelineKey {
  ShadingMethod method = ShadingMethod::Phong;
  std::uint32_t lightCount = 0;
  std::uint32_t lightKinds = 0;  // 2 bits per light (0 directional, 1 point, 2 spot)
  pipeline::Sides sides = pipeline::Sides::One;
  pipeline::Specular specular = pipeline::Specular::On;
  CullMode cullMode = CullMode::None;
  pipeline::Blend blend = pipeline::Blend::Opaque;
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;
  pipeline::FlatAssembly flatAssembly = pipeline::FlatAssembly::VertexPulling;
  std::uint32_t lightAttenuated = 0;   // bit i when light i attenuates
  std::uint32_t lightGltfFalloff = 0;  // bit i when light i uses glTF's falloff
  // Phong: the size of the flat-input array carrying the fragment stage's data (0: the fragment
  // stage reads the uniform blocks). Picks the shader modules, not a constant.
  std::uint32_t packedSlots = 0;
  GouraudClamp gouraudClamp = GouraudClamp::Fragment;  // Vertex for Gouraud draws only
  pipeline::Samples samples = pipeline::Samples::One;  // of the colour and depth targets
  // SURFACE_FEATURES (gpu_layout.hpp), with gpu::kSurfaceDraw picking the surface modules; 0
  // for lecture materials.
  std::uint32_t surface = 0;

  bool twoSided() const { return sides == pipeline::Sides::Two; }
  bool inGeometryStage() const { return flatAssembly == pipeline::FlatAssembly::GeometryStage; }
  bool translucent() const { return blend == pipeline::Blend::Translucent; }
  bool surfaceDraw() const { return surface != 0; }

  // The values of the specialization constants, by their IDs.
  SpecializationData specialization() const {
    SpecializationData data;
    const auto set = [&data](std::uint32_t id, std::uint32_t value) {
      data.entries[id] = {id, id * static_cast<std::uint32_t>(sizeof(std::uint32_t)),
                          sizeof(std::uint32_t)};
      data.values[id] = value;
    };
    set(FACET_SC_METHOD, static_cast<std::uint32_t>(method));
    set(FACET_SC_LIGHT_COUNT, lightCount);
    set(FACET_SC_LIGHT_KINDS, lightKinds);
    set(FACET_SC_TWO_SIDED, twoSided() ? VK_TRUE : VK_FALSE);
    set(FACET_SC_SPECULAR, specular == pipeline::Specular::On ? VK_TRUE : VK_FALSE);
    set(FACET_SC_FLAT_IN_GEOMETRY_STAGE, inGeometryStage() ? VK_TRUE : VK_FALSE);
    set(FACET_SC_LIGHT_ATTENUATED, lightAttenuated);
    set(FACET_SC_LIGHT_GLTF_FALLOFF, lightGltfFalloff);
    set(FACET_SC_GOURAUD_CLAMP_VERTEX, gouraudClamp == GouraudClamp::Vertex ? VK_TRUE : VK_FALSE);
    set(FACET_SC_SURFACE_FEATURES, surface & ~gpu::kSurfaceDraw);
    return data;
  }

  bool operator==(const PipelineKey& other) const {
    return std::memcmp(this, &other, sizeof(PipelineKey)) == 0;
  }
};
// Bytewise equality and hashing are only sound without padding bytes.
static_assert(std::has_unique_object_representations_v<PipelineKey>, "PipelineKey must not pad");
static_assert(sizeof(PipelineKey) == 15 * sizeof(std::uint32_t));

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
