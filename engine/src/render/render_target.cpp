// SPDX-License-Identifier: MIT
#include "render/render_target.hpp"

#include <string>

#include "facet/errors.hpp"

namespace facet::render {
namespace {

std::uint32_t bytesPerPixel(OutputFormat format) {
  return format == OutputFormat::Rgba32F ? 16u : 4u;
}

}  // namespace

VkFormat vulkanFormat(OutputFormat format) {
  switch (format) {
    case OutputFormat::Rgba8:
      return VK_FORMAT_R8G8B8A8_UNORM;
    case OutputFormat::Rgba8Srgb:
      return VK_FORMAT_R8G8B8A8_SRGB;
    case OutputFormat::Rgba32F:
      return VK_FORMAT_R32G32B32A32_SFLOAT;
  }
  return VK_FORMAT_R8G8B8A8_UNORM;
}

void ensureTarget(const vk::Context& context, RenderTarget& target,
                  const RenderSettings& settings) {
  if (target.width == settings.width && target.height == settings.height &&
      target.format == settings.format && target.samples == settings.samples &&
      target.color.get() != VK_NULL_HANDLE)
    return;
  const auto w = static_cast<std::uint32_t>(settings.width);
  const auto h = static_cast<std::uint32_t>(settings.height);
  const VkFormat format = vulkanFormat(settings.format);
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
  constexpr VkFormatFeatureFlags needed =
      VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT;
  if ((props.optimalTilingFeatures & needed) != needed)
    throw DeviceError(std::string("output format ") + toString(settings.format) +
                      " cannot be rendered and blended on " + context.deviceName());
  target = RenderTarget{};
  target.width = settings.width;
  target.height = settings.height;
  target.format = settings.format;
  target.samples = settings.samples;
  const auto samples = static_cast<VkSampleCountFlagBits>(settings.samples);
  if (settings.samples > 1) {
    target.multisample =
        vk::Image2D(context, w, h, format,
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                    VK_IMAGE_ASPECT_COLOR_BIT, samples);
  }
  target.color = vk::Image2D(context, w, h, format,
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT);
  target.depth =
      vk::Image2D(context, w, h, VK_FORMAT_D32_SFLOAT, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                  VK_IMAGE_ASPECT_DEPTH_BIT, samples);
  target.readback = vk::Buffer(context, VkDeviceSize{w} * h * bytesPerPixel(settings.format),
                               VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

void readPixels(const RenderTarget& target, Image& out) {
  out.width = target.width;
  out.height = target.height;
  out.format = target.format;
  const std::size_t values = static_cast<std::size_t>(target.width) * target.height * 4;
  // One copy from the mapped staging buffer into the caller's storage (assign
  // does not zero-fill first, as resize + memcpy would).
  if (target.format == OutputFormat::Rgba32F) {
    out.bytes.clear();
    const auto* first = static_cast<const float*>(target.readback.mapped());
    out.floats.assign(first, first + values);
  } else {
    out.floats.clear();
    const auto* first = static_cast<const std::uint8_t*>(target.readback.mapped());
    out.bytes.assign(first, first + values);
  }
}

}  // namespace facet::render
