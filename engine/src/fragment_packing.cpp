#include "fragment_packing.hpp"

#include <array>

namespace facet::gpu {
namespace {

constexpr std::uint32_t kSpot = 2;

struct Light {
  std::uint32_t kind;
  bool attenuated;
  bool gltf;
  bool plain() const { return kind != kSpot && !attenuated && !gltf; }
  std::uint32_t geometrySlots() const {
    return 1u + (kind == kSpot ? 1u : 0u) + ((attenuated || gltf) ? 1u : 0u);
  }
  std::uint32_t materialSlots(bool specular) const {
    return 1u + (specular ? 1u : 0u) + (plain() ? 0u : 1u);
  }
};

Light lightOf(const PackingShape& shape, std::uint32_t i) {
  return {(shape.lightKinds >> (2u * i)) & 3u, ((shape.lightAttenuated >> i) & 1u) != 0u,
          ((shape.lightGltfFalloff >> i) & 1u) != 0u};
}

glm::vec4 rgb(const glm::vec4& a, const glm::vec4& b, float w = 0.0f) {
  return glm::vec4(glm::vec3(a) * glm::vec3(b), w);
}

}  // namespace

std::uint32_t packedSlotCount(const PackingShape& shape) {
  const std::uint32_t sides = shape.twoSided ? 2u : 1u;
  std::uint32_t count = sides;
  for (std::uint32_t i = 0; i < shape.lightCount; ++i) {
    const Light light = lightOf(shape, i);
    count += light.geometrySlots() + sides * light.materialSlots(shape.specular);
  }
  return count;
}

std::uint32_t packedInterfaceSize(std::uint32_t count) {
  // The sizes shaders/CMakeLists.txt compiles (FACET_PACKED_SLOT_SIZES).
  for (std::uint32_t size : {4u, 8u, 16u, kMaxPackedSlots})
    if (count <= size) return size;
  return 0;
}

void packFragmentData(const PackingShape& shape, const FrameData& frame, ObjectData& object) {
  const std::uint32_t sides = shape.twoSided ? 2u : 1u;
  const std::array<const MaterialData*, 2> materials = {&object.front, &object.back};
  glm::vec4* slot = object.packed;
  // The constant term, summed in the order of lighting.glsl's constantTerm().
  for (std::uint32_t side = 0; side < sides; ++side) {
    const MaterialData& m = *materials[side];
    glm::vec3 c = glm::vec3(m.emission) + glm::vec3(m.ambient) * glm::vec3(frame.globalAmbient);
    for (std::uint32_t i = 0; i < shape.lightCount; ++i)
      if (lightOf(shape, i).plain()) c += glm::vec3(m.ambient) * glm::vec3(frame.lights[i].ambient);
    *slot++ = glm::vec4(c, m.diffuse.a);
  }
  for (std::uint32_t i = 0; i < shape.lightCount; ++i) {
    const Light light = lightOf(shape, i);
    const LightData& l = frame.lights[i];
    *slot++ = glm::vec4(glm::vec3(l.position), l.spot.w);
    if (light.kind == kSpot)
      *slot++ = glm::vec4(glm::vec3(l.spot), light.gltf ? l.spotParams.y : l.spotParams.x);
    if (light.attenuated || light.gltf)
      *slot++ = glm::vec4(glm::vec3(l.attenuation), l.spotParams.z);
    for (std::uint32_t side = 0; side < sides; ++side) {
      const MaterialData& m = *materials[side];
      *slot++ = rgb(m.diffuse, l.diffuse, m.params.x);
      if (shape.specular) *slot++ = rgb(m.specular, l.specular);
      if (!light.plain()) *slot++ = rgb(m.ambient, l.ambient);
    }
  }
}

}  // namespace facet::gpu
