// SPDX-License-Identifier: MIT
// The draw list (engine/src/render/draw_list.hpp), without a device: its order
// against the CPU reference's own (facet_oracle/draw_order.hpp, written
// separately from the engine), and the pipeline facts of each draw.
#include <algorithm>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/scene.hpp"
#include "facet_oracle/draw_order.hpp"
#include "render/draw_list.hpp"
#include "render/light_packing.hpp"

namespace facet {
namespace {

Object objectAt(glm::vec3 position, float alpha = 1.0f) {
  Object object;
  object.mesh = buildMesh(object.shape);
  object.model = glm::translate(glm::mat4(1.0f), position);
  object.material.diffuse.a = alpha;
  return object;
}

Scene sceneOf(std::vector<Object> objects) {
  Scene scene;
  scene.camera.position = {1.0f, 2.0f, 10.0f};
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  scene.lights.push_back(Light{});
  scene.objects = std::move(objects);
  return scene;
}

render::DrawList listOf(const Scene& scene, render::DrawListSettings settings = {}) {
  const render::FrameUniforms frame = render::packFrame(scene, 1.0f);
  return render::buildDrawList(scene, scene.camera.view(), frame.lights, settings,
                               [](const Mesh& mesh) { return render::measureMesh(mesh); });
}

// The objects in the order the draw list draws them.
std::vector<int> engineOrder(const Scene& scene) {
  const render::DrawList list = listOf(scene);
  std::vector<int> order;
  for (std::uint32_t index : list.order)
    order.push_back(static_cast<int>(list.draws[index].object));
  return order;
}

// The oracle's order, less the objects without triangles (which draw nothing
// there either).
std::vector<int> oracleOrder(const Scene& scene) {
  std::vector<int> order;
  for (int index : oracle::drawOrder(scene))
    if (!scene.objects[static_cast<std::size_t>(index)].mesh->indices.empty())
      order.push_back(index);
  return order;
}

void expectOracleOrder(const Scene& scene) {
  const std::vector<int> order = engineOrder(scene);
  EXPECT_EQ(order, oracleOrder(scene));
  EXPECT_EQ(order.size(),
            scene.objects.size() - static_cast<std::size_t>(std::count_if(
                                       scene.objects.begin(), scene.objects.end(),
                                       [](const Object& o) { return o.mesh->indices.empty(); })));
}

TEST(RenderDrawList, OpaqueObjectsKeepSceneOrder) {
  expectOracleOrder(sceneOf({objectAt({0, 0, -5}), objectAt({0, 0, 5}), objectAt({1, 0, 0})}));
}

TEST(RenderDrawList, TranslucentObjectsFollowBackToFront) {
  const Scene scene =
      sceneOf({objectAt({0, 0, 4}, 0.5f), objectAt({0, 0, 0}), objectAt({0, 0, -6}, 0.5f),
               objectAt({3, 0, 1}, 0.25f), objectAt({0, 1, 0})});
  expectOracleOrder(scene);
  // Opaque 1 and 4 in scene order, then translucent farthest first: -6, 1 (x =
  // 3), 4.
  EXPECT_EQ(engineOrder(scene), (std::vector<int>{1, 4, 2, 3, 0}));
}

TEST(RenderDrawList, EqualDepthsKeepSceneOrder) {
  // Three translucent objects at one point, and two more at another equal
  // depth.
  const Scene scene =
      sceneOf({objectAt({0, 0, 0}, 0.5f), objectAt({0, 0, 0}, 0.4f), objectAt({2, 0, -3}, 0.3f),
               objectAt({0, 0, 0}, 0.2f), objectAt({2, 0, -3}, 0.1f)});
  expectOracleOrder(scene);
  EXPECT_EQ(engineOrder(scene), (std::vector<int>{2, 4, 0, 1, 3}));
}

TEST(RenderDrawList, TwoSidedObjectIsTranslucentThroughItsBackMaterial) {
  Object backSeeThrough = objectAt({0, 0, 2});
  backSeeThrough.twoSided = true;
  backSeeThrough.backMaterial = Material{};
  backSeeThrough.backMaterial->diffuse.a = 0.5f;
  Object oneSided = objectAt({0, 0, -2});
  oneSided.backMaterial = backSeeThrough.backMaterial;  // not two-sided: the back never shows
  const Scene scene = sceneOf({backSeeThrough, oneSided, objectAt({0, 0, -4}, 0.5f)});
  expectOracleOrder(scene);
  const render::DrawList list = listOf(scene);
  EXPECT_TRUE(list.draws[0].key.translucent());
  EXPECT_TRUE(list.draws[0].key.twoSided());
  EXPECT_FALSE(list.draws[1].key.translucent());
  EXPECT_EQ(engineOrder(scene), (std::vector<int>{1, 2, 0}));
}

TEST(RenderDrawList, ObjectsWithoutTrianglesAreNotDrawn) {
  Object empty = objectAt({0, 0, 0}, 0.5f);
  empty.mesh = std::make_shared<const Mesh>();
  const Scene scene = sceneOf({objectAt({0, 0, 1}, 0.5f), empty, objectAt({0, 0, 0})});
  expectOracleOrder(scene);
  const render::DrawList list = listOf(scene);
  ASSERT_EQ(list.draws.size(), 2u);
  EXPECT_EQ(list.draws[1].object, 2u);
}

TEST(RenderDrawList, ManyMixedObjectsMatchTheOracle) {
  std::vector<Object> objects;
  for (int i = 0; i < 40; ++i) {
    const float z = static_cast<float>((i * 7) % 13) - 6.0f;  // repeats: ties among translucents
    objects.push_back(objectAt({static_cast<float>(i % 3), 0.0f, z}, i % 3 == 0 ? 1.0f : 0.5f));
  }
  expectOracleOrder(sceneOf(objects));
}

TEST(RenderDrawList, EyeDepthIsTheOriginsEyeSpaceZ) {
  const Scene scene = sceneOf({objectAt({0, 0, -5}, 0.5f)});
  const render::DrawList list = listOf(scene);
  const glm::vec4 eye = scene.camera.view() * scene.objects[0].model * glm::vec4(0, 0, 0, 1);
  EXPECT_FLOAT_EQ(list.draws[0].eyeDepth, eye.z);
  EXPECT_LT(list.draws[0].eyeDepth, 0.0f);
}

TEST(RenderDrawList, KeysCarryTheObjectsPipelineFacts) {
  Scene scene = sceneOf({objectAt({0, 0, 0}), objectAt({0, 0, 0}, 0.5f), objectAt({0, 0, 0})});
  scene.gouraudClamp = GouraudClamp::Vertex;
  scene.objects[0].method = ShadingMethod::Gouraud;
  scene.objects[1].method = ShadingMethod::Flat;
  scene.objects[2].material.specular = {0.5f, 0.5f, 0.5f, 1.0f};
  scene.objects[2].cull = CullMode::Front;
  render::DrawListSettings settings;
  settings.flatStrategy = FlatStrategy::GeometryStage;
  settings.colorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  settings.samples = pipeline::Samples::Four;
  const render::DrawList list = listOf(scene, settings);
  ASSERT_EQ(list.draws.size(), 3u);
  const PipelineKey& gouraud = list.draws[0].key;
  const PipelineKey& flat = list.draws[1].key;
  const PipelineKey& phong = list.draws[2].key;
  EXPECT_EQ(gouraud.method, ShadingMethod::Gouraud);
  EXPECT_EQ(gouraud.gouraudClamp, GouraudClamp::Vertex);
  EXPECT_EQ(gouraud.specular, pipeline::Specular::Off);
  EXPECT_EQ(flat.method, ShadingMethod::Flat);
  EXPECT_EQ(flat.gouraudClamp, GouraudClamp::Fragment);  // a Gouraud-only switch
  EXPECT_TRUE(flat.inGeometryStage());
  EXPECT_TRUE(flat.translucent());
  EXPECT_EQ(phong.method, ShadingMethod::Phong);
  EXPECT_FALSE(phong.inGeometryStage());
  EXPECT_EQ(phong.specular, pipeline::Specular::On);
  EXPECT_EQ(phong.cullMode, CullMode::Front);
  EXPECT_GT(phong.packedSlots, 0u);  // one plain light fits the flat inputs
  for (const render::Draw& draw : list.draws) {
    EXPECT_EQ(draw.key.lightCount, 1u);
    EXPECT_EQ(draw.key.colorFormat, VK_FORMAT_R32G32B32A32_SFLOAT);
    EXPECT_EQ(draw.key.samples, pipeline::Samples::Four);
  }
  settings.method = ShadingMethod::Phong;
  for (const render::Draw& draw : listOf(scene, settings).draws)
    EXPECT_EQ(draw.key.method, ShadingMethod::Phong);
}

TEST(RenderDrawList, HiddenBackFacesOfAClosedOpaqueMeshAreCulled) {
  Object mirrored = objectAt({2, 0, 0});
  mirrored.model = glm::scale(mirrored.model, glm::vec3(-1.0f, 1.0f, 1.0f));
  Object culledByUser = objectAt({-2, 0, 0});
  culledByUser.cull = CullMode::Front;
  const Scene scene =
      sceneOf({objectAt({0, 0, 0}), objectAt({0, 0, 3}, 0.5f), mirrored, culledByUser});
  const render::DrawList list = listOf(scene);
  EXPECT_TRUE(list.draws[0].hiddenFacesCulled);
  EXPECT_EQ(list.draws[0].key.cullMode, CullMode::Back);
  EXPECT_FALSE(list.draws[1].hiddenFacesCulled);  // translucent: its back faces show
  EXPECT_EQ(list.draws[1].key.cullMode, CullMode::None);
  EXPECT_TRUE(list.draws[2].hiddenFacesCulled);
  EXPECT_EQ(list.draws[2].key.cullMode,
            CullMode::Front);  // mirrored: outward is clockwise
  EXPECT_FALSE(list.draws[3].hiddenFacesCulled);
  EXPECT_EQ(list.draws[3].key.cullMode, CullMode::Front);

  render::DrawListSettings off;
  off.cullHiddenFaces = false;
  EXPECT_EQ(listOf(scene, off).draws[0].key.cullMode, CullMode::None);
}

}  // namespace
}  // namespace facet
