// The presenter: shows the Renderer's frames in a window. It owns the window's Vulkan surface and
// swapchain; each frame the Renderer draws offscreen as it always does, and the presenter blits
// the finished image into the acquired swapchain image in the same command buffer and presents
// it. No second renderer: a frame in the window is the headless frame, byte for byte where the
// swapchain format is UNORM (the presenter prefers one).
//
// Frames in flight are the Renderer's (RendererOptions::framesInFlight, fences per frame); the
// presenter adds one acquire semaphore per frame in flight and one "rendered" semaphore per
// swapchain image, and never waits for the device idle except to re-create the swapchain (after
// a resize, or when presentation reports it out of date or suboptimal). A surface without area
// (a minimised window) is skipped until it has one again.
//
// The window itself is the application's business (the engine does not depend on a window
// library): create the Renderer with RendererOptions::instanceExtensions and canPresent, then
// hand the presenter a function that makes the surface.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <vulkan/vulkan.h>

#include "facet/image.hpp"
#include "facet/renderer.hpp"

namespace facet {

struct PresenterOptions {
  // true: FIFO, one frame per display refresh. false: MAILBOX, else IMMEDIATE, else FIFO, so
  // that frame times measure rendering rather than the display.
  bool vsync = false;
};

enum class PresentStatus {
  Presented,  // drawn and queued for presentation
  NoSurface,  // the surface has no area (minimised): nothing drawn, nothing presented
};

class Presenter {
 public:
  // `renderer` must have been created with RendererOptions::canPresent set, and must outlive
  // the presenter. `createSurface` is called once with the renderer's instance (for example
  // glfwCreateWindowSurface); the presenter owns and destroys the surface. `width` x `height`:
  // the window's framebuffer size, for window systems that leave the size to the application.
  // Throws DeviceError when the renderer's queue cannot present to the surface or the surface
  // offers nothing the presenter can write into.
  Presenter(Renderer& renderer, const std::function<VkSurfaceKHR(VkInstance)>& createSurface,
            int width, int height, const PresenterOptions& options = {});
  ~Presenter();  // waits for its frames and presentations
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  // The window's framebuffer size changed; the swapchain is re-created before the next frame.
  void resize(int width, int height);

  // Renders `scene` at the swapchain's size (RGBA8 UNORM, `method` as in RenderSettings) into
  // the next swapchain image and queues it for presentation, without waiting for the device.
  // With `capture`, the presented image is read back from the swapchain image after the blit
  // (from the offscreen image where the surface does not allow reading its images; see
  // captureSource()) and this call waits for that one frame. Throws InputError for a bad scene
  // and VulkanError for a failed call.
  PresentStatus present(const Scene& scene, std::optional<ShadingMethod> method = {},
                        Image* capture = nullptr);
  // Waits for every frame in flight and every queued presentation.
  void waitIdle();

  int width() const;  // the swapchain's extent (0 before the first one)
  int height() const;
  std::string formatName() const;  // the swapchain's format, e.g. "B8G8R8A8_UNORM"
  bool formatIsUnorm() const;      // false: the display encodes the values (sRGB) itself
  std::string presentModeName() const;
  const char* captureSource() const;  // "swapchain" or "offscreen"
  std::uint64_t swapchainsCreated() const;
  std::uint64_t framesPresented() const;
  // Of the most recent frame the presenter waited for.
  const FrameStats& lastFrameStats() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace facet
