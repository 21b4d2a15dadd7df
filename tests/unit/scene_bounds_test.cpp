// SPDX-License-Identifier: MIT
// Scene rules that depend on magnitudes: coordinates that would overflow float in a squared
// length are refused naming the field, and the camera rule is relative to the scene's size.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "facet/errors.hpp"
#include "facet/scene.hpp"

namespace facet {
namespace {

Scene sphereScene(float scale) {
  Scene scene;
  scene.camera.position = {0.0f, 0.0f, 3.0f * scale};
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  scene.camera.nearPlane = 0.1f * scale;
  scene.camera.farPlane = 100.0f * scale;
  Light light;
  light.position = {scale, scale, 2.0f * scale, 1.0f};
  scene.lights.push_back(light);
  Object object;
  object.shape.kind = ShapeKind::Sphere;
  object.shape.radius = scale;
  object.mesh = buildMesh(object.shape);
  scene.objects.push_back(object);
  return scene;
}

std::string refusal(const Scene& scene) {
  try {
    validateScene(scene, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneBounds, ACameraRuleRelativeToTheScenesSize) {
  EXPECT_EQ(refusal(sphereScene(1e-10f)), "");  // a scene of 3e-10 units
  EXPECT_EQ(refusal(sphereScene(1e6f)), "");
  Scene same = sphereScene(1e-10f);
  same.camera.target = same.camera.position;
  EXPECT_NE(refusal(same).find("camera.target"), std::string::npos) << refusal(same);
  Scene origin = sphereScene(1.0f);
  origin.camera.position = origin.camera.target = {0.0f, 0.0f, 0.0f};
  EXPECT_NE(refusal(origin).find("must differ from the camera position"), std::string::npos);
}

TEST(SceneBounds, CoordinatesThatOverflowASquaredLengthAreRefusedByField) {
  const std::string bound = "at most 1e18 in magnitude";
  Scene camera = sphereScene(1.0f);
  camera.camera.position.x = 1e19f;
  EXPECT_NE(refusal(camera).find("camera.position"), std::string::npos) << refusal(camera);
  EXPECT_NE(refusal(camera).find(bound), std::string::npos);

  Scene light = sphereScene(1.0f);
  light.lights[0].position.y = -1e20f;
  EXPECT_NE(refusal(light).find("lights[0].position"), std::string::npos) << refusal(light);

  Scene moved = sphereScene(1.0f);
  moved.objects[0].model[3].z = 1e19f;
  EXPECT_NE(refusal(moved).find("objects[0].matrix"), std::string::npos) << refusal(moved);
  EXPECT_NE(refusal(moved).find(bound), std::string::npos);

  Scene far = sphereScene(1.0f);
  auto mesh = std::make_shared<Mesh>(*far.objects[0].mesh);
  mesh->positions[5] = {3e30f, 0.0f, 0.0f};
  far.objects[0].mesh = mesh;
  EXPECT_NE(refusal(far).find("objects[0].mesh"), std::string::npos) << refusal(far);
  EXPECT_NE(refusal(far).find("vertex 5"), std::string::npos);

  Scene edge = sphereScene(1.0f);
  edge.camera.position = {1e18f, 0.0f, 0.0f};  // the bound itself is accepted
  EXPECT_EQ(refusal(edge).find(bound), std::string::npos);
}

}  // namespace
}  // namespace facet
