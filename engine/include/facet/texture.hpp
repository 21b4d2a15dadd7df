// SPDX-License-Identifier: MIT
// Surface detail of glTF materials: decoded texture images, how they are sampled, and the
// metallic-roughness material that is evaluated per fragment (docs/SHADING_MODEL.md, "Textured
// surfaces"; docs/GLTF.md). The lecture's scenes never use any of it: their Material has no
// SurfaceMaterial and keeps its exact equation.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace facet {

// A decoded image, 8 bits a channel, RGBA. Row 0 is the image's top row, which is where glTF's
// v = 0 lies, so texture coordinates need no flip. The bytes are the file's values: whether they
// are sRGB-encoded colour or linear data is a property of the use (TextureBinding), not of the
// image, and one image may serve both.
struct TextureImage {
  std::string name;  // for messages, e.g. "images[2] (\"Duck.png\")"
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4
};

enum class TextureWrap { Repeat, ClampToEdge, MirroredRepeat };
enum class TextureFilter { Nearest, Linear };

// glTF's sampler. Mip levels are generated for every texture (a 2x2 box filter down to 1x1);
// `mipmaps` false means the minification filter reads level 0 only (glTF's NEAREST / LINEAR
// minFilter), true that it selects levels by the screen-space footprint, with `mipFilter`
// between two levels (the *_MIPMAP_* filters; glTF's default when minFilter is absent is
// LINEAR_MIPMAP_LINEAR).
struct TextureSampler {
  TextureWrap wrapU = TextureWrap::Repeat;
  TextureWrap wrapV = TextureWrap::Repeat;
  TextureFilter magFilter = TextureFilter::Linear;
  TextureFilter minFilter = TextureFilter::Linear;
  bool mipmaps = true;
  TextureFilter mipFilter = TextureFilter::Linear;
};

// KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * (u, v, 1), R's rows (cos, sin)
// and (-sin, cos): counter-clockwise in glTF's v-down UV space, radians (texture.cpp says why).
struct TextureTransform {
  glm::vec2 offset{0.0f, 0.0f};
  float rotation = 0.0f;
  glm::vec2 scale{1.0f, 1.0f};

  bool identity() const {
    return offset == glm::vec2(0.0f) && rotation == 0.0f && scale == glm::vec2(1.0f);
  }
  // The two rows of the affine map: u' = dot(row0, (u, v, 1)), v' = dot(row1, (u, v, 1)).
  void rows(glm::vec3& row0, glm::vec3& row1) const;
};

struct TextureBinding {
  std::shared_ptr<const TextureImage> image;  // never null in a valid binding
  TextureSampler sampler;
  int texCoord = 0;  // which TEXCOORD_n set: 0 or 1
  TextureTransform transform;
};

enum class AlphaMode { Opaque, Mask, Blend };

// glTF's metallic-roughness material, evaluated per fragment from its factors, its textures and
// the mesh's vertex colours (docs/SHADING_MODEL.md, "Textured surfaces"). The Material that
// carries it keeps, in its lecture fields, the values the factors alone give (k_d, k_a, k_s,
// k_e, shininess), which is what a method that cannot evaluate a texture per vertex starts from.
struct SurfaceMaterial {
  glm::vec4 baseColorFactor{1.0f};
  float metallicFactor = 1.0f;
  float roughnessFactor = 1.0f;
  glm::vec3 emissiveFactor{0.0f};  // times KHR_materials_emissive_strength
  float normalScale = 1.0f;        // normalTexture.scale
  float occlusionStrength = 1.0f;  // occlusionTexture.strength
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;  // Mask: a fragment with alpha below it is discarded

  std::optional<TextureBinding> baseColor;          // sRGB; rgba
  std::optional<TextureBinding> metallicRoughness;  // linear; g roughness, b metallic
  std::optional<TextureBinding> normal;             // linear; tangent-space xyz = 2 rgb - 1
  std::optional<TextureBinding> occlusion;          // linear; r
  std::optional<TextureBinding> emissive;           // sRGB; rgb

  bool textured() const {
    return baseColor || metallicRoughness || normal || occlusion || emissive;
  }
};

}  // namespace facet
