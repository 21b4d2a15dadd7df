// Builds graphics pipelines on demand from a PipelineKey and keeps them. The shader set is
// compiled once per varying interface (shaders/CMakeLists.txt); the key picks the modules and
// its specialization constants pick the variant inside them.
#pragma once

#include <string>
#include <unordered_map>

#include "pipeline_key.hpp"
#include "vk/context.hpp"
#include "vk/handle.hpp"

namespace facet {

class PipelineLibrary {
 public:
  // `geometryStage`: also build flat.geom and let the shared resources reach that stage.
  PipelineLibrary(const vk::Context& context, bool geometryStage);

  // The pipeline for `key`, created on first use. `created` is set when it was built now.
  VkPipeline get(const PipelineKey& key, bool* created = nullptr);
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout frameSetLayout() const { return frameSetLayout_.get(); }
  VkDescriptorSetLayout meshSetLayout() const { return meshSetLayout_.get(); }
  VkDescriptorSetLayout surfaceSetLayout() const { return surfaceSetLayout_.get(); }
  int size() const { return static_cast<int>(pipelines_.size()); }
  // The stages that see the frame, object and push-constant data.
  VkShaderStageFlags sharedStages() const { return sharedStages_; }

 private:
  vk::Pipeline build(const PipelineKey& key);
  // The module compiled as `name` (facet_shaders/variants.h), created on first use.
  VkShaderModule module(const std::string& name);

  const vk::Context& context_;
  VkShaderStageFlags sharedStages_;
  std::unordered_map<std::string, vk::ShaderModule> modules_;
  vk::DescriptorSetLayout frameSetLayout_;  // set 0: frame uniforms, object storage buffer
  vk::DescriptorSetLayout meshSetLayout_;   // set 1: vertex and index storage buffers
  // set 2: the five textures of a surface material (shaders/surface.glsl), fragment stage
  vk::DescriptorSetLayout surfaceSetLayout_;
  vk::PipelineLayout layout_;
  vk::PipelineCache cache_;
  std::unordered_map<PipelineKey, vk::Pipeline, PipelineKeyHash> pipelines_;
};

}  // namespace facet
