// SPDX-License-Identifier: MIT
#include "render/object_data.hpp"

#include <optional>

#include "fragment_packing.hpp"
#include "geometry/normal_matrix.hpp"

namespace facet::render {
namespace {

// The material a surface draw's lighting loop multiplies per fragment (Phong):
// the products k * I become the light's own colours, the constant term the
// ambient sum (surface.glsl).
gpu::MaterialData unitMaterial() {
  const glm::vec4 one(1.0f);
  return {one, one, one, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec4(0.0f)};
}

// Gouraud's and Flat's lighting of a surface: the factors' values, emission
// added per fragment.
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

}  // namespace

gpu::MaterialData toGpu(const Material& m) {
  return {m.ambient, m.diffuse, m.specular, m.emission, glm::vec4(m.shininess, 0.0f, 0.0f, 0.0f)};
}

gpu::ObjectData objectData(const Object& object, const Draw& draw, const gpu::FrameData& frame) {
  const PipelineKey& key = draw.key;
  gpu::ObjectData data{};
  data.modelView = draw.modelView;
  // In double, scaled by cbrt |det| (geometry/normal_matrix.hpp).
  data.normalMatrix =
      glm::mat4(glm::mat3(geometry::normalMatrix(glm::dmat3(glm::dmat4(draw.modelView)))));
  const Material& back = object.backMaterial ? *object.backMaterial : object.material;
  data.front = toGpu(object.material);
  data.back = toGpu(back);
  if (const SurfaceMaterial* surface = object.material.surface.get()) {
    fillSurfaceData(*surface, data);
    if (key.method == ShadingMethod::Phong) {
      data.front = unitMaterial();
      data.back = unitMaterial();
    } else {
      data.front = splitMaterial(object.material);
      data.back = splitMaterial(back);
    }
  }
  if (key.method == ShadingMethod::Phong && key.packedSlots != 0) {
    const gpu::PackingShape shape{key.lightCount,      key.lightKinds,
                                  key.lightAttenuated, key.lightGltfFalloff,
                                  key.twoSided(),      key.specular == pipeline::Specular::On};
    gpu::packFragmentData(shape, frame, data);
  }
  return data;
}

}  // namespace facet::render
