// SHADING_MODEL.md, "Light": point, directional and spot lights, attenuation, per-light
// components, and the light limit.
#include <algorithm>

#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

Material matte() {
  Material m;
  m.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  m.diffuse = {1.0f, 1.0f, 1.0f, 1.0f};
  m.specular = {0.0f, 0.0f, 0.0f, 1.0f};
  return m;
}

// A 4 x 4 floor seen from above, lit from above: the ground truth of distance and angle rules.
Scene floorScene(const Light& light, int divisions = 16) {
  Scene scene;
  scene.camera.position = {0.0f, 5.0f, 0.001f};
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  scene.camera.up = {0.0f, 0.0f, -1.0f};
  scene.camera.fovYDegrees = 45.0f;
  scene.lights.push_back(light);
  scene.objects.push_back(planeObject(4.0f, divisions, matte()));
  return scene;
}

class LightKinds : public GpuTestWithParam<ShadingMethod> {};

TEST_P(LightKinds, PointLightFallsOffWithAngle) {
  const Image image =
      renderAndCompare(floorScene(pointLight({0.0f, 1.0f, 0.0f})), 96, 96, GetParam());
  EXPECT_GT(pixel(image, 48, 48).r, pixel(image, 48, 8).r + 40);
}

TEST_P(LightKinds, DirectionalLightIsUniformOnAPlane) {
  const Image image =
      renderAndCompare(floorScene(directionalLight({0.0f, 1.0f, 1.0f})), 96, 96, GetParam());
  const int expected = 180;  // cos 45 degrees * 255
  EXPECT_NEAR(pixel(image, 48, 48).r, expected, 1);
  EXPECT_NEAR(pixel(image, 20, 70).r, expected, 1);
}

TEST_P(LightKinds, SpotCutoffDarkensOutsideTheCone) {
  Light spot = pointLight({0.0f, 1.0f, 0.0f});
  spot.spotDirection = {0.0f, -1.0f, 0.0f};
  spot.spotCutoffDegrees = 30.0f;
  spot.ambient = {0, 0, 0, 1};
  const Image image = renderAndCompare(floorScene(spot, 32), 128, 128, GetParam());
  EXPECT_GT(pixel(image, 64, 64).r, 200);  // under the light
  EXPECT_EQ(pixel(image, 64, 10).r, 0);    // tan(30) = 0.58 < distance 1.6: outside the cone
}

TEST_P(LightKinds, SpotExponentNarrowsTheCone) {
  Light spot = pointLight({0.0f, 1.0f, 0.0f});
  spot.spotDirection = {0.0f, -1.0f, 0.0f};
  spot.spotCutoffDegrees = 80.0f;
  spot.spotExponent = 0.0f;
  const Image soft = renderAndCompare(floorScene(spot, 32), 128, 128, GetParam());
  spot.spotExponent = 40.0f;
  const Image sharp = renderAndCompare(floorScene(spot, 32), 128, 128, GetParam());
  if (GetParam() == ShadingMethod::Phong) {  // per fragment: cos 0 = 1 at the axis
    EXPECT_NEAR(pixel(soft, 64, 64).r, pixel(sharp, 64, 64).r, 3);
  }
  EXPECT_LT(pixel(sharp, 64, 40).r, pixel(soft, 64, 40).r - 30);
}

TEST_P(LightKinds, SpotCutoff180IsAPointLight) {
  Light spot = pointLight({0.3f, 1.0f, 0.2f});
  spot.spotDirection = {0.0f, -1.0f, 0.0f};
  spot.spotExponent = 50.0f;  // ignored: a cutoff of 180 means no cone at all
  spot.spotCutoffDegrees = 180.0f;
  const Image asSpot = renderAndCompare(floorScene(spot), 96, 96, GetParam());
  const Image asPoint = render(floorScene(pointLight({0.3f, 1.0f, 0.2f})), 96, 96, GetParam());
  EXPECT_EQ(asSpot.bytes, asPoint.bytes);
}

TEST_P(LightKinds, AttenuationIsOneOverQuadratic) {
  Light light = pointLight({0.0f, 1.0f, 0.0f});
  light.ambient = {0, 0, 0, 1};
  light.attenuation = {0.5f, 0.25f, 0.25f};  // at d = 1: 1 / 1 = 1
  const Image image = renderAndCompare(floorScene(light), 96, 96, GetParam());
  EXPECT_NEAR(pixel(image, 48, 48).r, 255, GetParam() == ShadingMethod::Flat ? 6 : 2);
  light.attenuation = {0.0f, 0.0f, 4.0f};  // at d = 1: 1/4
  const Image quarter = renderAndCompare(floorScene(light), 96, 96, GetParam());
  EXPECT_NEAR(pixel(quarter, 48, 48).r, 64, GetParam() == ShadingMethod::Flat ? 3 : 1);
}

TEST_P(LightKinds, PerLightComponentsAreIndependent) {
  Scene scene = lectureSphereScene(20);
  Light& light = scene.lights[0];
  light.ambient = {0.0f, 0.0f, 1.0f, 1.0f};
  light.diffuse = {1.0f, 0.0f, 0.0f, 1.0f};
  light.specular = {0.0f, 1.0f, 0.0f, 1.0f};
  const Image image = renderAndCompare(scene, 96, 96, GetParam());
  const Rgba8 centre = pixel(image, 48, 48);
  EXPECT_NEAR(centre.b, 26, 1);  // only the ambient reaches blue: 0.1 * 1
  EXPECT_GT(centre.r, 100);      // diffuse in red
}

TEST_P(LightKinds, SixteenLightsAddUp) {
  Scene scene;
  scene.camera.position = {0.0f, 0.0f, 3.0f};
  Material m = lectureMaterial();
  m.diffuse = {0.06f, 0.06f, 0.06f, 1.0f};
  m.ambient = {0, 0, 0, 1};
  m.shininess = 50.0f;
  for (int i = 0; i < kMaxLights; ++i) {
    const float angle = glm::radians(22.5f * static_cast<float>(i));
    Light light = pointLight({3.0f * std::cos(angle), 3.0f * std::sin(angle), 2.0f});
    if (i % 3 == 1) light = directionalLight({std::cos(angle), std::sin(angle), 1.0f});
    if (i % 3 == 2) {
      light.spotDirection = -glm::normalize(glm::vec3(light.position));
      light.spotCutoffDegrees = 40.0f;
      light.spotExponent = 4.0f;
    }
    light.ambient = {0, 0, 0, 1};
    scene.lights.push_back(light);
  }
  scene.objects.push_back(sphereObject(24, 12, m));
  const Image image = renderAndCompare(scene, 128, 128, GetParam());
  EXPECT_GT(pixel(image, 64, 64).r, 40);
}

INSTANTIATE_TEST_SUITE_P(Methods, LightKinds, ::testing::ValuesIn(kAllMethods), methodName);

TEST(LightLimit, MoreThanTheLimitIsRejected) {
  Scene scene = lectureSphereScene(8);
  scene.lights.assign(kMaxLights + 1, pointLight({1, 1, 1}));
  EXPECT_THROW(validateScene(scene, "test"), InputError);
  scene.lights.resize(kMaxLights);
  EXPECT_NO_THROW(validateScene(scene, "test"));
}

}  // namespace
}  // namespace facet::test
