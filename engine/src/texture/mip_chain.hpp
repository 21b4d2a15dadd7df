// SPDX-License-Identifier: MIT
// The mip chain of a texture, built on the CPU by the rule docs/SHADING_MODEL.md states
// ("Textured surfaces", Sampling), so that every device samples the same levels and the CPU
// reference can build them again by its own code.
#pragma once

#include <cstdint>
#include <vector>

#include "facet/texture.hpp"

namespace facet::texture {

struct MipLevel {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

// Levels 1 .. n of the chain (level 0 is the image itself, not copied): level l + 1 (sizes
// max(1, floor(size / 2))) is the mean of the 2 x 2 texels (2x, 2y) .. (2x + 1, 2y + 1) of level
// l, indices clamped to level l, down to 1 x 1. Empty for a 1 x 1 image.
// `srgb`: the colour channels are averaged as linear values (decoded, averaged, encoded, rounded)
// and alpha as stored; otherwise every channel is averaged as stored, rounded to nearest.
std::vector<MipLevel> buildMipChain(const TextureImage& image, bool srgb);

// sRGB transfer functions on [0, 1] (IEC 61966-2-1), in double precision.
double srgbToLinear(double encoded);
double linearToSrgb(double linear);

}  // namespace facet::texture
