// The renderer: owns the Vulkan instance and device, the GPU copies of meshes, and the
// pipelines, which it builds on demand for the variants a frame uses and keeps for later frames.
// One Renderer per process is the intended use; it is not thread-safe.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "facet/image.hpp"
#include "facet/scene.hpp"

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
  std::function<void(const std::string&)> onValidationMessage;
};

struct RenderSettings {
  int width = 512;
  int height = 512;
  OutputFormat format = OutputFormat::Rgba8;
  std::optional<ShadingMethod> method;  // overrides every object's method when set
};

// What one call to render() did, for benchmarks and the tools' reports.
struct FrameStats {
  double pipelineCreationMs = 0.0;  // pipelines built by this frame (0 once they are cached)
  double gpuMs = 0.0;               // submit to fence, without read-back
  double readbackMs = 0.0;
  int pipelinesCreated = 0;
  std::uint64_t triangles = 0;
};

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

  std::string deviceName() const;
  FlatStrategy flatStrategy() const;  // the strategy in use (never Automatic)
  std::uint64_t validationMessageCount() const;
  int cachedPipelineCount() const;
  // Largest width or height an offscreen target may have on this device.
  int maxImageDimension() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace facet
