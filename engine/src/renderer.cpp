#include "facet/renderer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "facet/errors.hpp"
#include "fragment_packing.hpp"
#include "geometry/normal_matrix.hpp"
#include "gpu_layout.hpp"
#include "pipeline_library.hpp"
#include "renderer_internal.hpp"
#include "texture/surface_cache.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"
#include "vk/resources.hpp"

namespace facet {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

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

std::uint32_t bytesPerPixel(OutputFormat format) {
  return format == OutputFormat::Rgba32F ? 16u : 4u;
}

gpu::MaterialData toGpu(const Material& m) {
  return {m.ambient, m.diffuse, m.specular, m.emission, glm::vec4(m.shininess, 0.0f, 0.0f, 0.0f)};
}

std::uint32_t lightKind(const Light& light) {
  if (light.directional()) return 0;
  return light.spot() ? 2 : 1;
}

// The GPU copy of one Mesh, with the descriptor set that points the vertex shader at it.
struct GpuMesh {
  std::weak_ptr<const Mesh> source;  // detects a freed mesh whose address was reused
  vk::Buffer vertices;
  vk::Buffer indices;
  std::uint32_t indexCount = 0;
  VkDescriptorSet set = VK_NULL_HANDLE;
  // gpu::SurfaceVertex per vertex, made on the first surface draw of the mesh.
  vk::Buffer surfaceVertices;
  // isClosedOutward(mesh), checked once at upload, and a sphere around the positions: what the
  // automatic culling of hidden back faces needs (hiddenFacesCulled).
  bool closed = false;
  glm::vec3 boundsCenter{0.0f};
  float boundsRadius = 0.0f;
};

// Offscreen colour + depth targets and the host buffer the colour is copied into.
struct RenderTarget {
  int width = 0;
  int height = 0;
  OutputFormat format = OutputFormat::Rgba8;
  int samples = 1;
  vk::Image2D color;        // single-sampled: the image read back (the resolve target with MSAA)
  vk::Image2D depth;        // with `samples` samples
  vk::Image2D multisample;  // samples > 1: the colour drawn into, resolved into `color`
  vk::Buffer readback;
};

// Everything one frame in flight owns: while its fence is unsignalled nothing here may change.
struct FrameSlot {
  VkCommandBuffer commandBuffer = VK_NULL_HANDLE;  // freed with the pool
  vk::Fence fence;
  vk::Buffer frameBuffer;   // FrameData
  vk::Buffer objectBuffer;  // one ObjectData slot of objectStride bytes per scene object
  VkDescriptorSet frameSet = VK_NULL_HANDLE;
  RenderTarget target;
  // Keeps every mesh the frame draws alive (and its GPU copy out of the sweep) until it is done.
  std::vector<std::shared_ptr<const Mesh>> meshesInUse;
  // ... and every surface material (with its textures) it samples.
  std::vector<std::shared_ptr<const SurfaceMaterial>> surfacesInUse;
  FrameStats stats;
  Clock::time_point submittedAt;
  std::uint64_t id = 0;  // the frame it holds; 0 when free
  bool readback = false;
};

struct DrawItem {
  std::uint32_t objectIndex;
  const GpuMesh* mesh;
  PipelineKey key;
  VkDescriptorSet surfaceSet = VK_NULL_HANDLE;  // textured surfaces: set 2
};

// The material a surface draw's lighting loop multiplies per fragment (Phong): the products
// k * I become the light's own colours, the constant term the ambient sum (surface.glsl).
gpu::MaterialData unitMaterial() {
  const glm::vec4 one(1.0f);
  return {one, one, one, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec4(0.0f)};
}

// Gouraud's and Flat's lighting of a surface: the factors' values, emission added per fragment.
gpu::MaterialData splitMaterial(const Material& m) {
  gpu::MaterialData data = toGpu(m);
  data.emission = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  return data;
}

void fillSurfaceData(const SurfaceMaterial& s, gpu::ObjectData& data) {
  data.surface[0] = s.baseColorFactor;
  data.surface[1] = glm::vec4(s.emissiveFactor, s.alphaCutoff);
  data.surface[2] =
      glm::vec4(s.metallicFactor, s.roughnessFactor, s.normalScale, s.occlusionStrength);
  const std::optional<TextureBinding>* bindings[5] = {&s.baseColor, &s.metallicRoughness, &s.normal,
                                                      &s.occlusion, &s.emissive};
  for (int k = 0; k < 5; ++k) {
    glm::vec3 row0(1.0f, 0.0f, 0.0f);
    glm::vec3 row1(0.0f, 1.0f, 0.0f);
    float set = 0.0f;
    if (const std::optional<TextureBinding>& b = *bindings[k]; b) {
      b->transform.rows(row0, row1);
      set = b->texCoord == 1 ? 1.0f : 0.0f;
    }
    data.uvTransform[2 * k] = glm::vec4(row0, set);
    data.uvTransform[2 * k + 1] = glm::vec4(row1, 0.0f);
  }
}

// The surface stream of a mesh: absent attributes are 0 (texture coordinates, tangents) and 1
// (colour).
std::vector<gpu::SurfaceVertex> surfaceVertices(const Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  auto check = [&](std::size_t size, const char* field) {
    if (size != 0 && size != n)
      throw InputError("<mesh>", field, std::to_string(size),
                       "expected none or one per position (" + std::to_string(n) + ")");
  };
  check(mesh.texcoords0.size(), "texcoords0");
  check(mesh.texcoords1.size(), "texcoords1");
  check(mesh.colors.size(), "colors");
  check(mesh.tangents.size(), "tangents");
  std::vector<gpu::SurfaceVertex> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec2 uv0 = mesh.texcoords0.empty() ? glm::vec2(0.0f) : mesh.texcoords0[i];
    const glm::vec2 uv1 = mesh.texcoords1.empty() ? glm::vec2(0.0f) : mesh.texcoords1[i];
    out[i].texcoords = glm::vec4(uv0, uv1);
    out[i].color = mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[i];
    out[i].tangent = mesh.tangents.empty() ? glm::vec4(0.0f) : mesh.tangents[i];
  }
  return out;
}

