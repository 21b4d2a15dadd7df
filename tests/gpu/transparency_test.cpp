// SHADING_MODEL.md, "Transparency": opaque first with depth writes; translucent objects sorted
// back to front, blended src-alpha / one-minus-src-alpha, depth test on, depth write off.
#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

Material glass(glm::vec3 colour, float alpha) {
  Material m;
  m.ambient = m.specular = {0, 0, 0, 1};
  m.diffuse = {0, 0, 0, alpha};
  m.emission = glm::vec4(colour, 1.0f);
  return m;
}

glm::mat4 facingCamera(float z, float x = 0.0f) {
  return glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.0f, z)), glm::radians(90.0f),
                     glm::vec3(1, 0, 0));
}

class Transparency : public GpuTestWithParam<ShadingMethod> {};

TEST_P(Transparency, TranslucentObjectsAreSortedBackToFront) {
  Scene scene;
  scene.camera.position = {0.0f, 0.0f, 4.0f};
  // Declared near first: drawing in declaration order would put red under green.
  scene.objects.push_back(planeObject(2.0f, 1, glass({1, 0, 0}, 0.5f), facingCamera(0.5f)));
  scene.objects.push_back(planeObject(2.0f, 1, glass({0, 1, 0}, 0.5f), facingCamera(-0.5f, 0.4f)));
  const Image image = renderAndCompare(scene, 96, 96, GetParam());
  // Overlap: green (far) first over black, then red: r = 0.5, g = 0.25.
  const Rgba8 overlap = pixel(image, 52, 48);
  EXPECT_NEAR(overlap.r, 128, 1);
  EXPECT_NEAR(overlap.g, 64, 1);
}

TEST_P(Transparency, OpaqueIsDrawnFirstAndSeenThroughGlass) {
  Scene scene;
  scene.camera.position = {0.0f, 0.0f, 4.0f};
  // The glass is declared before the opaque wall behind it.
  scene.objects.push_back(planeObject(2.0f, 1, glass({1, 0, 0}, 0.25f), facingCamera(0.5f)));
  scene.objects.push_back(planeObject(4.0f, 1, glass({0, 0, 1}, 1.0f), facingCamera(-1.0f)));
  const Image image = renderAndCompare(scene, 96, 96, GetParam());
  const Rgba8 through = pixel(image, 48, 48);
  EXPECT_NEAR(through.r, 64, 1);   // 0.25 red
  EXPECT_NEAR(through.b, 191, 1);  // 0.75 of the opaque blue behind
}

TEST_P(Transparency, TranslucentDoesNotWriteDepth) {
  Scene scene;
  scene.camera.position = {0.0f, 0.0f, 4.0f};
  // Two translucent planes crossing in an X, with the same origin: red is drawn first. On the
  // side where green lies behind red, depth writes would hide green; without them it blends.
  auto crossing = [](float degrees) {
    return glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 1, 0)) *
           facingCamera(0.0f);
  };
  scene.objects.push_back(planeObject(2.0f, 1, glass({1, 0, 0}, 0.5f), crossing(30.0f)));
  scene.objects.push_back(planeObject(2.0f, 1, glass({0, 1, 0}, 0.5f), crossing(-30.0f)));
  const Image image = renderAndCompare(scene, 96, 96, GetParam());
  for (int x : {28, 68}) {  // both sides of the crossing
    EXPECT_GT(pixel(image, x, 48).g, 100) << x;
    EXPECT_GT(pixel(image, x, 48).r, 50) << x;
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, Transparency, ::testing::ValuesIn(kAllMethods), methodName);

}  // namespace
}  // namespace facet::test
