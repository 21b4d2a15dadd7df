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
// 28: with eyePosition and eyeNormal (locations 0, 1) the vertex stage then writes 30 locations,
// 120 components, and gl_Position and gl_PointSize 5 more: within the 128 output components of
// maxVertexOutputComponents on lavapipe (and most GPUs). 30 slots exceeded it by 5, which the
// validation layer reports (VUID-RuntimeSpirv-Location-06272).
constexpr std::uint32_t kMaxPackedSlots = 28;

struct ObjectData {  // std140 dynamic uniform buffer, one aligned slot per object
  glm::mat4 modelView;
  glm::mat4 normalMatrix;
  MaterialData front;
  MaterialData back;
  glm::vec4 packed[kMaxPackedSlots];  // filled for Phong draws whose layout fits
  // Textured surfaces (shaders/surface.glsl): 0 baseColorFactor; 1 emissive rgb, alphaCutoff;
  // 2 metallic, roughness, normal scale, occlusion strength.
  glm::vec4 surface[3];
  // Per texture k: rows 2k, 2k + 1 of its transform; row 2k's w is its TEXCOORD set.
  glm::vec4 uvTransform[10];
};
static_assert(sizeof(ObjectData) == 128 + 160 + 16 * kMaxPackedSlots + 16 * 13);

// The surface interface's packed arrays stop here (shaders/CMakeLists.txt).
constexpr std::uint32_t kMaxSurfacePackedSlots = 16;

// SURFACE_FEATURES (specialization constant 9), as surface.glsl defines its bits.
constexpr std::uint32_t kSurfaceBaseColor = 1u;
constexpr std::uint32_t kSurfaceMetallicRoughness = 2u;
constexpr std::uint32_t kSurfaceNormal = 4u;
constexpr std::uint32_t kSurfaceOcclusion = 8u;
constexpr std::uint32_t kSurfaceEmissive = 16u;
constexpr std::uint32_t kSurfaceMask = 32u;
constexpr std::uint32_t kSurfaceBlend = 64u;
// Not read by the shaders: marks a surface draw (the surface modules) whatever its textures.
constexpr std::uint32_t kSurfaceDraw = 1u << 31;

// The second vertex stream of surface draws (locations 2-4 of facet.vert).
struct SurfaceVertex {
  glm::vec4 texcoords;  // TEXCOORD_0 xy, TEXCOORD_1 zw
  glm::vec4 color;      // COLOR_0, 1 where absent
  glm::vec4 tangent;    // xyz, w handedness; 0 where absent
};
static_assert(sizeof(SurfaceVertex) == 48);

struct Vertex {
  glm::vec4 position;
  glm::vec4 normal;
};
static_assert(sizeof(Vertex) == 32);

}  // namespace facet::gpu
