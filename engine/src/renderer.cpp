// The Renderer: one frame is orchestration over the parts in render/
// (docs/ARCHITECTURE.md, "The path of one frame"). Validation, uploads, the
// frame uniforms, the draw list, the object slots, pipelines, recording and the
// frame slots are each their own file there; this file only puts them in order
// and owns them.
#include "facet/renderer.hpp"

#include <chrono>
#include <cstddef>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "facet/errors.hpp"
#include "gpu_layout.hpp"
#include "pipeline_library.hpp"
#include "render/descriptor_allocator.hpp"
#include "render/draw_list.hpp"
#include "render/frame_recording.hpp"
#include "render/frame_ring.hpp"
#include "render/gpu_mesh_cache.hpp"
#include "render/light_packing.hpp"
#include "render/object_data.hpp"
#include "render/render_target.hpp"
#include "renderer_internal.hpp"
#include "texture/surface_cache.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/resources.hpp"

namespace facet {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The rasterizer's bins are freed and allocated again every frame: with glibc's
// defaults large blocks go back to the kernel (mmap threshold, heap trim) and
// are faulted in again next frame. Keep them in the process instead
// (docs/BENCHMARKS.md, "Allocator"). Once per process.
void keepAllocatorMemory() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
  });
#endif
}

vk::ContextOptions::Feature geometryShaderWanted(FlatStrategy strategy) {
  switch (strategy) {
    case FlatStrategy::Automatic:
      return vk::ContextOptions::Feature::IfAvailable;
    case FlatStrategy::GeometryStage:
      return vk::ContextOptions::Feature::Required;
    case FlatStrategy::VertexPulling:
      return vk::ContextOptions::Feature::Off;
  }
  return vk::ContextOptions::Feature::Off;
}

// On lavapipe the geometry stage shades each triangle once, where vertex
// pulling shades it at every corner and loses the post-transform cache
// (docs/BENCHMARKS.md); on GPUs geometry shaders are often slow paths, so
// pulling is kept there.
FlatStrategy resolve(FlatStrategy requested, const vk::Context& context) {
  if (requested != FlatStrategy::Automatic) return requested;
  return context.isCpuDevice() && context.geometryShaderEnabled() ? FlatStrategy::GeometryStage
                                                                  : FlatStrategy::VertexPulling;
}

vk::CommandPool makeCommandPool(const vk::Context& context) {
  VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  info.queueFamilyIndex = context.queueFamily();
  VkCommandPool pool = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreateCommandPool(context.device(), &info, nullptr, &pool));
  return vk::CommandPool(context.device(), pool);
}

