// SPDX-License-Identifier: MIT
// The frame uniforms (engine/src/render/light_packing.hpp), without a device:
// the kinds packed two bits per light, the attenuation and falloff bits, and
// every light carried to eye space by its attachment, checked against the
// oracle's own view matrix.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "facet/scene.hpp"
#include "facet_oracle/transforms.hpp"
#include "render/light_packing.hpp"

namespace facet {
namespace {

Light directional(glm::vec3 from) {
  Light light;
  light.position = glm::vec4(from, 0.0f);
  return light;
}
Light point(glm::vec3 at) {
  Light light;
  light.position = glm::vec4(at, 1.0f);
  return light;
}
Light spot(glm::vec3 at, float cutoff) {
  Light light = point(at);
  light.spotCutoffDegrees = cutoff;
  return light;
}

// A camera off the axes, so that no eye-space coordinate equals its world one
// by accident.
Scene sceneWith(std::vector<Light> lights) {
  Scene scene;
  scene.camera.position = {2.0f, 1.0f, 3.0f};
  scene.camera.target = {0.0f, 0.5f, 0.0f};
  Object object;
  object.mesh = buildMesh(object.shape);
  object.model = glm::mat4(1.0f);
  object.model[3] = glm::vec4(0.5f, -1.0f, 0.25f, 1.0f);
  scene.objects.push_back(object);
  scene.lights = std::move(lights);
  return scene;
}

void expectNear(const glm::vec4& actual, const glm::dvec4& expected) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-5) << "component " << i;
}

TEST(RenderLightPacking, KindsAreTwoBitsPerLightInSceneOrder) {
  const Scene scene = sceneWith(
      {directional({0, 0, 1}), point({1, 2, 3}), spot({0, 1, 0}, 30.0f), point({0, 0, 0})});
  const render::FrameUniforms frame = render::packFrame(scene, 1.0f);
  EXPECT_EQ(frame.lights.count, 4u);
  // directional 0, point 1, spot 2, point 1
  EXPECT_EQ(frame.lights.kinds, (0u << 0) | (1u << 2) | (2u << 4) | (1u << 6));
}

TEST(RenderLightPacking, SixteenSpotsFillAllThirtyTwoBits) {
  const Scene scene = sceneWith(std::vector<Light>(kMaxLights, spot({0, 1, 0}, 45.0f)));
  const render::FrameUniforms frame = render::packFrame(scene, 1.0f);
  EXPECT_EQ(frame.lights.count, 16u);
  EXPECT_EQ(frame.lights.kinds, 0xAAAAAAAAu);
}

TEST(RenderLightPacking, AttenuationAndGltfFalloffBits) {
  Light plain = point({1, 1, 1});
  Light attenuated = point({1, 1, 1});
  attenuated.attenuation = {1.0f, 0.5f, 0.0f};
  Light gltf = point({1, 1, 1});
  gltf.falloff = LightFalloff::Gltf;
  gltf.range = 4.0f;
  const render::FrameUniforms frame =
      render::packFrame(sceneWith({plain, attenuated, gltf, attenuated}), 1.0f);
  EXPECT_EQ(frame.lights.attenuated, 0b1010u);
  EXPECT_EQ(frame.lights.gltfFalloff, 0b0100u);
  EXPECT_EQ(frame.data.lights[2].spotParams.z, 4.0f);
}

TEST(RenderLightPacking, EveryAttachmentReachesEyeSpace) {
  Light world = point({1.0f, 2.0f, -1.0f});
  Light camera = point({0.5f, 0.0f, -2.0f});
  camera.attachment = LightAttachment::Camera;
  Light node = point({0.0f, 1.0f, 0.0f});
  node.attachment = LightAttachment::Node;
  node.node = 0;
  Light sun = directional({1.0f, 1.0f, 0.0f});
  const Scene scene = sceneWith({world, camera, node, sun});
  const render::FrameUniforms frame = render::packFrame(scene, 1.5f);

  const glm::dmat4 view = oracle::viewMatrix(scene.camera);
  expectNear(frame.data.lights[0].position, view * glm::dvec4(1.0, 2.0, -1.0, 1.0));
  expectNear(frame.data.lights[1].position, glm::dvec4(0.5, 0.0, -2.0, 1.0));
  expectNear(frame.data.lights[2].position,
             view * oracle::toDouble(scene.objects[0].model) * glm::dvec4(0.0, 1.0, 0.0, 1.0));
  // A directional light arrives normalised, w = 0.
  const glm::dvec3 sunEye = glm::dmat3(view) * glm::dvec3(1.0, 1.0, 0.0);
  expectNear(frame.data.lights[3].position, glm::dvec4(sunEye / glm::length(sunEye), 0.0));
}

TEST(RenderLightPacking, SpotAxisAndCutoffs) {
  Light wide = spot({0, 2, 0}, 90.0f);
  wide.attachment = LightAttachment::Camera;
  wide.spotDirection = {0.0f, -2.0f, 0.0f};
  Light narrow = spot({0, 2, 0}, 30.0f);
  narrow.attachment = LightAttachment::Camera;
  const render::FrameUniforms frame = render::packFrame(sceneWith({wide, narrow, point({})}), 1.0f);
  // cos(90 degrees) is exactly 0, so that dot(-L, s) = 0 is inside the cone.
  EXPECT_EQ(frame.data.lights[0].spot.w, 0.0f);
  EXPECT_NEAR(frame.data.lights[0].spot.y, -1.0f, 1e-6);  // the axis, normalised
  EXPECT_NEAR(frame.data.lights[1].spot.w, std::sqrt(3.0f) / 2.0f, 1e-6);
  EXPECT_NEAR(frame.data.lights[2].spot.w, -1.0f,
              1e-6);  // no cone: cos(180 degrees)
}

TEST(RenderLightPacking, ProjectionAndAmbient) {
  Scene scene = sceneWith({});
  scene.globalAmbient = {0.1f, 0.2f, 0.3f, 1.0f};
  const render::FrameUniforms frame = render::packFrame(scene, 2.0f);
  EXPECT_EQ(frame.lights.count, 0u);
  EXPECT_EQ(frame.data.globalAmbient, scene.globalAmbient);
  const glm::dmat4 expected = oracle::projectionMatrix(scene.camera, 2.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(frame.data.projection[c][r], expected[c][r], 1e-5);
}

}  // namespace
}  // namespace facet
