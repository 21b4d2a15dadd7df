// How a linear shading value becomes the bytes a GPU stores, and back: the oracle's model of the
// colour attachment. Kept apart from the rasterizer because the tests use it on its own (to
// compare a float value with a stored byte, or to build an expected pixel by hand).
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "facet/image.hpp"

namespace facet::oracle {

// The sRGB transfer function (IEC 61966-2-1), on [0, 1]; inputs outside are clamped first.
double srgbEncode(double linear);
double srgbDecode(double encoded);

// UNORM8 conversion as Vulkan specifies it: clamp to [0, 1], then round(c * 255) to nearest.
std::uint8_t quantiseUnorm8(double value);

// One RGBA pixel as stored in an 8-bit target of `format` (Rgba8 or Rgba8Srgb): for Rgba8Srgb
// the colour channels are sRGB-encoded and alpha is stored linearly, as VK_FORMAT_R8G8B8A8_SRGB
// does. Rgba32F is not an 8-bit format; asking for it is a programming error (asserted).
std::array<std::uint8_t, 4> quantise(const glm::dvec4& linear, facet::OutputFormat format);

// The linear value a GPU reads back from a stored 8-bit pixel (the blend unit's destination):
// byte / 255, sRGB-decoded for Rgba8Srgb colour channels.
glm::dvec4 dequantise(const std::array<std::uint8_t, 4>& stored, facet::OutputFormat format);

}  // namespace facet::oracle