// True when none of the object's back faces can be seen, so culling them leaves every pixel as
// it is: the mesh is closed with outward winding, the object is opaque, and the whole bounding
// sphere lies beyond the near plane (so the camera is outside the mesh and nothing of it is
// clipped away). Every ray from the camera then meets a front face before any back face.
bool hiddenFacesCulled(const Object& object, const GpuMesh& mesh, const glm::mat4& modelView,
                       const Camera& camera) {
  if (!mesh.closed || object.cull != CullMode::None || object.translucent()) return false;
  // A masked surface has holes through which its back faces show.
  if (object.material.surface && object.material.surface->alphaMode == AlphaMode::Mask)
    return false;
  const glm::mat3 linear(modelView);
  const float scale =
      std::max({glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])});
  const glm::vec4 center = modelView * glm::vec4(mesh.boundsCenter, 1.0f);
  const float nearest = -center.z - mesh.boundsRadius * scale * 1.0001f;
  return std::isfinite(nearest) && nearest > camera.nearPlane * 1.0001f;
}

// The rasterizer's bins are freed and allocated again every frame: with glibc's defaults large
// blocks go back to the kernel (mmap threshold, heap trim) and are faulted in again next frame.
// Keep them in the process instead (docs/BENCHMARKS.md, "Allocator"). Once per process.
void keepAllocatorMemory() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
  });
#endif
}

}  // namespace

