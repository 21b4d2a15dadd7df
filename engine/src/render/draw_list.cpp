// SPDX-License-Identifier: MIT
#include "render/draw_list.hpp"

#include <algorithm>
#include <cmath>

#include "fragment_packing.hpp"
#include "texture/surface_cache.hpp"

namespace facet::render {

MeshShape measureMesh(const Mesh& mesh) {
  MeshShape shape;
  shape.closedOutward = isClosedOutward(mesh);
  if (mesh.positions.empty()) return shape;
  glm::vec3 low = mesh.positions[0];
  glm::vec3 high = low;
  for (const glm::vec3& p : mesh.positions) {
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  shape.boundsCenter = 0.5f * (low + high);
  for (const glm::vec3& p : mesh.positions)
    shape.boundsRadius = std::max(shape.boundsRadius, glm::length(p - shape.boundsCenter));
  return shape;
}

bool hiddenFacesCulled(const Object& object, const MeshShape& mesh, const glm::mat4& modelView,
                       const Camera& camera) {
  if (!mesh.closedOutward || object.cull != CullMode::None || object.translucent()) return false;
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

namespace {

PipelineKey keyFor(const Scene& scene, const Object& object, const LightBits& lights,
                   const DrawListSettings& settings) {
  PipelineKey key;
  key.method = scene.methodFor(object, settings.method);
  key.lightCount = lights.count;
  key.lightKinds = lights.kinds;
  key.lightAttenuated = lights.attenuated;
  key.lightGltfFalloff = lights.gltfFalloff;
  key.sides = object.twoSided ? pipeline::Sides::Two : pipeline::Sides::One;
  const bool specular = object.material.hasSpecular() || (object.twoSided && object.backMaterial &&
                                                          object.backMaterial->hasSpecular());
  key.specular = specular ? pipeline::Specular::On : pipeline::Specular::Off;
  key.cullMode = object.cull;
  if (key.method == ShadingMethod::Gouraud) key.gouraudClamp = scene.gouraudClamp;
  key.blend = object.translucent() ? pipeline::Blend::Translucent : pipeline::Blend::Opaque;
  key.colorFormat = settings.colorFormat;
  key.samples = settings.samples;
  if (key.method == ShadingMethod::Flat && settings.flatStrategy == FlatStrategy::GeometryStage)
    key.flatAssembly = pipeline::FlatAssembly::GeometryStage;
  if (const SurfaceMaterial* surface = object.material.surface.get()) {
    // Flat textured surfaces always go through flat.geom (the renderer checks
    // the device has it).
    if (key.method == ShadingMethod::Flat) key.flatAssembly = pipeline::FlatAssembly::GeometryStage;
    key.surface = texture::surfaceFeatures(*surface);
    key.specular = pipeline::Specular::On;
  }
  if (key.method == ShadingMethod::Phong) {
    const gpu::PackingShape shape{key.lightCount,      key.lightKinds,
                                  key.lightAttenuated, key.lightGltfFalloff,
                                  key.twoSided(),      key.specular == pipeline::Specular::On};
    key.packedSlots = gpu::packedInterfaceSize(gpu::packedSlotCount(shape));
    if (key.surfaceDraw() && key.packedSlots > gpu::kMaxSurfacePackedSlots) key.packedSlots = 0;
  }
  return key;
}

}  // namespace

DrawList buildDrawList(const Scene& scene, const glm::mat4& view, const LightBits& lights,
                       const DrawListSettings& settings, const MeshShapeOf& shapeOf) {
  DrawList list;
  list.draws.reserve(scene.objects.size());
  std::vector<std::uint32_t> translucent;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    if (!object.mesh || object.mesh->indices.empty()) continue;
    Draw draw;
    draw.object = static_cast<std::uint32_t>(i);
    draw.modelView = view * object.model;
    draw.eyeDepth = (draw.modelView * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)).z;
    draw.key = keyFor(scene, object, lights, settings);
    if (settings.cullHiddenFaces &&
        hiddenFacesCulled(object, shapeOf(*object.mesh), draw.modelView, scene.camera)) {
      // A mirroring matrix turns the outward faces clockwise on screen: cull
      // the other side.
      draw.key.cullMode =
          glm::determinant(glm::mat3(draw.modelView)) < 0.0f ? CullMode::Front : CullMode::Back;
      draw.hiddenFacesCulled = true;
    }
    const auto index = static_cast<std::uint32_t>(list.draws.size());
    (draw.key.translucent() ? translucent : list.order).push_back(index);
    list.draws.push_back(draw);
  }
  // Farthest (most negative z) first; stable, so equal depths keep scene order.
  std::stable_sort(translucent.begin(), translucent.end(), [&](std::uint32_t a, std::uint32_t b) {
    return list.draws[a].eyeDepth < list.draws[b].eyeDepth;
  });
  list.order.insert(list.order.end(), translucent.begin(), translucent.end());
  return list;
}

}  // namespace facet::render