int checkedFramesInFlight(int count) {
  if (count < 1 || count > kMaxFramesInFlight)
    throw InputError("<renderer options>", "framesInFlight", std::to_string(count),
                     "must be in [1, " + std::to_string(kMaxFramesInFlight) + "]");
  return count;
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(const RendererOptions& options)
      : context({options.validation, options.device, options.printDevice,
                 options.onValidationMessage, geometryShaderWanted(options.flatStrategy),
                 options.instanceExtensions, options.canPresent}),
        flatStrategy(resolve(options.flatStrategy, context)),
        // The geometry stage wherever the device has it: flat textured surfaces
        // always use it.
        pipelines(context, context.geometryShaderEnabled()),
        surfaces(context, pipelines.surfaceSetLayout(),
                 options.maxAnisotropy > 0.0f ? options.maxAnisotropy
                                              : (context.isCpuDevice() ? 1.0f : 8.0f)),
        commandPool(makeCommandPool(context)),
        descriptors(context.device()),
        meshes(context, descriptors, pipelines.meshSetLayout()) {
    if (options.keepAllocatorMemory) keepAllocatorMemory();
    const int count = checkedFramesInFlight(options.framesInFlight);
    const VkDeviceSize alignment = context.properties().limits.minUniformBufferOffsetAlignment;
    objectStride = (sizeof(gpu::ObjectData) + alignment - 1) / alignment * alignment;
    ring = render::FrameRing<render::FrameSlot>(render::makeFrameSlots(
        context, commandPool.get(), descriptors, pipelines.frameSetLayout(), count));
  }

  ~Impl() {
    if (context.device() != VK_NULL_HANDLE) vkDeviceWaitIdle(context.device());
  }

  void checkSettings(const RenderSettings& settings) const {
    const int limit = static_cast<int>(context.properties().limits.maxImageDimension2D);
    if (settings.width < 1 || settings.width > limit)
      throw InputError("<render settings>", "width", std::to_string(settings.width),
                       "must be in [1, " + std::to_string(limit) + "] on " + context.deviceName());
    if (settings.height < 1 || settings.height > limit)
      throw InputError("<render settings>", "height", std::to_string(settings.height),
                       "must be in [1, " + std::to_string(limit) + "] on " + context.deviceName());
    if (settings.samples != 1 && settings.samples != 4)
      throw InputError("<render settings>", "samples", std::to_string(settings.samples),
                       "must be 1 or 4");
    const VkPhysicalDeviceLimits& limits = context.properties().limits;
    const VkSampleCountFlags counts =
        limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
    if ((counts & static_cast<VkSampleCountFlags>(settings.samples)) == 0)
      throw DeviceError(std::to_string(settings.samples) +
                        " samples per pixel are not supported by " + context.deviceName());
  }

  // Records and submits one frame into a free slot; returns at once. Everything
  // the frame needs from `scene` is copied or held here, so the caller may
  // change the scene straight away.
  std::uint64_t submit(const Scene& scene, const RenderSettings& settings, bool readback,
                       const detail::SubmitHooks* hooks) {
    // 1. Settings and scene (each mesh's vertex data only the first time it is
    // seen).
    checkSettings(settings);
    meshes.validate(scene, "<scene>");
    render::FrameSlot& slot = ring.acquire();
    slot.meshesInUse.clear();
    slot.surfacesInUse.clear();
    meshes.sweep();
    surfaces.sweep();
    FrameStats stats;
    render::ensureTarget(context, slot.target, settings);
    render::ensureObjectCapacity(context, slot, scene.objects.size(), objectStride);
    for (const Object& object : scene.objects)
      if (object.mesh && !object.mesh->indices.empty()) meshes.upload(object.mesh);

    // 2. Frame uniforms: projection and the lights in eye space.
    const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
    const render::FrameUniforms frame = render::packFrame(scene, aspect);
    slot.frameBuffer.write(&frame.data, sizeof(frame.data));

    // 3. The draw list: keys, opaque in scene order, then translucent back to
    // front.
    const render::DrawListSettings listSettings{
        settings.method, render::vulkanFormat(settings.format),
        static_cast<pipeline::Samples>(settings.samples), flatStrategy, settings.cullHiddenFaces};
    const render::DrawList list =
        render::buildDrawList(scene, scene.camera.view(), frame.lights, listSettings,
                              [this](const Mesh& mesh) { return meshes.at(mesh).shape; });

    // 4. Per draw: its object slot, its textures, its GPU mesh.
    auto* objects = static_cast<std::byte*>(slot.objectBuffer.mapped());
    std::vector<render::RecordedDraw> recorded(list.draws.size());
    for (std::size_t i = 0; i < list.draws.size(); ++i) {
      const render::Draw& draw = list.draws[i];
      const Object& object = scene.objects[draw.object];
      const render::GpuMesh* mesh = &meshes.at(*object.mesh);
      render::RecordedDraw& out = recorded[i];
      if (const std::shared_ptr<const SurfaceMaterial>& surface = object.material.surface) {
        if (draw.key.method == ShadingMethod::Flat && !context.geometryShaderEnabled())
          throw DeviceError(
              "flat shading of a textured surface needs geometry "
              "shaders, which " +
              context.deviceName() + " lacks (or FlatStrategy::VertexPulling)");
        texture::SurfaceCache::Uploads uploads;
        out.surfaceSet = surfaces.set(surface, uploads);
        stats.texturesUploaded += uploads.textures;
        stats.textureUploadMs += uploads.ms;
        slot.surfacesInUse.push_back(surface);
        mesh = &meshes.withSurfaceVertices(*object.mesh);
      }
      const gpu::ObjectData data = render::objectData(object, draw, frame.data);
      std::memcpy(objects + draw.object * objectStride, &data, sizeof(data));
      slot.meshesInUse.push_back(object.mesh);
      stats.triangles += mesh->indexCount / 3;
      stats.hiddenFacesCulled += draw.hiddenFacesCulled ? 1 : 0;
      out.objectOffset = static_cast<std::uint32_t>(draw.object * objectStride);
      out.meshSet = mesh->set.get();
      out.vertices = mesh->vertices.get();
      out.surfaceVertices = mesh->surfaceVertices.get();
      out.indices = mesh->indices.get();
      out.indexCount = mesh->indexCount;
      out.pulled = draw.key.method == ShadingMethod::Flat && !draw.key.inGeometryStage();
    }

    // 5. Pipelines for the variants this frame uses, built now if new; the
    // draws in order.
    std::vector<render::RecordedDraw> ordered;
    ordered.reserve(list.order.size());
    const auto compileStart = Clock::now();
    for (const std::uint32_t index : list.order) {
      bool created = false;
      ordered.push_back(recorded[index]);
      ordered.back().pipeline = pipelines.get(list.draws[index].key, &created);
      stats.pipelinesCreated += created ? 1 : 0;
    }
    stats.pipelineCreationMs = stats.pipelinesCreated ? msSince(compileStart) : 0.0;

    // 6. Record and submit.
    render::recordFrame({slot.commandBuffer, &slot.target, scene.background, pipelines.layout(),
                         slot.frameSet.get(), readback, hooks},
                        ordered);
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = slot.commandBuffer;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    if (hooks != nullptr) {
      submit.waitSemaphoreInfoCount = static_cast<std::uint32_t>(hooks->waits.size());
      submit.pWaitSemaphoreInfos = hooks->waits.data();
      submit.signalSemaphoreInfoCount = static_cast<std::uint32_t>(hooks->signals.size());
      submit.pSignalSemaphoreInfos = hooks->signals.data();
    }
    slot.submittedAt = Clock::now();
    FACET_VK_CHECK(vkQueueSubmit2(context.queue(), 1, &submit, slot.fence.get()));
    slot.stats = stats;
    slot.readback = readback;
    return ring.occupy(slot);
  }

  // Waits for the frame, reads its image into `out` when it was submitted with
  // read-back, and frees its slot.
  FrameStats collect(std::uint64_t id, Image* out) {
    render::FrameSlot& slot = ring.slotOf(id);
    render::waitForFrame(context.device(), slot);
    FrameStats stats = slot.stats;
    stats.gpuMs = msSince(slot.submittedAt);
    if (out != nullptr && slot.readback) {
      const auto readStart = Clock::now();
      render::readPixels(slot.target, *out);
      stats.readbackMs = msSince(readStart);
    }
    slot.meshesInUse.clear();
    slot.surfacesInUse.clear();
    last = stats;
    return stats;
  }

  void waitAll() {
    for (render::FrameSlot& slot : ring)
      if (slot.id != 0) collect(slot.id, nullptr);
  }

  // Members are destroyed in reverse order: the frame slots and meshes (whose
  // descriptor sets go back to their pools) before the descriptor allocator,
  // and all before the context.
  vk::Context context;
  FlatStrategy flatStrategy;  // resolved: never Automatic
  PipelineLibrary pipelines;
  texture::SurfaceCache surfaces;
  vk::CommandPool commandPool;
  render::DescriptorAllocator descriptors;
  render::GpuMeshCache meshes;
  render::FrameRing<render::FrameSlot> ring;
  VkDeviceSize objectStride = 0;
  FrameStats last;
};

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Image Renderer::render(const Scene& scene, const RenderSettings& settings) {
  Image image;
  impl_->collect(impl_->submit(scene, settings, true, nullptr), &image);
  return image;
}

