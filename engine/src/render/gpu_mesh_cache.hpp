// SPDX-License-Identifier: MIT
// The GPU copies of the scene's meshes, made once per Mesh and kept while
// anyone holds the mesh: vertex and index buffers, the descriptor set that
// points the vertex shader at them, the surface vertex stream (made on a mesh's
// first textured draw) and the mesh's shape for the culling of hidden faces.
// Keyed by the Mesh's address, checked against a weak_ptr so that a reused
// address is never stale. The cache also validates: each mesh's data is checked
// once, by its MeshValidator, before it can be uploaded.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>

#include "facet/scene.hpp"
#include "render/descriptor_allocator.hpp"
#include "render/draw_list.hpp"
#include "render/mesh_validator.hpp"
#include "vk/context.hpp"
#include "vk/resources.hpp"

namespace facet::render {

struct GpuMesh {
  std::weak_ptr<const Mesh> source;  // detects a freed mesh whose address was reused
  vk::Buffer vertices;               // gpu::Vertex per position
  vk::Buffer indices;
  std::uint32_t indexCount = 0;
  DescriptorSet set;           // set 1: the vertex and index storage buffers
  vk::Buffer surfaceVertices;  // gpu::SurfaceVertex per vertex, made on the
                               // first surface draw
  MeshShape shape;             // measured once, at upload
};

class GpuMeshCache {
 public:
  // `allocator` must outlive the cache.
  GpuMeshCache(const vk::Context& context, DescriptorAllocator& allocator,
               VkDescriptorSetLayout meshSetLayout)
      : context_(context), allocator_(allocator), meshSetLayout_(meshSetLayout) {}

  // validateScene(scene, source), reading only the meshes not validated before.
  void validate(const Scene& scene, const std::string& source) {
    validator_.validate(scene, source);
  }
  // The GPU copy of `mesh`, uploaded now if new. The mesh must have been
  // validated.
  const GpuMesh& upload(const std::shared_ptr<const Mesh>& mesh);
  // The mesh's GPU copy; it must have been uploaded.
  const GpuMesh& at(const Mesh& mesh) const { return meshes_.at(&mesh); }
  // Makes the surface vertex stream of an uploaded mesh if it has none yet.
  // Throws InputError when a surface attribute has neither none nor one value
  // per position.
  const GpuMesh& withSurfaceVertices(const Mesh& mesh);
  // Frees the copies (and forgets the validation) of meshes nobody holds any
  // more.
  void sweep();

  const MeshValidator& validator() const { return validator_; }

 private:
  const vk::Context& context_;
  DescriptorAllocator& allocator_;
  VkDescriptorSetLayout meshSetLayout_;
  MeshValidator validator_;
  std::unordered_map<const Mesh*, GpuMesh> meshes_;
};

}  // namespace facet::render
