// SHADING_MODEL.md, "The equation": the global ambient, att and spot scaling the light's ambient
// term too, and the clamp of the sum.
#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

class Equation : public GpuTestWithParam<ShadingMethod> {};

Material ambientOnly() {
  Material m;
  m.ambient = {0.5f, 0.5f, 0.5f, 1.0f};
  m.diffuse = {0, 0, 0, 1};
  m.specular = {0, 0, 0, 1};
  return m;
}

TEST_P(Equation, GlobalAmbientIsKaTimesAScene) {
  Scene scene = lectureSphereScene(16);
  scene.lights.clear();
  scene.objects[0].material = ambientOnly();
  scene.globalAmbient = {0.2f, 0.4f, 0.8f, 1.0f};
  const Image image = renderAndCompare(scene, 64, 64, GetParam());
  const Rgba8 p = pixel(image, 32, 32);
  EXPECT_NEAR(p.r, 26, 1);  // 0.1 * 255 = 25.5: either rounding is right
  EXPECT_EQ(p.g, 51);
  EXPECT_EQ(p.b, 102);
}

TEST_P(Equation, AttenuationScalesTheLightsAmbientToo) {
  Scene scene = lectureSphereScene(48);
  scene.objects[0].material = ambientOnly();
  scene.lights[0].attenuation = {0.0f, 0.0f, 1.0f};
  scene.lights[0].position = {0.0f, 0.0f, -1.0f, 1.0f};  // eye space: 1 unit before the front
  const Image image = renderAndCompare(scene, 64, 64, GetParam());
  // Ambient 0.5 divided by d^2 with d ~ 1 at the front: about 0.5, and dimmer at the rim.
  EXPECT_NEAR(pixel(image, 32, 32).r, 128, GetParam() == ShadingMethod::Flat ? 12 : 3);
  EXPECT_LT(pixel(image, 32, 10).r, 110);
}

TEST_P(Equation, SpotScalesTheLightsAmbientToo) {
  Scene scene = lectureSphereScene(48);
  scene.objects[0].material = ambientOnly();
  Light& spot = scene.lights[0];
  spot.position = {0.0f, 0.0f, 0.0f, 1.0f};   // at the eye
  spot.spotDirection = {0.0f, 0.15f, -1.0f};  // aimed 8.5 degrees above the centre
  spot.spotCutoffDegrees = 10.0f;
  const Image image = renderAndCompare(scene, 96, 96, GetParam());
  EXPECT_EQ(pixel(image, 48, 80).r, 0);    // below the centre: outside the cone, no ambient
  EXPECT_GT(pixel(image, 48, 31).r, 100);  // on the spot axis
}

TEST_P(Equation, SumIsClampedToOne) {
  Scene scene = lectureSphereScene(16);
  scene.objects[0].material.emission = {0.9f, 0.9f, 0.9f, 1.0f};
  const Image image = renderAndCompare(scene, 64, 64, GetParam(), OutputFormat::Rgba32F);
  for (float v : image.floats) EXPECT_LE(v, 1.0f);
  EXPECT_FLOAT_EQ(image.floats[(32 * 64 + 32) * 4], 1.0f);
}

INSTANTIATE_TEST_SUITE_P(Methods, Equation, ::testing::ValuesIn(kAllMethods), methodName);

}  // namespace
}  // namespace facet::test