FrameStats Renderer::renderOnly(const Scene& scene, const RenderSettings& settings) {
  return impl_->collect(impl_->submit(scene, settings, false, nullptr), nullptr);
}

FrameId Renderer::submit(const Scene& scene, const RenderSettings& settings) {
  return impl_->submit(scene, settings, true, nullptr);
}

Image Renderer::collect(FrameId frame) {
  Image image;
  impl_->collect(frame, &image);
  return image;
}

bool Renderer::hasFreeFrame() const {
  return impl_->ring.hasFree();
}

int Renderer::framesInFlight() const {
  return static_cast<int>(impl_->ring.size());
}

void Renderer::waitIdle() {
  impl_->waitAll();
}

const FrameStats& Renderer::lastFrameStats() const {
  return impl_->last;
}
FlatStrategy Renderer::flatStrategy() const {
  return impl_->flatStrategy;
}
std::string Renderer::deviceName() const {
  return impl_->context.deviceName();
}
std::uint64_t Renderer::validationMessageCount() const {
  return impl_->context.validationMessageCount();
}
int Renderer::cachedPipelineCount() const {
  return impl_->pipelines.size();
}
int Renderer::maxImageDimension() const {
  return static_cast<int>(impl_->context.properties().limits.maxImageDimension2D);
}

namespace detail {

const vk::Context& RendererAccess::context(const Renderer& renderer) {
  return renderer.impl_->context;
}

FrameId RendererAccess::submit(Renderer& renderer, const Scene& scene,
                               const RenderSettings& settings, bool readback,
                               const SubmitHooks& hooks) {
  return renderer.impl_->submit(scene, settings, readback, &hooks);
}

FrameStats RendererAccess::wait(Renderer& renderer, FrameId frame) {
  return renderer.impl_->collect(frame, nullptr);
}

}  // namespace detail

}  // namespace facet
