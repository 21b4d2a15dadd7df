// Texture sampling as docs/SHADING_MODEL.md ("Textured surfaces") writes Vulkan's rules out, in
// double precision and with the oracle's own arithmetic: KHR_texture_transform, wrap modes,
// nearest and bilinear filtering, sRGB decoding per texel before filtering, the mip chain
// (2 x 2 means in linear values, rounded to 8 bits per level) and the level of detail from the
// screen-space derivatives of the texture coordinates. Nothing here calls the engine's texture
// code; it reads facet::TextureImage / TextureSampler / TextureBinding as plain data.
//
// Limits: the GPU filters in float with a few bits of sub-texel precision and takes its
// derivatives from 2 x 2 quads; the oracle filters exactly and takes the derivatives
// analytically (oracle/README.md says where the two may part).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "facet/texture.hpp"

namespace facet::oracle {

// uv' = T(offset) R(rotation) S(scale) (u, v, 1), recomputed here in double from the three
// parameters; R's rows are (cos, -sin) and (sin, cos), the extension's GLSL listing.
glm::dvec2 transformTexCoord(const facet::TextureTransform& transform, const glm::dvec2& uv);
// The linear part of that map (R S) applied to a derivative d(uv)/dx or d(uv)/dy.
glm::dvec2 transformTexCoordDerivative(const facet::TextureTransform& transform,
                                       const glm::dvec2& duv);

// The texel index a wrap mode gives for index i of a level `size` texels wide:
// repeat i mod size; clamp to [0, size - 1]; mirrored repeat j = i mod 2 size,
// j < size ? j : 2 size - 1 - j.
int wrapTexelIndex(facet::TextureWrap wrap, int i, int size);

// One level of the chain: the stored 8-bit texels and the values a sampler reads from them
// (byte / 255, with the colour channels sRGB-decoded when the chain is sRGB; alpha is linear).
struct MipLevel {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba8;  // width * height * 4, row 0 at the top
  std::vector<glm::dvec4> texels;   // width * height, as read by the filter

  const glm::dvec4& texel(int x, int y) const {
    return texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)];
  }
};

struct MipChain {
  bool srgb = false;
  std::vector<MipLevel> levels;  // level 0 is the image itself; the last is 1 x 1
};

// The full chain of `image` read as sRGB colour (`srgb`) or as linear data: level l + 1 has
// max(1, floor(W / 2)) x max(1, floor(H / 2)) texels, each the mean of texels (2x, 2y) ..
// (2x + 1, 2y + 1) of level l (indices clamped to level l), averaged in linear values and
// stored rounded to 8 bits, half up (sRGB-encoded again for a colour chain; data channels and
// alpha are means of bytes, rounded exactly in integers). An image whose bytes do not match its
// size (never a valid binding) gives one 1 x 1 level of opaque black rather than a read out of
// bounds.
MipChain buildMipChain(const facet::TextureImage& image, bool srgb);

// The chain of `image` for this use, built once per image and sRGB flag and shared afterwards
// (thread-safe). The cache is keyed on the image's ownership (a std::weak_ptr, so a freed image
// and a new one at the same address never share an entry) and drops entries of freed images.
std::shared_ptr<const MipChain> cachedMipChain(
    const std::shared_ptr<const facet::TextureImage>& image, bool srgb);

// lambda = log2(rho), rho = max(|d(uW, vH)/dx|, |d(uW, vH)/dy|) for a level-0 size W x H
// (-infinity for zero derivatives).
double levelOfDetail(const glm::dvec2& dUVdx, const glm::dvec2& dUVdy, int width, int height);

// One level filtered at uv with `filter` and the sampler's wrap modes: nearest reads texel
// floor(u W); linear blends the four texels around (u W - 1/2, v H - 1/2) by their fractions.
glm::dvec4 filterLevel(const MipLevel& level, const facet::TextureSampler& sampler,
                       facet::TextureFilter filter, const glm::dvec2& uv);

// The value the sampler returns at (already transformed) uv with derivatives dUVdx / dUVdy:
// lambda <= 0 the magnification filter on level 0; above, the minification filter on level
// lambda (blending the two nearest levels for a linear mip filter, level ceil(lambda + 1/2) - 1
// for a nearest one, level 0 without mipmaps), clamped to the last level.
glm::dvec4 sampleChain(const MipChain& chain, const facet::TextureSampler& sampler,
                       const glm::dvec2& uv, const glm::dvec2& dUVdx, const glm::dvec2& dUVdy);

// A texture binding sampled at texture coordinate `uv` of its set (before the binding's
// transform) with that set's screen-space derivatives; linear RGBA. `srgb` true for colour
// textures (base colour, emissive), false for data (metallic-roughness, normal, occlusion).
glm::dvec4 sampleTexture(const facet::TextureBinding& binding, const glm::dvec2& uv,
                         const glm::dvec2& dUVdx, const glm::dvec2& dUVdy, bool srgb);

}  // namespace facet::oracle
