#include "facet_oracle/colour.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace facet::oracle {

namespace {
double clamp01(double v) {
  // NaN -> 0: std::clamp would pass it through.
  return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
}
}  // namespace

double srgbEncode(double linear) {
  const double c = clamp01(linear);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

double srgbDecode(double encoded) {
  const double c = clamp01(encoded);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

std::uint8_t quantiseUnorm8(double value) {
  return static_cast<std::uint8_t>(std::floor(clamp01(value) * 255.0 + 0.5));
}

std::array<std::uint8_t, 4> quantise(const glm::dvec4& linear, facet::OutputFormat format) {
  assert(format != facet::OutputFormat::Rgba32F);
  const bool srgb = format == facet::OutputFormat::Rgba8Srgb;
  std::array<std::uint8_t, 4> out{};
  for (int c = 0; c < 3; ++c) {
    out[static_cast<std::size_t>(c)] = quantiseUnorm8(srgb ? srgbEncode(linear[c]) : linear[c]);
  }
  out[3] = quantiseUnorm8(linear.a);  // sRGB formats store alpha linearly
  return out;
}

glm::dvec4 dequantise(const std::array<std::uint8_t, 4>& stored, facet::OutputFormat format) {
  assert(format != facet::OutputFormat::Rgba32F);
  const bool srgb = format == facet::OutputFormat::Rgba8Srgb;
  glm::dvec4 out;
  for (int c = 0; c < 4; ++c) {
    const double v = static_cast<double>(stored[static_cast<std::size_t>(c)]) / 255.0;
    out[c] = (srgb && c < 3) ? srgbDecode(v) : v;
  }
  return out;
}

}  // namespace facet::oracle
