// The CPU mirror of the buffers declared in shaders/lighting.glsl and shaders/facet.vert.
// Any change here must be made there too; the static_asserts catch size drift.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "facet/scene.hpp"

namespace facet::gpu {

struct MaterialData {
  glm::vec4 ambient;
  glm::vec4 diffuse;
  glm::vec4 specular;
  glm::vec4 emission;
  glm::vec4 params;  // x: shininess
};
static_assert(sizeof(MaterialData) == 80);

struct LightData {
  glm::vec4 position;  // eye space
  glm::vec4 ambient;
  glm::vec4 diffuse;
  glm::vec4 specular;
  glm::vec4 attenuation;
  glm::vec4 spot;        // xyz direction (eye space), w cos(cutoff)
  glm::vec4 spotParams;  // x exponent; glTF falloff: y cos(inner), z range
};
static_assert(sizeof(LightData) == 112);

struct FrameData {  // std140 uniform block
  glm::mat4 projection;
  glm::vec4 globalAmbient;
  LightData lights[kMaxLights];
};
static_assert(sizeof(FrameData) == 64 + 16 + 112 * kMaxLights);

// The Phong fragment stage's flat inputs (fragment_packing.hpp); MAX_PACKED_SLOTS in GLSL.
constexpr std::uint32_t kMaxPackedSlots = 30;

struct ObjectData {  // std140 dynamic uniform buffer, one aligned slot per object
  glm::mat4 modelView;
  glm::mat4 normalMatrix;
  MaterialData front;
  MaterialData back;
  glm::vec4 packed[kMaxPackedSlots];  // filled for Phong draws whose layout fits
};
static_assert(sizeof(ObjectData) == 128 + 160 + 16 * kMaxPackedSlots);

struct Vertex {
  glm::vec4 position;
  glm::vec4 normal;
};
static_assert(sizeof(Vertex) == 32);

}  // namespace facet::gpu
