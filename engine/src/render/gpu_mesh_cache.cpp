// SPDX-License-Identifier: MIT
#include "render/gpu_mesh_cache.hpp"

#include <algorithm>
#include <cassert>
#include <vector>

#include "facet/errors.hpp"
#include "gpu_layout.hpp"

namespace facet::render {
namespace {

// The surface stream of a mesh: absent attributes are 0 (texture coordinates,
// tangents) and 1 (colour).
std::vector<gpu::SurfaceVertex> surfaceVertexStream(const Mesh& mesh) {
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

}  // namespace

const GpuMesh& GpuMeshCache::upload(const std::shared_ptr<const Mesh>& mesh) {
  auto found = meshes_.find(mesh.get());
  if (found != meshes_.end() && !found->second.source.expired()) return found->second;
  if (found != meshes_.end()) meshes_.erase(found);
  // The checks of validateScene (one normal per position, indices in range,
  // whole triangles) were made once, by the validator; they are not repeated
  // per upload.
  assert(validator_.validated(mesh.get()));

  GpuMesh gpu;
  gpu.source = mesh;
  std::vector<gpu::Vertex> vertices(mesh->positions.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    vertices[i] = {glm::vec4(mesh->positions[i], 1.0f), glm::vec4(mesh->normals[i], 0.0f)};
  const VkDeviceSize vertexBytes =
      std::max<VkDeviceSize>(vertices.size() * sizeof(gpu::Vertex), 32);
  const VkDeviceSize indexBytes = std::max<VkDeviceSize>(mesh->indices.size() * 4, 4);
  gpu.vertices = vk::Buffer(context_, vertexBytes,
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  gpu.indices = vk::Buffer(context_, indexBytes,
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  if (!vertices.empty()) gpu.vertices.write(vertices.data(), vertices.size() * sizeof(gpu::Vertex));
  if (!mesh->indices.empty()) gpu.indices.write(mesh->indices.data(), mesh->indices.size() * 4);
  gpu.indexCount = static_cast<std::uint32_t>(mesh->indices.size());
  gpu.shape = measureMesh(*mesh);
  gpu.set = allocator_.allocate(meshSetLayout_);
  const VkDevice device = context_.device();
  writeBufferDescriptor(device, gpu.set.get(), 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                        gpu.vertices.get());
  writeBufferDescriptor(device, gpu.set.get(), 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                        gpu.indices.get());
  return meshes_.emplace(mesh.get(), std::move(gpu)).first->second;
}

const GpuMesh& GpuMeshCache::withSurfaceVertices(const Mesh& mesh) {
  GpuMesh& gpu = meshes_.at(&mesh);
  if (gpu.surfaceVertices.get() != VK_NULL_HANDLE) return gpu;
  const std::vector<gpu::SurfaceVertex> stream = surfaceVertexStream(mesh);
  gpu.surfaceVertices =
      vk::Buffer(context_, std::max<VkDeviceSize>(stream.size() * sizeof(gpu::SurfaceVertex), 48),
                 VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  if (!stream.empty()) gpu.surfaceVertices.write(stream.data(), stream.size() * sizeof(stream[0]));
  return gpu;
}

void GpuMeshCache::sweep() {
  std::erase_if(meshes_, [](const auto& entry) { return entry.second.source.expired(); });
  validator_.sweep();
}

}  // namespace facet::render
