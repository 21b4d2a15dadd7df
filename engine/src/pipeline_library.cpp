#include "pipeline_library.hpp"

#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "gpu_layout.hpp"
#include "vk/check.hpp"

#include "facet_shaders/variants.h"

namespace facet {
namespace {

vk::ShaderModule makeModule(VkDevice device, const std::uint32_t* code, std::size_t bytes) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = bytes;
  info.pCode = code;
  VkShaderModule module = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
  return vk::ShaderModule(device, module);
}

VkCullModeFlags vulkanCull(CullMode mode) {
  switch (mode) {
    case CullMode::None:
      return VK_CULL_MODE_NONE;
    case CullMode::Back:
      return VK_CULL_MODE_BACK_BIT;
    case CullMode::Front:
      return VK_CULL_MODE_FRONT_BIT;
  }
  return VK_CULL_MODE_NONE;
}

vk::DescriptorSetLayout makeSetLayout(VkDevice device,
                                      const std::vector<VkDescriptorSetLayoutBinding>& bindings) {
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = static_cast<std::uint32_t>(bindings.size());
  info.pBindings = bindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
  return vk::DescriptorSetLayout(device, layout);
}

}  // namespace

PipelineLibrary::PipelineLibrary(const vk::Context& context, bool geometryStage)
    : context_(context),
      sharedStages_(VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT |
                    (geometryStage ? VkShaderStageFlags{VK_SHADER_STAGE_GEOMETRY_BIT}
                                   : VkShaderStageFlags{0})) {
  VkDevice device = context.device();

  const VkShaderStageFlags both = sharedStages_;
  frameSetLayout_ =
      makeSetLayout(device, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, both, nullptr},
                             {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, both, nullptr}});
  meshSetLayout_ = makeSetLayout(
      device, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
               {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr}});

  std::vector<VkDescriptorSetLayoutBinding> textures;
  for (std::uint32_t b = 0; b < 5; ++b)
    textures.push_back(
        {b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
  surfaceSetLayout_ = makeSetLayout(device, textures);

  const std::array<VkDescriptorSetLayout, 3> sets = {frameSetLayout_.get(), meshSetLayout_.get(),
                                                     surfaceSetLayout_.get()};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = static_cast<std::uint32_t>(sets.size());
  layoutInfo.pSetLayouts = sets.data();
  VkPipelineLayout layout = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout));
  layout_ = vk::PipelineLayout(device, layout);

  VkPipelineCacheCreateInfo cacheInfo{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  VkPipelineCache cache = VK_NULL_HANDLE;
  FACET_VK_CHECK(vkCreatePipelineCache(device, &cacheInfo, nullptr, &cache));
  cache_ = vk::PipelineCache(device, cache);
}

VkPipeline PipelineLibrary::get(const PipelineKey& key, bool* created) {
  auto found = pipelines_.find(key);
  if (created) *created = found == pipelines_.end();
  if (found != pipelines_.end()) return found->second.get();
  return pipelines_.emplace(key, build(key)).first->second.get();
}

VkShaderModule PipelineLibrary::module(const std::string& name) {
  auto found = modules_.find(name);
  if (found != modules_.end()) return found->second.get();
  for (const shaders::Variant& variant : shaders::kVariants)
    if (name == variant.name)
      return modules_.emplace(name, makeModule(context_.device(), variant.code, variant.bytes))
          .first->second.get();
  throw std::logic_error("no shader module " + name);
}

