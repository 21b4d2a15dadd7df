#include "facet/presenter.hpp"

#include <algorithm>
#include <cstring>
#include <deque>
#include <vector>

#include "facet/errors.hpp"
#include "renderer_internal.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"
#include "vk/handle.hpp"
#include "vk/resources.hpp"

namespace facet {
namespace {

// The offscreen target the renderer draws into (RenderSettings::format Rgba8).
constexpr VkFormat kRenderedFormat = VK_FORMAT_R8G8B8A8_UNORM;

// UNORM first: then the bytes on screen are the bytes of the headless image.
constexpr VkFormat kPreferredFormats[] = {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM,
                                          VK_FORMAT_A8B8G8R8_UNORM_PACK32};

const char* vulkanFormatName(VkFormat format) {
  switch (format) {
    case VK_FORMAT_B8G8R8A8_UNORM:
      return "B8G8R8A8_UNORM";
    case VK_FORMAT_R8G8B8A8_UNORM:
      return "R8G8B8A8_UNORM";
    case VK_FORMAT_A8B8G8R8_UNORM_PACK32:
      return "A8B8G8R8_UNORM_PACK32";
    case VK_FORMAT_B8G8R8A8_SRGB:
      return "B8G8R8A8_SRGB";
    case VK_FORMAT_R8G8B8A8_SRGB:
      return "R8G8B8A8_SRGB";
    default:
      return "other";
  }
}

bool isUnorm(VkFormat format) {
  return std::find(std::begin(kPreferredFormats), std::end(kPreferredFormats), format) !=
         std::end(kPreferredFormats);
}

// Byte order of one pixel of `format` as RGBA indices, for formats that are 4 bytes of 8 bits.
bool rgbaOrder(VkFormat format, int order[4]) {
  switch (format) {
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_A8B8G8R8_UNORM_PACK32:  // little-endian: R in the lowest byte
      order[0] = 0, order[1] = 1, order[2] = 2, order[3] = 3;
      return true;
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
      order[0] = 2, order[1] = 1, order[2] = 0, order[3] = 3;
      return true;
    default:
      return false;
  }
}

const char* vulkanPresentModeName(VkPresentModeKHR mode) {
  switch (mode) {
    case VK_PRESENT_MODE_IMMEDIATE_KHR:
      return "immediate";
    case VK_PRESENT_MODE_MAILBOX_KHR:
      return "mailbox";
    case VK_PRESENT_MODE_FIFO_KHR:
      return "fifo";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR:
      return "fifo-relaxed";
    default:
      return "other";
  }
}

vk::Semaphore makeSemaphore(VkDevice device) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore semaphore = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreateSemaphore(device, &info, nullptr, &semaphore));
  return vk::Semaphore(device, semaphore);
}

}  // namespace

