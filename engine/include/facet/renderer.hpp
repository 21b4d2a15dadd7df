// The renderer: owns the Vulkan instance and device, the GPU copies of meshes, and the
// pipelines, which it builds on demand for the variants a frame uses and keeps for later frames.
// One Renderer per process is the intended use; it is not thread-safe.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "facet/image.hpp"
#include "facet/scene.hpp"

// The two Vulkan handles RendererOptions names, declared exactly as <vulkan/vulkan.h> does so that
// headless users need not include it.
typedef struct VkInstance_T* VkInstance;
typedef struct VkPhysicalDevice_T* VkPhysicalDevice;

namespace facet {

// Where flat shading assembles its triangle (it needs the geometric normal and the centroid).
enum class FlatStrategy {
  Automatic,      // GeometryStage on CPU devices that have it (faster on lavapipe), else pulling
  VertexPulling,  // the vertex shader reads its whole triangle from storage buffers
  GeometryStage,  // a geometry shader used by the flat variant alone (needs geometryShader)
};

struct RendererOptions {
  // Khronos validation layer (core + synchronization). Every message goes to `onValidationMessage`
  // (or stderr) and is counted.
  bool validation = false;
  // Physical device by index ("0") or a substring of its name ("llvmpipe"). Empty: the
  // FACET_DEVICE environment variable, else the first CPU device (lavapipe), else the first.
  std::string device;
  // Print the chosen device to stderr.
  bool printDevice = false;
  // docs/BENCHMARKS.md has the figures behind the automatic choice.
  FlatStrategy flatStrategy = FlatStrategy::Automatic;
  // Frames that may be submitted and not yet collected (see Renderer::submit).
  int framesInFlight = 2;
  std::function<void(const std::string&)> onValidationMessage;
  // For a window (facet/presenter.hpp); headless use leaves both empty. The instance extensions
  // the window system needs (glfwGetRequiredInstanceExtensions), and a test of whether a queue
  // family can present to it (glfwGetPhysicalDevicePresentationSupport). With `canPresent` set
  // the device gets VK_KHR_swapchain and a graphics queue family that passes the test, or the
  // constructor throws DeviceError.
  std::vector<std::string> instanceExtensions;
  std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t queueFamily)> canPresent;
  // glibc only: keep freed heap memory in the process (mallopt M_MMAP_THRESHOLD 64 MiB,
  // M_TRIM_THRESHOLD 256 MiB) so that lavapipe's per-frame bins are not returned to the kernel
  // and faulted in again every frame. Process-wide, set by the first renderer that asks.
  bool keepAllocatorMemory = true;
  // Textures (glTF materials): the most anisotropic filtering asked for, clamped to the device's
  // limit; 1 turns it off, and devices without samplerAnisotropy never use it. 0 (the default):
  // 8 on GPUs, off on CPU devices, where it halves the frame rate of a textured model
  // (docs/BENCHMARKS.md). Off, sampling follows docs/SHADING_MODEL.md exactly (the CPU
  // reference's rule); on, minified textures at grazing angles stay sharp by the device's own
  // footprint rule.
  float maxAnisotropy = 0.0f;
};

struct RenderSettings {
  int width = 512;
  int height = 512;
  OutputFormat format = OutputFormat::Rgba8;
  std::optional<ShadingMethod> method;  // overrides every object's method when set
  // Cull the back faces of objects with culling "none" where they provably cannot be seen
  // (closed outward-wound mesh, opaque, wholly beyond the near plane): the image is the same,
  // byte for byte, and the hidden half is never shaded. Off only to measure what it saves.
  bool cullHiddenFaces = true;
  // Samples per pixel: 1, or 4 (multisampling: coverage and depth per sample at the standard
  // 4x positions of the Vulkan spec, shading once per pixel, averaged into the image).
  int samples = 1;
};

constexpr int kMaxFramesInFlight = 8;

// A frame submitted to the device and not yet collected; 0 is never a frame.
using FrameId = std::uint64_t;

// What one call to render() did, for benchmarks and the tools' reports.
struct FrameStats {
  double pipelineCreationMs = 0.0;  // pipelines built by this frame (0 once they are cached)
  double gpuMs = 0.0;               // submit to the end of the wait for it, without read-back
  double readbackMs = 0.0;
  int pipelinesCreated = 0;
  std::uint64_t triangles = 0;
  int hiddenFacesCulled = 0;     // objects drawn with their hidden back faces culled
  int texturesUploaded = 0;      // textures this frame put on the device (0 once they are there)
  double textureUploadMs = 0.0;  // their mip chains and uploads
};

class Renderer;
namespace detail {
struct RendererAccess;  // engine-internal (renderer_internal.hpp)
}

class Renderer {
 public:
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders the scene offscreen and reads the image back.
  Image render(const Scene& scene, const RenderSettings& settings);
  // Renders without reading back (for timing the draw alone); returns the stats.
  FrameStats renderOnly(const Scene& scene, const RenderSettings& settings);
  const FrameStats& lastFrameStats() const;

  // Frames in flight: submit() records and submits a frame and returns without waiting, so the
  // caller can prepare the next one (or encode the last) while the device renders. Everything the
  // frame needs from the scene is copied or held by then, so the scene may change at once. Up to
  // framesInFlight() frames may be uncollected; one more is a std::logic_error. collect() waits
  // for a frame and reads its image back; frames may be collected in any order.
  FrameId submit(const Scene& scene, const RenderSettings& settings);
  Image collect(FrameId frame);
  bool hasFreeFrame() const;
  int framesInFlight() const;
  // Waits for every uncollected frame and drops their images.
  void waitIdle();

  std::string deviceName() const;
  FlatStrategy flatStrategy() const;  // the strategy in use (never Automatic)
  std::uint64_t validationMessageCount() const;
  int cachedPipelineCount() const;
  // Largest width or height an offscreen target may have on this device.
  int maxImageDimension() const;

  struct Impl;

 private:
  friend struct detail::RendererAccess;
  std::unique_ptr<Impl> impl_;
};

}  // namespace facet
