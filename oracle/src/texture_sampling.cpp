#include "facet_oracle/texture_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "facet_oracle/colour.hpp"

namespace facet::oracle {

namespace {

// Texel coordinates are clamped to this before they become integers: far beyond any image
// (2^24 texels, with 2^16 periods of repeat either side) and far inside int64.
constexpr double kMaxTexelCoordinate = 1e12;
// VkPhysicalDeviceLimits::subTexelPrecisionBits of lavapipe (the Vulkan minimum is 4).
constexpr double kSubTexelSteps = 256.0;

std::int64_t texelFloor(double coordinate) {
  if (std::isnan(coordinate)) return 0;
  return static_cast<std::int64_t>(
      std::floor(std::clamp(coordinate, -kMaxTexelCoordinate, kMaxTexelCoordinate)));
}

std::int64_t positiveModulo(std::int64_t i, std::int64_t n) {
  const std::int64_t r = i % n;
  return r < 0 ? r + n : r;
}

int wrapIndex(facet::TextureWrap wrap, std::int64_t i, int size) {
  const std::int64_t n = size;
  switch (wrap) {
    case facet::TextureWrap::Repeat:
      return static_cast<int>(positiveModulo(i, n));
    case facet::TextureWrap::ClampToEdge:
      return static_cast<int>(std::clamp<std::int64_t>(i, 0, n - 1));
    case facet::TextureWrap::MirroredRepeat: {
      const std::int64_t j = positiveModulo(i, 2 * n);
      return static_cast<int>(j < n ? j : 2 * n - 1 - j);
    }
  }
  return 0;
}

glm::dvec4 readTexel(const std::uint8_t* rgba, bool srgb) {
  glm::dvec4 out;
  for (int c = 0; c < 4; ++c) {
    const double v = static_cast<double>(rgba[c]) / 255.0;
    out[c] = (srgb && c < 3) ? srgbDecode(v) : v;
  }
  return out;
}

void decodeLevel(MipLevel& level, bool srgb) {
  level.texels.resize(static_cast<std::size_t>(level.width) *
                      static_cast<std::size_t>(level.height));
  for (std::size_t i = 0; i < level.texels.size(); ++i) {
    level.texels[i] = readTexel(&level.rgba8[4 * i], srgb);
  }
}

MipLevel halve(const MipLevel& from, bool srgb) {
  MipLevel to;
  to.width = std::max(1, from.width / 2);
  to.height = std::max(1, from.height / 2);
  to.rgba8.resize(static_cast<std::size_t>(to.width) * static_cast<std::size_t>(to.height) * 4);
  const auto byteAt = [&](int x, int y, int c) {
    x = std::min(x, from.width - 1);
    y = std::min(y, from.height - 1);
    return from.rgba8[(static_cast<std::size_t>(y) * static_cast<std::size_t>(from.width) +
                       static_cast<std::size_t>(x)) *
                          4 +
                      static_cast<std::size_t>(c)];
  };
  for (int y = 0; y < to.height; ++y) {
    for (int x = 0; x < to.width; ++x) {
      std::uint8_t* out =
          &to.rgba8[(static_cast<std::size_t>(y) * static_cast<std::size_t>(to.width) +
                     static_cast<std::size_t>(x)) *
                    4];
      for (int c = 0; c < 4; ++c) {
        if (srgb && c < 3) {
          double sum = 0.0;
          for (int k = 0; k < 4; ++k) {
            sum += srgbDecode(static_cast<double>(byteAt(2 * x + (k & 1), 2 * y + (k >> 1), c)) /
                              255.0);
          }
          out[c] = quantiseUnorm8(srgbEncode(sum / 4.0));
        } else {
          int sum = 0;
          for (int k = 0; k < 4; ++k) sum += byteAt(2 * x + (k & 1), 2 * y + (k >> 1), c);
          out[c] = static_cast<std::uint8_t>((sum + 2) / 4);  // the mean, half up, exactly
        }
      }
    }
  }
  decodeLevel(to, srgb);
  return to;
}

glm::dvec4 mix4(const glm::dvec4& a, const glm::dvec4& b, double t) {
  return a * (1.0 - t) + b * t;
}

}  // namespace

glm::dvec2 transformTexCoordDerivative(const facet::TextureTransform& transform,
                                       const glm::dvec2& duv) {
  const double c = std::cos(static_cast<double>(transform.rotation));
  const double s = std::sin(static_cast<double>(transform.rotation));
  const glm::dvec2 scaled = duv * glm::dvec2(transform.scale);
  // R's rows (cos, sin) and (-sin, cos): counter-clockwise in glTF's v-down UV space.
  return {c * scaled.x + s * scaled.y, -s * scaled.x + c * scaled.y};
}

glm::dvec2 transformTexCoord(const facet::TextureTransform& transform, const glm::dvec2& uv) {
  return transformTexCoordDerivative(transform, uv) + glm::dvec2(transform.offset);
}

int wrapTexelIndex(facet::TextureWrap wrap, int i, int size) {
  return wrapIndex(wrap, i, size);
}

MipChain buildMipChain(const facet::TextureImage& image, bool srgb) {
  MipChain chain;
  chain.srgb = srgb;
  MipLevel base;
  const bool valid = image.width > 0 && image.height > 0 &&
                     image.rgba.size() == static_cast<std::size_t>(image.width) *
                                              static_cast<std::size_t>(image.height) * 4;
  if (valid) {
    base.width = image.width;
    base.height = image.height;
    base.rgba8 = image.rgba;
  } else {
    base.width = base.height = 1;
    base.rgba8 = {0, 0, 0, 255};
  }
  decodeLevel(base, srgb);
  chain.levels.push_back(std::move(base));
  while (chain.levels.back().width > 1 || chain.levels.back().height > 1) {
    chain.levels.push_back(halve(chain.levels.back(), srgb));
  }
  return chain;
}

std::shared_ptr<const MipChain> cachedMipChain(
    const std::shared_ptr<const facet::TextureImage>& image, bool srgb) {
  struct Entry {
    std::weak_ptr<const facet::TextureImage> image;
    bool srgb;
    std::shared_ptr<const MipChain> chain;
  };
  static std::mutex mutex;
  static std::vector<Entry> entries;

  if (!image) return std::make_shared<const MipChain>(buildMipChain(facet::TextureImage{}, srgb));
  const std::lock_guard<std::mutex> lock(mutex);
  std::erase_if(entries, [](const Entry& e) { return e.image.expired(); });
  for (const Entry& e : entries) {
    const bool sameImage = !e.image.owner_before(image) && !image.owner_before(e.image);
    if (sameImage && e.srgb == srgb) return e.chain;
  }
  auto chain = std::make_shared<const MipChain>(buildMipChain(*image, srgb));
  entries.push_back({image, srgb, chain});
  return chain;
}

double levelOfDetail(const glm::dvec2& dUVdx, const glm::dvec2& dUVdy, int width, int height) {
  const glm::dvec2 size(static_cast<double>(width), static_cast<double>(height));
  const double rho = std::max(glm::length(dUVdx * size), glm::length(dUVdy * size));
  return std::log2(rho);
}

glm::dvec4 filterLevel(const MipLevel& level, const facet::TextureSampler& sampler,
                       facet::TextureFilter filter, const glm::dvec2& uv) {
  const double u = uv.x * static_cast<double>(level.width);
  const double v = uv.y * static_cast<double>(level.height);
  if (filter == facet::TextureFilter::Nearest) {
    return level.texel(wrapIndex(sampler.wrapU, texelFloor(u), level.width),
                       wrapIndex(sampler.wrapV, texelFloor(v), level.height));
  }
  const double us = u - 0.5;
  const double vs = v - 0.5;
  const std::int64_t i0 = texelFloor(us);
  const std::int64_t j0 = texelFloor(vs);
  // The weights are quantised to 2^subTexelPrecisionBits steps, as Vulkan allows (lavapipe
  // reports 8 bits and uses them): with a sharp highlight driven by a filtered roughness, the
  // difference to exact weights is visible.
  const auto quantise = [](double f) { return std::round(f * kSubTexelSteps) / kSubTexelSteps; };
  const double alpha = quantise(std::clamp(us - static_cast<double>(i0), 0.0, 1.0));
  const double beta = quantise(std::clamp(vs - static_cast<double>(j0), 0.0, 1.0));
  const int x0 = wrapIndex(sampler.wrapU, i0, level.width);
  const int x1 = wrapIndex(sampler.wrapU, i0 + 1, level.width);
  const int y0 = wrapIndex(sampler.wrapV, j0, level.height);
  const int y1 = wrapIndex(sampler.wrapV, j0 + 1, level.height);
  return mix4(mix4(level.texel(x0, y0), level.texel(x1, y0), alpha),
              mix4(level.texel(x0, y1), level.texel(x1, y1), alpha), beta);
}

glm::dvec4 sampleChain(const MipChain& chain, const facet::TextureSampler& sampler,
                       const glm::dvec2& uv, const glm::dvec2& dUVdx, const glm::dvec2& dUVdy) {
  const MipLevel& base = chain.levels.front();
  double lambda = levelOfDetail(dUVdx, dUVdy, base.width, base.height);
  if (std::isnan(lambda)) lambda = 0.0;  // only from non-finite derivatives
  if (!(lambda > 0.0)) return filterLevel(base, sampler, sampler.magFilter, uv);
  if (!sampler.mipmaps) return filterLevel(base, sampler, sampler.minFilter, uv);

  const double last = static_cast<double>(chain.levels.size() - 1);
  const double d = std::min(lambda, last);
  if (sampler.mipFilter == facet::TextureFilter::Nearest) {
    const double level = std::clamp(std::ceil(d + 0.5) - 1.0, 0.0, last);
    return filterLevel(chain.levels[static_cast<std::size_t>(level)], sampler, sampler.minFilter,
                       uv);
  }
  const double lower = std::floor(d);
  const double fraction = d - lower;
  const auto hi = static_cast<std::size_t>(lower);
  const glm::dvec4 a = filterLevel(chain.levels[hi], sampler, sampler.minFilter, uv);
  if (fraction == 0.0) return a;
  const std::size_t lo = std::min(hi + 1, chain.levels.size() - 1);
  return mix4(a, filterLevel(chain.levels[lo], sampler, sampler.minFilter, uv), fraction);
}

glm::dvec4 sampleTexture(const facet::TextureBinding& binding, const glm::dvec2& uv,
                         const glm::dvec2& dUVdx, const glm::dvec2& dUVdy, bool srgb) {
  const std::shared_ptr<const MipChain> chain = cachedMipChain(binding.image, srgb);
  return sampleChain(*chain, binding.sampler, transformTexCoord(binding.transform, uv),
                     transformTexCoordDerivative(binding.transform, dUVdx),
                     transformTexCoordDerivative(binding.transform, dUVdy));
}

}  // namespace facet::oracle