struct Presenter::Impl {
  Impl(Renderer& r, const std::function<VkSurfaceKHR(VkInstance)>& createSurface, int w, int h,
       const PresenterOptions& o)
      : renderer(r), context(detail::RendererAccess::context(r)), options(o) {
    if (!context.presentationEnabled())
      throw DeviceError(
          "the renderer was created without presentation (RendererOptions::canPresent)");
    surface = vk::Surface(context.instance(), createSurface(context.instance()));
    if (surface.get() == VK_NULL_HANDLE) throw DeviceError("no window surface was created");
    VkBool32 supported = VK_FALSE;
    FACET_VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(
        context.physicalDevice(), context.queueFamily(), surface.get(), &supported));
    if (!supported)
      throw DeviceError(context.deviceName() + " cannot present to this window (queue family " +
                        std::to_string(context.queueFamily()) + ")");
    chooseFormat();
    choosePresentMode();
    wanted = {static_cast<std::uint32_t>(std::max(w, 0)),
              static_cast<std::uint32_t>(std::max(h, 0))};
    acquired.reserve(static_cast<std::size_t>(renderer.framesInFlight()));
    for (int i = 0; i < renderer.framesInFlight(); ++i)
      acquired.push_back(makeSemaphore(context.device()));
  }

  ~Impl() {
    try {
      waitIdle();
    } catch (...) {  // a lost device: nothing left to wait for
    }
  }

  void chooseFormat() {
    std::uint32_t count = 0;
    FACET_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), surface.get(),
                                                        &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    FACET_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), surface.get(),
                                                        &count, formats.data()));
    if (formats.empty()) throw DeviceError("the window surface offers no formats");
    VkFormatProperties source{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), kRenderedFormat, &source);
    const bool canBlitFrom = (source.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_SRC_BIT) != 0;
    auto usable = [&](VkFormat candidate) {
      if (candidate == kRenderedFormat) return true;  // a plain copy will do
      VkFormatProperties props{};
      vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), candidate, &props);
      return canBlitFrom && (props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT) != 0;
    };
    for (VkFormat preferred : kPreferredFormats)
      for (const VkSurfaceFormatKHR& offered : formats)
        if (offered.format == preferred &&
            offered.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR && usable(preferred)) {
          format = offered;
          return;
        }
    for (const VkSurfaceFormatKHR& offered : formats)
      if (usable(offered.format)) {
        format = offered;
        return;
      }
    throw DeviceError("no format of the window surface can be written from an RGBA8 image on " +
                      context.deviceName());
  }

  void choosePresentMode() {
    std::uint32_t count = 0;
    FACET_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physicalDevice(),
                                                             surface.get(), &count, nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    FACET_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physicalDevice(),
                                                             surface.get(), &count, modes.data()));
    presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always supported
    if (options.vsync) return;
    for (VkPresentModeKHR candidate : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
      if (std::find(modes.begin(), modes.end(), candidate) != modes.end()) {
        presentMode = candidate;
        return;
      }
  }

  // Frees the renderer's slot of the oldest frame in flight.
  void waitOldest() {
    const FrameId id = inFlight.front();
    inFlight.pop_front();
    last = detail::RendererAccess::wait(renderer, id);
  }

  void waitIdle() {
    while (!inFlight.empty()) waitOldest();
    // Presentation requests wait on semaphores the frames signalled; the queue drains them.
    if (context.device() != VK_NULL_HANDLE) FACET_VK_CHECK(vkQueueWaitIdle(context.queue()));
  }

  // Returns false when the surface has no area; the old swapchain (if any) is kept until then.
  bool recreate() {
    VkSurfaceCapabilitiesKHR caps{};
    FACET_VK_CHECK(
        vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context.physicalDevice(), surface.get(), &caps));
    VkExtent2D size = caps.currentExtent;
    if (size.width == 0xFFFFFFFFu) {  // the application chooses
      size.width = std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
      size.height =
          std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (size.width == 0 || size.height == 0 || wanted.width == 0 || wanted.height == 0)
      return false;
    const int limit = renderer.maxImageDimension();
    if (size.width > static_cast<std::uint32_t>(limit) ||
        size.height > static_cast<std::uint32_t>(limit))
      throw DeviceError("window of " + std::to_string(size.width) + "x" +
                        std::to_string(size.height) + " exceeds the device's image limit of " +
                        std::to_string(limit));
    if ((caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) == 0)
      throw DeviceError("the window's swapchain images cannot be written by a transfer");
    readableImages = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;

    waitIdle();  // the old swapchain's images and semaphores may still be in use

    std::uint32_t imageCount = caps.minImageCount + 1;
    if (caps.maxImageCount > 0) imageCount = std::min(imageCount, caps.maxImageCount);
    VkCompositeAlphaFlagBitsKHR alpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    if ((caps.supportedCompositeAlpha & alpha) == 0)
      for (VkCompositeAlphaFlagBitsKHR candidate :
           {VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR, VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR,
            VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
        if (caps.supportedCompositeAlpha & candidate) {
          alpha = candidate;
          break;
        }

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface.get();
    info.minImageCount = imageCount;
    info.imageFormat = format.format;
    info.imageColorSpace = format.colorSpace;
    info.imageExtent = size;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    if (readableImages) info.imageUsage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = alpha;
    info.presentMode = presentMode;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain.get();
    VkSwapchainKHR created = VK_NULL_HANDLE;
    FACET_VK_CHECK(vkCreateSwapchainKHR(context.device(), &info, nullptr, &created));
    swapchain = vk::Swapchain(context.device(), created);  // destroys the old one
    ++creations;

    std::uint32_t count = 0;
    FACET_VK_CHECK(vkGetSwapchainImagesKHR(context.device(), created, &count, nullptr));
    images.resize(count);
    FACET_VK_CHECK(vkGetSwapchainImagesKHR(context.device(), created, &count, images.data()));
    rendered.clear();
    for (std::uint32_t i = 0; i < count; ++i) rendered.push_back(makeSemaphore(context.device()));
    extent = size;
    wantedAtCreation = wanted;
    stale = false;
    return true;
  }

  void recordBlit(VkCommandBuffer cmd, VkImage color, VkExtent2D size, VkImage target,
                  bool capture) {
    constexpr VkPipelineStageFlags2 transfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    // The acquire semaphore is waited for at the transfer stages: this barrier chains to it.
    vk::imageBarrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, transfer, VK_ACCESS_2_NONE, transfer,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    if (format.format == kRenderedFormat) {
      VkImageCopy region{};
      region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.dstSubresource = region.srcSubresource;
      region.extent = {size.width, size.height, 1};
      vkCmdCopyImage(cmd, color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    } else {
      // Same size, nearest: a pure reordering (and, to an sRGB format, encoding) of the bytes.
      VkImageBlit region{};
      region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.dstSubresource = region.srcSubresource;
      region.srcOffsets[1] = {static_cast<std::int32_t>(size.width),
                              static_cast<std::int32_t>(size.height), 1};
      region.dstOffsets[1] = region.srcOffsets[1];
      vkCmdBlitImage(cmd, color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
    }
    if (capture && readableImages) {
      vk::imageBarrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, transfer,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT, transfer, VK_ACCESS_2_TRANSFER_READ_BIT,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
      vk::copyImageToHost(cmd, target, size, captureBuffer.get());
      vk::imageBarrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, transfer, VK_ACCESS_2_NONE,
                       VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
      return;
    }
    // Presentation waits on the semaphore signalled after this; no access needs to follow.
    vk::imageBarrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, transfer,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    if (capture) vk::copyImageToHost(cmd, color, size, captureBuffer.get());
  }

  PresentStatus present(const Scene& scene, std::optional<ShadingMethod> method, Image* capture) {
    // A size the application was told about, or presentation reporting the swapchain stale.
    // (Where the surface fixes the extent itself, a lagging `wanted` shows up as suboptimal.)
    if (stale || wanted.width != wantedAtCreation.width ||
        wanted.height != wantedAtCreation.height || swapchain.get() == VK_NULL_HANDLE) {
      if (!recreate()) return PresentStatus::NoSurface;
    }
    while (!inFlight.empty() && (static_cast<int>(inFlight.size()) >= renderer.framesInFlight() ||
                                 !renderer.hasFreeFrame()))
      waitOldest();

    // Frame n reuses the acquire semaphore of frame n - framesInFlight, which has finished.
    vk::Semaphore& acquire = acquired[nextAcquire];
    std::uint32_t index = 0;
    for (int attempt = 0;; ++attempt) {
      const VkResult result = vkAcquireNextImageKHR(context.device(), swapchain.get(), UINT64_MAX,
                                                    acquire.get(), VK_NULL_HANDLE, &index);
      if (result == VK_SUCCESS) break;
      if (result == VK_SUBOPTIMAL_KHR) {  // the semaphore is signalled: present, then re-create
        stale = true;
        break;
      }
      if (result == VK_ERROR_OUT_OF_DATE_KHR && attempt < 3) {
        if (!recreate()) return PresentStatus::NoSurface;
        continue;
      }
      FACET_VK_CHECK_RESULT("vkAcquireNextImageKHR", result);
    }

    const VkDeviceSize captureBytes = VkDeviceSize{extent.width} * extent.height * 4;
    if (capture != nullptr && captureBuffer.size() < captureBytes)
      captureBuffer = vk::Buffer(context, captureBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);

    detail::SubmitHooks hooks;
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = acquire.get();
    wait.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    hooks.waits.push_back(wait);
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = rendered[index].get();
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    hooks.signals.push_back(signal);
    const VkImage target = images[index];
    const bool capturing = capture != nullptr;
    hooks.afterRendering = [this, target, capturing](VkCommandBuffer cmd, VkImage color,
                                                     VkExtent2D size) {
      recordBlit(cmd, color, size, target, capturing);
    };

    RenderSettings settings;
    settings.width = static_cast<int>(extent.width);
    settings.height = static_cast<int>(extent.height);
    settings.format = OutputFormat::Rgba8;
    settings.method = method;
    FrameId frame = 0;
    try {
      frame = detail::RendererAccess::submit(renderer, scene, settings, false, hooks);
    } catch (...) {
      // The acquired image was never drawn and its semaphore stays signalled: start afresh.
      acquire = makeSemaphore(context.device());
      stale = true;
      throw;
    }
    nextAcquire = (nextAcquire + 1) % acquired.size();
    inFlight.push_back(frame);

    VkSwapchainKHR chain = swapchain.get();
    VkSemaphore renderedSemaphore = rendered[index].get();
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &renderedSemaphore;
    info.swapchainCount = 1;
    info.pSwapchains = &chain;
    info.pImageIndices = &index;
    const VkResult presented = vkQueuePresentKHR(context.queue(), &info);
    if (presented == VK_SUBOPTIMAL_KHR || presented == VK_ERROR_OUT_OF_DATE_KHR)
      stale = true;
    else
      FACET_VK_CHECK_RESULT("vkQueuePresentKHR", presented);
    ++presentedFrames;

    if (capture != nullptr) {
      while (!inFlight.empty()) waitOldest();  // this frame is the newest
      readCapture(*capture);
    }
    return PresentStatus::Presented;
  }

  void readCapture(Image& out) const {
    int order[4] = {0, 1, 2, 3};
    const bool fromSwapchain = readableImages;
    if (fromSwapchain && !rgbaOrder(format.format, order))
      throw DeviceError(std::string("cannot read back swapchain format ") +
                        vulkanFormatName(format.format));
    out.width = static_cast<int>(extent.width);
    out.height = static_cast<int>(extent.height);
    out.format = OutputFormat::Rgba8;
    out.floats.clear();
    const std::size_t pixels = std::size_t{extent.width} * extent.height;
    out.bytes.resize(pixels * 4);
    const auto* source = static_cast<const std::uint8_t*>(captureBuffer.mapped());
    for (std::size_t p = 0; p < pixels; ++p)
      for (int c = 0; c < 4; ++c)
        out.bytes[p * 4 + static_cast<std::size_t>(order[c])] =
            source[p * 4 + static_cast<std::size_t>(c)];
  }

  Renderer& renderer;
  const vk::Context& context;
  PresenterOptions options;
  vk::Surface surface;  // destroyed last: the swapchain below refers to it
  VkSurfaceFormatKHR format{};
  VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR;
  vk::Swapchain swapchain;
  std::vector<VkImage> images;          // owned by the swapchain
  std::vector<vk::Semaphore> rendered;  // per swapchain image: the frame is in it
  std::vector<vk::Semaphore> acquired;  // per frame in flight: the image may be written
  std::size_t nextAcquire = 0;
  std::deque<FrameId> inFlight;  // oldest first
  vk::Buffer captureBuffer;
  VkExtent2D extent{0, 0};
  VkExtent2D wanted{0, 0};
  VkExtent2D wantedAtCreation{0, 0};
  bool stale = true;
  bool readableImages = false;
  std::uint64_t creations = 0;
  std::uint64_t presentedFrames = 0;
  FrameStats last;
};

Presenter::Presenter(Renderer& renderer,
                     const std::function<VkSurfaceKHR(VkInstance)>& createSurface, int width,
                     int height, const PresenterOptions& options)
    : impl_(std::make_unique<Impl>(renderer, createSurface, width, height, options)) {}

Presenter::~Presenter() = default;

void Presenter::resize(int width, int height) {
  impl_->wanted = {static_cast<std::uint32_t>(std::max(width, 0)),
                   static_cast<std::uint32_t>(std::max(height, 0))};
}

PresentStatus Presenter::present(const Scene& scene, std::optional<ShadingMethod> method,
                                 Image* capture) {
  return impl_->present(scene, method, capture);
}

void Presenter::waitIdle() {
  impl_->waitIdle();
}

int Presenter::width() const {
  return static_cast<int>(impl_->extent.width);
}
int Presenter::height() const {
  return static_cast<int>(impl_->extent.height);
}
std::string Presenter::formatName() const {
  return vulkanFormatName(impl_->format.format);
}
bool Presenter::formatIsUnorm() const {
  return isUnorm(impl_->format.format);
}
std::string Presenter::presentModeName() const {
  return vulkanPresentModeName(impl_->presentMode);
}
const char* Presenter::captureSource() const {
  return impl_->readableImages ? "swapchain" : "offscreen";
}
std::uint64_t Presenter::swapchainsCreated() const {
  return impl_->creations;
}
std::uint64_t Presenter::framesPresented() const {
  return impl_->presentedFrames;
}
const FrameStats& Presenter::lastFrameStats() const {
  return impl_->last;
}

}  // namespace facet