static vk::ContextOptions::Feature geometryShaderWanted(FlatStrategy strategy) {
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

// On lavapipe the geometry stage shades each triangle once, where vertex pulling shades it at
// every corner and loses the post-transform cache (docs/BENCHMARKS.md); on GPUs geometry shaders
// are often slow paths, so pulling is kept there.
static FlatStrategy resolve(FlatStrategy requested, const vk::Context& context) {
  if (requested != FlatStrategy::Automatic) return requested;
  return context.isCpuDevice() && context.geometryShaderEnabled() ? FlatStrategy::GeometryStage
                                                                  : FlatStrategy::VertexPulling;
}

struct Renderer::Impl {
  explicit Impl(const RendererOptions& options)
      : context({options.validation, options.device, options.printDevice,
                 options.onValidationMessage, geometryShaderWanted(options.flatStrategy),
                 options.instanceExtensions, options.canPresent}),
        flatStrategy(resolve(options.flatStrategy, context)),
        // The geometry stage wherever the device has it: flat textured surfaces always use it.
        pipelines(context, context.geometryShaderEnabled()),
        surfaces(context, pipelines.surfaceSetLayout(),
                 options.maxAnisotropy > 0.0f ? options.maxAnisotropy
                                              : (context.isCpuDevice() ? 1.0f : 8.0f)) {
    if (options.keepAllocatorMemory) keepAllocatorMemory();
    if (options.framesInFlight < 1 || options.framesInFlight > kMaxFramesInFlight)
      throw InputError("<renderer options>", "framesInFlight",
                       std::to_string(options.framesInFlight),
                       "must be in [1, " + std::to_string(kMaxFramesInFlight) + "]");
    VkDevice device = context.device();
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = context.queueFamily();
    VkCommandPool pool = VK_NULL_HANDLE;
    FACET_VK_CHECK(vkCreateCommandPool(device, &poolInfo, nullptr, &pool));
    commandPool = vk::CommandPool(device, pool);

    const VkDeviceSize alignment = context.properties().limits.minUniformBufferOffsetAlignment;
    objectStride = (sizeof(gpu::ObjectData) + alignment - 1) / alignment * alignment;
    slots.resize(static_cast<std::size_t>(options.framesInFlight));
    for (FrameSlot& slot : slots) {
      VkCommandBufferAllocateInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      cmdInfo.commandPool = pool;
      cmdInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      cmdInfo.commandBufferCount = 1;
      FACET_VK_CHECK(vkAllocateCommandBuffers(device, &cmdInfo, &slot.commandBuffer));
      VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      VkFence f = VK_NULL_HANDLE;
      FACET_VK_CHECK(vkCreateFence(device, &fenceInfo, nullptr, &f));
      slot.fence = vk::Fence(device, f);
      slot.frameBuffer =
          vk::Buffer(context, sizeof(gpu::FrameData), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
      slot.frameSet = allocateSet(pipelines.frameSetLayout());
    }
  }

  ~Impl() {
    if (context.device() != VK_NULL_HANDLE) vkDeviceWaitIdle(context.device());
  }

  VkDescriptorSet allocateSet(VkDescriptorSetLayout layout) {
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (descriptorPools.empty() || attempt == 1) {
        constexpr std::uint32_t kSetsPerPool = 64;
        const VkDescriptorPoolSize sizes[] = {
            {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kSetsPerPool},
            {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, kSetsPerPool},
            {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * kSetsPerPool}};
        VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
        info.maxSets = kSetsPerPool;
        info.poolSizeCount = 3;
        info.pPoolSizes = sizes;
        VkDescriptorPool pool = VK_NULL_HANDLE;
        FACET_VK_CHECK(vkCreateDescriptorPool(context.device(), &info, nullptr, &pool));
        descriptorPools.emplace_back(context.device(), pool);
      }
      VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
      info.descriptorPool = descriptorPools.back().get();
      info.descriptorSetCount = 1;
      info.pSetLayouts = &layout;
      VkDescriptorSet set = VK_NULL_HANDLE;
      const VkResult result = vkAllocateDescriptorSets(context.device(), &info, &set);
      if (result == VK_SUCCESS) return set;
      if (result != VK_ERROR_OUT_OF_POOL_MEMORY && result != VK_ERROR_FRAGMENTED_POOL)
        FACET_VK_CHECK(result);
    }
    throw VulkanError("vkAllocateDescriptorSets failed on a fresh pool");
  }

  // The object slot binding: a dynamic uniform buffer whose window is one ObjectData.
  void writeObjectSlot(const FrameSlot& slot) {
    VkDescriptorBufferInfo info{slot.objectBuffer.get(), 0, sizeof(gpu::ObjectData)};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = slot.frameSet;
    write.dstBinding = 1;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    write.pBufferInfo = &info;
    vkUpdateDescriptorSets(context.device(), 1, &write, 0, nullptr);
  }

  void writeStorage(VkDescriptorSet set, std::uint32_t binding, const vk::Buffer& buffer,
                    VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER) {
    VkDescriptorBufferInfo info{buffer.get(), 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set;
    write.dstBinding = binding;
    write.descriptorCount = 1;
    write.descriptorType = type;
    write.pBufferInfo = &info;
    vkUpdateDescriptorSets(context.device(), 1, &write, 0, nullptr);
  }

  const GpuMesh& upload(const std::shared_ptr<const Mesh>& mesh) {
    auto found = meshes.find(mesh.get());
    if (found != meshes.end() && !found->second.source.expired()) return found->second;
    if (found != meshes.end()) {
      vkFreeDescriptorSets(context.device(), poolOf(found->second.set), 1, &found->second.set);
      meshes.erase(found);
    }

    if (mesh->normals.size() != mesh->positions.size())
      throw InputError(
          "<mesh>", "normals", std::to_string(mesh->normals.size()),
          "expected one normal per position (" + std::to_string(mesh->positions.size()) + ")");
    for (std::uint32_t index : mesh->indices)
      if (index >= mesh->positions.size())
        throw InputError(
            "<mesh>", "indices", std::to_string(index),
            "index past the last vertex (" + std::to_string(mesh->positions.size()) + " vertices)");
    if (mesh->indices.size() % 3 != 0)
      throw InputError("<mesh>", "indices", std::to_string(mesh->indices.size()),
                       "count is not a multiple of 3");

    GpuMesh gpu;
    gpu.source = mesh;
    std::vector<gpu::Vertex> vertices(mesh->positions.size());
    for (std::size_t i = 0; i < vertices.size(); ++i)
      vertices[i] = {glm::vec4(mesh->positions[i], 1.0f), glm::vec4(mesh->normals[i], 0.0f)};
    const VkDeviceSize vertexBytes =
        std::max<VkDeviceSize>(vertices.size() * sizeof(gpu::Vertex), 32);
    const VkDeviceSize indexBytes = std::max<VkDeviceSize>(mesh->indices.size() * 4, 4);
    gpu.vertices =
        vk::Buffer(context, vertexBytes,
                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    gpu.indices = vk::Buffer(context, indexBytes,
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    if (!vertices.empty())
      gpu.vertices.write(vertices.data(), vertices.size() * sizeof(gpu::Vertex));
    if (!mesh->indices.empty()) gpu.indices.write(mesh->indices.data(), mesh->indices.size() * 4);
    gpu.indexCount = static_cast<std::uint32_t>(mesh->indices.size());
    gpu.closed = isClosedOutward(*mesh);
    if (!mesh->positions.empty()) {
      glm::vec3 low = mesh->positions[0];
      glm::vec3 high = low;
      for (const glm::vec3& p : mesh->positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
      }
      gpu.boundsCenter = 0.5f * (low + high);
      for (const glm::vec3& p : mesh->positions)
        gpu.boundsRadius = std::max(gpu.boundsRadius, glm::length(p - gpu.boundsCenter));
    }
    gpu.set = allocateSet(pipelines.meshSetLayout());
    setPools[gpu.set] = descriptorPools.back().get();
    writeStorage(gpu.set, 0, gpu.vertices);
    writeStorage(gpu.set, 1, gpu.indices);
    return meshes.emplace(mesh.get(), std::move(gpu)).first->second;
  }

  // Frees the GPU copies of meshes nobody holds any more (the frame that used them is done).
  void sweepMeshes() {
    for (auto it = meshes.begin(); it != meshes.end();) {
      if (it->second.source.expired()) {
        vkFreeDescriptorSets(context.device(), poolOf(it->second.set), 1, &it->second.set);
        it = meshes.erase(it);
      } else {
        ++it;
      }
    }
  }

  VkDescriptorPool poolOf(VkDescriptorSet set) {
    auto it = setPools.find(set);
    VkDescriptorPool pool = it->second;
    setPools.erase(it);
    return pool;
  }

  // Only called on a free slot, whose last frame is finished, so nothing waits here.
  void ensureTarget(FrameSlot& slot, const RenderSettings& settings) {
    RenderTarget& target = slot.target;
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
    target.color =
        vk::Image2D(context, w, h, format,
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                    VK_IMAGE_ASPECT_COLOR_BIT);
    target.depth = vk::Image2D(context, w, h, VK_FORMAT_D32_SFLOAT,
                               VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                               VK_IMAGE_ASPECT_DEPTH_BIT, samples);
    target.readback = vk::Buffer(context, VkDeviceSize{w} * h * bytesPerPixel(settings.format),
                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  }

  void ensureObjectCapacity(FrameSlot& slot, std::size_t count) {
    const VkDeviceSize needed = std::max<std::size_t>(count, 1) * objectStride;
    if (slot.objectBuffer.get() != VK_NULL_HANDLE && slot.objectBuffer.size() >= needed) return;
    slot.objectBuffer =
        vk::Buffer(context, std::max<VkDeviceSize>(needed, 2 * slot.objectBuffer.size()),
                   VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    writeStorage(slot.frameSet, 0, slot.frameBuffer, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
    writeObjectSlot(slot);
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

  FrameSlot* freeSlot() {
    for (FrameSlot& slot : slots)
      if (slot.id == 0) return &slot;
    return nullptr;
  }

  FrameSlot& slotOf(std::uint64_t id) {
    for (FrameSlot& slot : slots)
      if (slot.id == id && id != 0) return slot;
    throw std::logic_error("frame " + std::to_string(id) + " was never submitted or is collected");
  }

  // Records and submits one frame into a free slot; returns at once. Everything the frame needs
  // from `scene` is copied or held here, so the caller may change the scene straight away.
  std::uint64_t submit(const Scene& scene, const RenderSettings& settings, bool readback,
                       const detail::SubmitHooks* hooks) {
    checkSettings(settings);
    validateScene(scene, "<scene>");
    FrameSlot* free = freeSlot();
    if (free == nullptr)
      throw std::logic_error("all " + std::to_string(slots.size()) +
                             " frames in flight are uncollected; collect one first");
    FrameSlot& slot = *free;
    slot.meshesInUse.clear();
    slot.surfacesInUse.clear();
    sweepMeshes();
    surfaces.sweep();
    FrameStats stats;
    ensureTarget(slot, settings);
    ensureObjectCapacity(slot, scene.objects.size());

    // Frame uniforms: projection and the lights in eye space.
    const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
    const glm::mat4 view = scene.camera.view();
    gpu::FrameData frameData{};
    frameData.projection = scene.camera.projectionZeroToOne(aspect);
    frameData.globalAmbient = scene.globalAmbient;
    std::uint32_t lightKinds = 0;
    std::uint32_t lightAttenuated = 0;
    std::uint32_t lightGltfFalloff = 0;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
      const Light& light = scene.lights[i];
      const EyeSpaceLight eye = toEyeSpace(scene, light);
      gpu::LightData& l = frameData.lights[i];
      // A directional light's L is constant: normalised here, in double precision.
      l.position = eye.position.w == 0.0
                       ? glm::vec4(glm::vec3(glm::normalize(glm::dvec3(eye.position))), 0.0f)
                       : glm::vec4(eye.position);
      l.ambient = light.ambient;
      l.diffuse = light.diffuse;
      l.specular = light.specular;
      l.attenuation = glm::vec4(light.attenuation, 0.0f);
      const double cutoff = glm::radians(static_cast<double>(light.spotCutoffDegrees));
      // cos(90 degrees) is exactly 0, not 6e-17, so that dot(-L, s) = 0 is inside the cone.
      const double cosCutoff = light.spotCutoffDegrees == 90.0f ? 0.0 : std::cos(cutoff);
      l.spot = glm::vec4(glm::vec3(eye.spotDirection), static_cast<float>(cosCutoff));
      const double cosInner = std::cos(glm::radians(static_cast<double>(light.spotInnerDegrees)));
      l.spotParams = glm::vec4(light.spotExponent, static_cast<float>(cosInner), light.range, 0.0f);
      lightKinds |= lightKind(light) << (2 * i);
      if (light.attenuation != glm::vec3(1.0f, 0.0f, 0.0f)) lightAttenuated |= 1u << i;
      if (light.falloff == LightFalloff::Gltf) lightGltfFalloff |= 1u << i;
    }
    slot.frameBuffer.write(&frameData, sizeof(frameData));

    // Per-object data and the draw list: opaque in scene order, then translucent back to front.
    std::vector<DrawItem> opaque;
    std::vector<std::pair<float, DrawItem>> translucent;
    auto* objects = static_cast<std::byte*>(slot.objectBuffer.mapped());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const Object& object = scene.objects[i];
      if (!object.mesh || object.mesh->indices.empty()) continue;
      const glm::mat4 modelView = view * object.model;
      gpu::ObjectData data{};
      data.modelView = modelView;
      // In double, scaled by cbrt |det| (geometry/normal_matrix.hpp).
      data.normalMatrix =
          glm::mat4(glm::mat3(geometry::normalMatrix(glm::dmat3(glm::dmat4(modelView)))));
      data.front = toGpu(object.material);
      data.back = toGpu(object.backMaterial.value_or(object.material));

      PipelineKey key;
      key.method = scene.methodFor(object, settings.method);
      key.lightCount = static_cast<std::uint32_t>(scene.lights.size());
      key.lightKinds = lightKinds;
      key.lightAttenuated = lightAttenuated;
      key.lightGltfFalloff = lightGltfFalloff;
      key.sides = object.twoSided ? pipeline::Sides::Two : pipeline::Sides::One;
      key.specular = (object.material.hasSpecular() || (object.twoSided && object.backMaterial &&
                                                        object.backMaterial->hasSpecular()))
                         ? pipeline::Specular::On
                         : pipeline::Specular::Off;
      key.cullMode = object.cull;
      if (key.method == ShadingMethod::Gouraud) key.gouraudClamp = scene.gouraudClamp;
      key.blend = object.translucent() ? pipeline::Blend::Translucent : pipeline::Blend::Opaque;
      key.colorFormat = vulkanFormat(settings.format);
      key.samples = static_cast<pipeline::Samples>(settings.samples);
      if (key.method == ShadingMethod::Flat && flatStrategy == FlatStrategy::GeometryStage)
        key.flatAssembly = pipeline::FlatAssembly::GeometryStage;
      const GpuMesh& mesh = upload(object.mesh);
      const std::shared_ptr<const SurfaceMaterial>& surface = object.material.surface;
      VkDescriptorSet surfaceSet = VK_NULL_HANDLE;
      if (surface) {
        if (key.method == ShadingMethod::Flat) {
          if (!context.geometryShaderEnabled())
            throw DeviceError("flat shading of a textured surface needs geometry shaders, which " +
                              context.deviceName() + " lacks (or FlatStrategy::VertexPulling)");
          key.flatAssembly = pipeline::FlatAssembly::GeometryStage;
        }
        key.surface = texture::surfaceFeatures(*surface);
        key.specular = pipeline::Specular::On;
        fillSurfaceData(*surface, data);
        if (key.method == ShadingMethod::Phong) {
          data.front = unitMaterial();
          data.back = unitMaterial();
        } else {
          data.front = splitMaterial(object.material);
          data.back = splitMaterial(object.backMaterial.value_or(object.material));
        }
        texture::SurfaceCache::Uploads uploads;
        surfaceSet = surfaces.set(surface, uploads);
        stats.texturesUploaded += uploads.textures;
        stats.textureUploadMs += uploads.ms;
        slot.surfacesInUse.push_back(surface);
        GpuMesh& writable = meshes.at(object.mesh.get());
        if (writable.surfaceVertices.get() == VK_NULL_HANDLE) {
          const std::vector<gpu::SurfaceVertex> stream = surfaceVertices(*object.mesh);
          writable.surfaceVertices = vk::Buffer(
              context, std::max<VkDeviceSize>(stream.size() * sizeof(gpu::SurfaceVertex), 48),
              VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
          if (!stream.empty())
            writable.surfaceVertices.write(stream.data(), stream.size() * sizeof(stream[0]));
        }
      }
      if (settings.cullHiddenFaces && hiddenFacesCulled(object, mesh, modelView, scene.camera)) {
        // A mirroring matrix turns the outward faces clockwise on screen: cull the other side.
        key.cullMode =
            glm::determinant(glm::mat3(modelView)) < 0.0f ? CullMode::Front : CullMode::Back;
        ++stats.hiddenFacesCulled;
      }
      if (key.method == ShadingMethod::Phong) {
        const gpu::PackingShape shape{key.lightCount,      key.lightKinds,
                                      key.lightAttenuated, key.lightGltfFalloff,
                                      key.twoSided(),      key.specular == pipeline::Specular::On};
        key.packedSlots = gpu::packedInterfaceSize(gpu::packedSlotCount(shape));
        if (surface && key.packedSlots > gpu::kMaxSurfacePackedSlots) key.packedSlots = 0;
        if (key.packedSlots != 0) gpu::packFragmentData(shape, frameData, data);
      }
      std::memcpy(objects + i * objectStride, &data, sizeof(data));
      DrawItem item{static_cast<std::uint32_t>(i), &mesh, key, surfaceSet};
      slot.meshesInUse.push_back(object.mesh);
      stats.triangles += item.mesh->indexCount / 3;
      if (key.translucent())
        translucent.emplace_back((modelView * glm::vec4(0, 0, 0, 1)).z, item);
      else
        opaque.push_back(item);
    }
    std::stable_sort(translucent.begin(), translucent.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : translucent) opaque.push_back(entry.second);
    const std::vector<DrawItem>& draws = opaque;

    // Pipelines for the variants this frame uses, built now if new.
    std::vector<VkPipeline> drawPipelines(draws.size());
    const auto compileStart = Clock::now();
    for (std::size_t i = 0; i < draws.size(); ++i) {
      bool created = false;
      drawPipelines[i] = pipelines.get(draws[i].key, &created);
      stats.pipelinesCreated += created ? 1 : 0;
    }
    stats.pipelineCreationMs = stats.pipelinesCreated ? msSince(compileStart) : 0.0;

    record(slot, scene, settings, draws, drawPipelines, readback, hooks);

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
    slot.id = ++lastId;
    return slot.id;
  }

  // Waits for the frame, reads its image into `out` when it was submitted with read-back, and
  // frees its slot.
  FrameStats collect(std::uint64_t id, Image* out) {
    FrameSlot& slot = slotOf(id);
    VkFence f = slot.fence.get();
    const VkResult waited = vkWaitForFences(context.device(), 1, &f, VK_TRUE, UINT64_MAX);
    FACET_VK_CHECK(vkResetFences(context.device(), 1, &f));  // before a throw, for the next frame
    slot.id = 0;
    FACET_VK_CHECK(waited);
    FrameStats stats = slot.stats;
    stats.gpuMs = msSince(slot.submittedAt);
    if (out != nullptr && slot.readback) {
      const auto readStart = Clock::now();
      const RenderTarget& target = slot.target;
      out->width = target.width;
      out->height = target.height;
      out->format = target.format;
      const std::size_t values = static_cast<std::size_t>(target.width) * target.height * 4;
      // One copy from the mapped staging buffer into the caller's storage (assign does not
      // zero-fill first, as resize + memcpy would).
      if (target.format == OutputFormat::Rgba32F) {
        out->bytes.clear();
        const auto* first = static_cast<const float*>(target.readback.mapped());
        out->floats.assign(first, first + values);
      } else {
        out->floats.clear();
        const auto* first = static_cast<const std::uint8_t*>(target.readback.mapped());
        out->bytes.assign(first, first + values);
      }
      stats.readbackMs = msSince(readStart);
    }
    slot.meshesInUse.clear();
    slot.surfacesInUse.clear();
    last = stats;
    return stats;
  }

  void waitAll() {
    for (FrameSlot& slot : slots)
      if (slot.id != 0) collect(slot.id, nullptr);
  }

  void record(FrameSlot& slot, const Scene& scene, const RenderSettings& settings,
              const std::vector<DrawItem>& draws, const std::vector<VkPipeline>& drawPipelines,
              bool readback, const detail::SubmitHooks* hooks) {
    const RenderTarget& target = slot.target;
    VkCommandBuffer cmd = slot.commandBuffer;
    FACET_VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    FACET_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));

    // The slot's previous frame either copied the image out or (renderOnly) only wrote it.
    vk::imageBarrier(
        cmd, target.color.get(), VK_IMAGE_ASPECT_COLOR_BIT,
        VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
        VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
        VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
        VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT,
        VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    if (target.samples > 1) {
      vk::imageBarrier(
          cmd, target.multisample.get(), VK_IMAGE_ASPECT_COLOR_BIT,
          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT,
          VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    }
    vk::imageBarrier(
        cmd, target.depth.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
        VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);

    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.color.view();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {
        {scene.background.r, scene.background.g, scene.background.b, scene.background.a}};
    if (target.samples > 1) {
      // Drawn into the multisampled image, averaged into the single-sampled one at the end of
      // the pass; the samples themselves need not be stored.
      color.imageView = target.multisample.view();
      color.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
      color.resolveImageView = target.color.view();
      color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.depth.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {1.0f, 0};
    const VkExtent2D extent{static_cast<std::uint32_t>(settings.width),
                            static_cast<std::uint32_t>(settings.height)};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);

    // Negative height: NDC +Y up lands at the top row, as in OpenGL (SHADING_MODEL.md spaces).
    const VkViewport viewport{0.0f,
                              static_cast<float>(settings.height),
                              static_cast<float>(settings.width),
                              -static_cast<float>(settings.height),
                              0.0f,
                              1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);

    VkPipeline bound = VK_NULL_HANDLE;
    for (std::size_t i = 0; i < draws.size(); ++i) {
      const DrawItem& item = draws[i];
      if (drawPipelines[i] != bound) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, drawPipelines[i]);
        bound = drawPipelines[i];
      }
      const auto objectOffset = static_cast<std::uint32_t>(item.objectIndex * objectStride);
      const std::array<VkDescriptorSet, 3> sets = {slot.frameSet, item.mesh->set, item.surfaceSet};
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout(), 0,
                              item.surfaceSet != VK_NULL_HANDLE ? 3 : 2, sets.data(), 1,
                              &objectOffset);
      if (item.key.method == ShadingMethod::Flat && !item.key.inGeometryStage()) {
        // Flat pulls its whole triangle in the vertex shader: one invocation per corner.
        vkCmdDraw(cmd, item.mesh->indexCount, 1, 0, 0);
      } else {
        const VkBuffer vertexBuffer = item.mesh->vertices.get();
        const VkDeviceSize zero = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &zero);
        if (item.surfaceSet != VK_NULL_HANDLE) {
          const VkBuffer surfaceBuffer = item.mesh->surfaceVertices.get();
          vkCmdBindVertexBuffers(cmd, 1, 1, &surfaceBuffer, &zero);
        }
        vkCmdBindIndexBuffer(cmd, item.mesh->indices.get(), 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, item.mesh->indexCount, 1, 0, 0, 0);
      }
    }
    vkCmdEndRendering(cmd);

    const bool hooked = hooks != nullptr && hooks->afterRendering;
    if (readback || hooked) {
      vk::imageBarrier(cmd, target.color.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    }
    if (hooked) hooks->afterRendering(cmd, target.color.get(), extent);
    if (readback) vk::copyImageToHost(cmd, target.color.get(), extent, target.readback.get());
    FACET_VK_CHECK(vkEndCommandBuffer(cmd));
  }

  vk::Context context;
  FlatStrategy flatStrategy;  // resolved: never Automatic
  PipelineLibrary pipelines;
  texture::SurfaceCache surfaces;
  vk::CommandPool commandPool;
  std::vector<vk::DescriptorPool> descriptorPools;
  std::unordered_map<VkDescriptorSet, VkDescriptorPool> setPools;
  VkDeviceSize objectStride = 0;
  std::unordered_map<const Mesh*, GpuMesh> meshes;
  std::vector<FrameSlot> slots;  // after the pools and meshes: destroyed first
  std::uint64_t lastId = 0;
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
  for (const FrameSlot& slot : impl_->slots)
    if (slot.id == 0) return true;
  return false;
}

int Renderer::framesInFlight() const {
  return static_cast<int>(impl_->slots.size());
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