vk::Pipeline PipelineLibrary::build(const PipelineKey& key) {
  const SpecializationData constants = key.specialization();
  const VkSpecializationInfo specialization = constants.info();

  // The modules of this key's interface (shaders/CMakeLists.txt names them).
  const std::string sided = key.twoSided() ? "1" : "0";
  const bool surface = key.surfaceDraw();
  const bool pull = key.method == ShadingMethod::Flat && !key.inGeometryStage();
  std::string vertexName;
  std::string fragmentName;
  std::string geometryName = "geom_flat_" + sided;
  if (surface) {
    // The surface modules (flat always through flat.geom: the renderer sees to it).
    switch (key.method) {
      case ShadingMethod::Flat:
        vertexName = "vert_flat_surface";
        fragmentName = "frag_flat_surface_" + sided;
        geometryName = "geom_flat_surface_" + sided;
        break;
      case ShadingMethod::Gouraud:
        vertexName = "vert_gouraud_surface_" + sided;
        fragmentName = "frag_gouraud_surface_" + sided;
        break;
      case ShadingMethod::Phong:
        vertexName = "vert_phong_surface_" + std::to_string(key.packedSlots);
        fragmentName = "frag_phong_surface_" + std::to_string(key.packedSlots);
        break;
    }
  } else {
    switch (key.method) {
      case ShadingMethod::Flat:
        vertexName = pull ? "vert_flat_pull_" + sided : "vert_flat";
        fragmentName = "frag_flat_" + sided;
        break;
      case ShadingMethod::Gouraud:
        vertexName = "vert_gouraud_" + sided;
        fragmentName = "frag_gouraud_" + sided;
        break;
      case ShadingMethod::Phong:
        vertexName = "vert_phong_" + std::to_string(key.packedSlots);
        fragmentName = "frag_phong_" + std::to_string(key.packedSlots);
        break;
    }
  }
  std::array<VkPipelineShaderStageCreateInfo, 3> stages{};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = module(vertexName);
  stages[0].pName = "main";
  stages[0].pSpecializationInfo = &specialization;
  stages[1] = stages[0];
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = module(fragmentName);
  if (key.inGeometryStage()) {
    stages[2] = stages[0];
    stages[2].stage = VK_SHADER_STAGE_GEOMETRY_BIT;
    stages[2].module = module(geometryName);
  }

  // Vertices come through attributes (gpu::Vertex), except where flat pulls its triangle from
  // storage buffers: attributes let lavapipe fetch only the vertices the indices name.
  // Surface draws add a second stream (gpu::SurfaceVertex) at locations 2-4.
  const std::array<VkVertexInputBindingDescription, 2> bindings = {{
      {0, sizeof(gpu::Vertex), VK_VERTEX_INPUT_RATE_VERTEX},
      {1, sizeof(gpu::SurfaceVertex), VK_VERTEX_INPUT_RATE_VERTEX},
  }};
  const std::array<VkVertexInputAttributeDescription, 5> attributes = {{
      {0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::Vertex, position)},
      {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::Vertex, normal)},
      {2, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::SurfaceVertex, texcoords)},
      {3, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::SurfaceVertex, color)},
      {4, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::SurfaceVertex, tangent)},
  }};
  VkPipelineVertexInputStateCreateInfo vertexInput{
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  if (!pull || surface) {
    vertexInput.vertexBindingDescriptionCount = surface ? 2u : 1u;
    vertexInput.pVertexBindingDescriptions = bindings.data();
    vertexInput.vertexAttributeDescriptionCount = surface ? 5u : 2u;
    vertexInput.pVertexAttributeDescriptions = attributes.data();
  }
  VkPipelineInputAssemblyStateCreateInfo assembly{
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;

  VkPipelineRasterizationStateCreateInfo raster{
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = vulkanCull(key.cullMode);
  // The viewport has a negative height (+Y up, as in OpenGL), which keeps the on-screen sense of
  // winding: counter-clockwise on screen is front, as SHADING_MODEL.md says.
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;

  VkPipelineMultisampleStateCreateInfo multisample{
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = static_cast<VkSampleCountFlagBits>(key.samples);

  VkPipelineDepthStencilStateCreateInfo depth{
      VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = key.translucent() ? VK_FALSE : VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;

  VkPipelineColorBlendAttachmentState attachment{};
  attachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                              VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  if (key.translucent()) {
    attachment.blendEnable = VK_TRUE;
    attachment.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    attachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    attachment.colorBlendOp = VK_BLEND_OP_ADD;
    attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    attachment.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  VkPipelineColorBlendStateCreateInfo blend{
      VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 1;
  blend.pAttachments = &attachment;

  const std::array<VkDynamicState, 2> dynamicStates = {VK_DYNAMIC_STATE_VIEWPORT,
                                                       VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = static_cast<std::uint32_t>(dynamicStates.size());
  dynamic.pDynamicStates = dynamicStates.data();

  const VkFormat colorFormat = key.colorFormat;
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachmentFormats = &colorFormat;
  rendering.depthAttachmentFormat = VK_FORMAT_D32_SFLOAT;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.stageCount = key.inGeometryStage() ? 3u : 2u;
  info.pStages = stages.data();
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout_.get();

  VkPipeline pipeline = VK_NULL_HANDLE;
  FACET_VK_CHECK(
      vkCreateGraphicsPipelines(context_.device(), cache_.get(), 1, &info, nullptr, &pipeline));
  return vk::Pipeline(context_.device(), pipeline);
}

}  // namespace facet
