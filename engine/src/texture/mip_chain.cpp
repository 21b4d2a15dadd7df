// SPDX-License-Identifier: MIT
#include "texture/mip_chain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace facet::texture {

double srgbToLinear(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

double linearToSrgb(double linear) {
  return linear <= 0.0031308 ? linear * 12.92 : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

namespace {

// Encoded byte -> linear value; the encoding back goes through a sorted table of the midpoints
// between consecutive codes, so that each mean rounds to the nearest code in the encoded domain.
struct SrgbTables {
  std::array<double, 256> linear{};
  std::array<double, 255> midpoints{};  // linear values where code c and c + 1 are equally near
  SrgbTables() {
    for (int c = 0; c < 256; ++c) linear[static_cast<std::size_t>(c)] = srgbToLinear(c / 255.0);
    for (int c = 0; c < 255; ++c)
      midpoints[static_cast<std::size_t>(c)] = srgbToLinear((c + 0.5) / 255.0);
    fillGuesses();
  }
  // A first guess per 1/4096 of the linear range, then the exact midpoint comparison: the same
  // code as the binary search over the midpoints, in two or three comparisons.
  std::array<std::uint8_t, 4097> guess{};
  std::uint8_t encode(double value) const {
    // The first code whose upper midpoint lies above the value: round(255 * linearToSrgb(v)).
    const double clamped = std::clamp(value, 0.0, 1.0);
    int code = guess[static_cast<std::size_t>(clamped * 4096.0)];
    while (code > 0 && !(midpoints[static_cast<std::size_t>(code - 1)] <= clamped)) --code;
    while (code < 255 && midpoints[static_cast<std::size_t>(code)] <= clamped) ++code;
    return static_cast<std::uint8_t>(code);
  }
  void fillGuesses() {
    for (std::size_t i = 0; i < guess.size(); ++i) {
      const double v = static_cast<double>(i) / 4096.0;
      const auto it = std::upper_bound(midpoints.begin(), midpoints.end(), v);
      guess[i] = static_cast<std::uint8_t>(it - midpoints.begin());
    }
  }
};

const SrgbTables& srgbTables() {
  static const SrgbTables tables;
  return tables;
}

// A level's texels without owning them (level 0 is the image's own bytes).
struct LevelView {
  int width;
  int height;
  const std::vector<std::uint8_t>& rgba;
};

MipLevel halve(const LevelView& level, bool srgb) {
  MipLevel next;
  next.width = std::max(1, level.width / 2);
  next.height = std::max(1, level.height / 2);
  next.rgba.resize(static_cast<std::size_t>(next.width) * next.height * 4);
  const SrgbTables& tables = srgbTables();
  for (int y = 0; y < next.height; ++y) {
    const int y0 = std::min(2 * y, level.height - 1);
    const int y1 = std::min(2 * y + 1, level.height - 1);
    for (int x = 0; x < next.width; ++x) {
      const int x0 = std::min(2 * x, level.width - 1);
      const int x1 = std::min(2 * x + 1, level.width - 1);
      const std::size_t texels[4] = {
          (static_cast<std::size_t>(y0) * level.width + x0) * 4,
          (static_cast<std::size_t>(y0) * level.width + x1) * 4,
          (static_cast<std::size_t>(y1) * level.width + x0) * 4,
          (static_cast<std::size_t>(y1) * level.width + x1) * 4,
      };
      const std::size_t out = (static_cast<std::size_t>(y) * next.width + x) * 4;
      for (int c = 0; c < 4; ++c) {
        const auto channel = static_cast<std::size_t>(c);
        if (srgb && c < 3) {
          double sum = 0.0;
          for (std::size_t t : texels) sum += tables.linear[level.rgba[t + channel]];
          next.rgba[out + channel] = tables.encode(sum / 4.0);
        } else {
          unsigned sum = 0;
          for (std::size_t t : texels) sum += level.rgba[t + channel];
          next.rgba[out + channel] = static_cast<std::uint8_t>((sum + 2) / 4);
        }
      }
    }
  }
  return next;
}

}  // namespace

std::vector<MipLevel> buildMipChain(const TextureImage& image, bool srgb) {
  std::vector<MipLevel> levels;
  if (image.width <= 1 && image.height <= 1) return levels;
  levels.push_back(halve({image.width, image.height, image.rgba}, srgb));
  while (levels.back().width > 1 || levels.back().height > 1) {
    const MipLevel& last = levels.back();
    levels.push_back(halve({last.width, last.height, last.rgba}, srgb));
  }
  return levels;
}

}  // namespace facet::texture
