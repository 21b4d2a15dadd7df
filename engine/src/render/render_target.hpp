// SPDX-License-Identifier: MIT
// The offscreen colour and depth targets of one frame slot and the host buffer
// the colour is copied into, made for one size, format and sample count and
// kept until those change.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "facet/image.hpp"
#include "facet/renderer.hpp"
#include "vk/context.hpp"
#include "vk/resources.hpp"

namespace facet::render {

struct RenderTarget {
  int width = 0;
  int height = 0;
  OutputFormat format = OutputFormat::Rgba8;
  int samples = 1;
  vk::Image2D color;        // single-sampled: the image read back (the resolve target
                            // with MSAA)
  vk::Image2D depth;        // with `samples` samples
  vk::Image2D multisample;  // samples > 1: the colour drawn into, resolved into `color`
  vk::Buffer readback;

  VkExtent2D extent() const {
    return {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)};
  }
};

VkFormat vulkanFormat(OutputFormat format);

// Makes `target` fit `settings` (size, format, samples) unless it does already.
// The device must no longer use the old target. Throws DeviceError when the
// format cannot be rendered and blended on the device.
void ensureTarget(const vk::Context& context, RenderTarget& target, const RenderSettings& settings);

// Copies the read-back buffer into `out` (row 0 at the top) in one copy.
void readPixels(const RenderTarget& target, Image& out);

}  // namespace facet::render
