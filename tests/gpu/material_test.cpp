// SHADING_MODEL.md, "Material": ambient, diffuse, specular, emission, shininess and alpha, for
// every method.
#include <algorithm>

#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

class MaterialTerms : public GpuTestWithParam<ShadingMethod> {
 protected:
  // A sphere lit by one light straight from the camera, so the centre has N = L = V.
  Scene frontLitSphere(const Material& material, const Light& light) {
    Scene scene;
    scene.camera.position = {0.0f, 0.0f, 3.0f};
    scene.lights.push_back(light);
    scene.objects.push_back(sphereObject(24, 12, material));
    return scene;
  }
  static Light onlyAmbient() {
    Light light = directionalLight({0, 0, 1});
    light.ambient = {0.5f, 0.5f, 0.5f, 1.0f};
    light.diffuse = light.specular = {0, 0, 0, 1};
    return light;
  }
  static Material blank() {
    Material m;
    m.ambient = m.diffuse = m.specular = m.emission = {0, 0, 0, 1};
    return m;
  }
};

TEST_P(MaterialTerms, AmbientIsKaTimesIa) {
  Material m = blank();
  m.ambient = {0.8f, 0.4f, 0.2f, 1.0f};
  const Image image = renderAndCompare(frontLitSphere(m, onlyAmbient()), 96, 96, GetParam());
  const Rgba8 p = pixel(image, 48, 48);  // 0.5 * k_a = (0.4, 0.2, 0.1)
  EXPECT_NEAR(p.r, 102, 1);
  EXPECT_NEAR(p.g, 51, 1);
  EXPECT_NEAR(p.b, 26, 1);
}

TEST_P(MaterialTerms, DiffuseIsKdTimesIdTimesCosine) {
  Material m = blank();
  m.diffuse = {0.6f, 0.4f, 0.2f, 1.0f};
  Light light = directionalLight({0, 0, 1});
  light.ambient = light.specular = {0, 0, 0, 1};
  const Image image = renderAndCompare(frontLitSphere(m, light), 96, 96, GetParam());
  const Rgba8 centre = pixel(image, 48, 48);
  EXPECT_NEAR(centre.r, 153, GetParam() == ShadingMethod::Flat ? 8 : 2);
  // Darker towards the rim (the cosine falls).
  EXPECT_LT(pixel(image, 48, 20).r, centre.r - 20);
}

TEST_P(MaterialTerms, SpecularIsKsTimesIsTimesHighlight) {
  Material m = blank();
  m.specular = {0.0f, 0.5f, 1.0f, 1.0f};
  m.shininess = 20.0f;
  Light light = directionalLight({0, 0, 1});
  light.ambient = light.diffuse = {0, 0, 0, 1};
  const Image image = renderAndCompare(frontLitSphere(m, light), 96, 96, GetParam());
  int peakG = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      EXPECT_EQ(pixel(image, x, y).r, 0);  // k_s.r = 0: no red anywhere
      peakG = std::max(peakG, pixel(image, x, y).g);
    }
  // The peak is k_s.g * I_s.g = 0.5 where N = H exactly: Phong finds it, the others come close
  // only where a vertex (Gouraud) or a face (flat) is aligned, and never exceed it.
  EXPECT_LE(peakG, 129);
  EXPECT_GE(peakG, GetParam() == ShadingMethod::Phong ? 126 : 60);
}

TEST_P(MaterialTerms, EmissionAddsItself) {
  Material m = blank();
  m.emission = {0.25f, 0.5f, 0.75f, 1.0f};
  Scene scene = frontLitSphere(m, onlyAmbient());
  scene.lights.clear();
  const Image image = renderAndCompare(scene, 64, 64, GetParam());
  const Rgba8 p = pixel(image, 32, 32);
  EXPECT_EQ(p.r, 64);
  EXPECT_EQ(p.g, 128);
  EXPECT_EQ(p.b, 191);
}

TEST_P(MaterialTerms, HigherShininessNarrowsTheHighlight) {
  auto litPixels = [&](float shininess) {
    Material m = blank();
    m.specular = {1, 1, 1, 1};
    m.shininess = shininess;
    Light light = directionalLight({0.3f, 0.3f, 1.0f});
    light.ambient = light.diffuse = {0, 0, 0, 1};
    const Image image = renderAndCompare(frontLitSphere(m, light), 96, 96, GetParam());
    long count = 0;
    for (int y = 0; y < 96; ++y)
      for (int x = 0; x < 96; ++x) count += pixel(image, x, y).r > 64 ? 1 : 0;
    return count;
  };
  const long wide = litPixels(5.0f);
  const long narrow = litPixels(80.0f);
  EXPECT_GT(wide, 2 * narrow);
  if (GetParam() == ShadingMethod::Phong) {
    EXPECT_GT(narrow, 0);  // Gouraud and flat may miss a narrow highlight altogether
  }
}

TEST_P(MaterialTerms, AlphaIsDiffuseAlpha) {
  Material m = blank();
  m.emission = {1, 1, 1, 1};
  m.diffuse = {0, 0, 0, 1.0f};
  Scene scene = frontLitSphere(m, onlyAmbient());
  scene.background = {0, 0, 0, 0};
  const Image opaque = renderAndCompare(scene, 64, 64, GetParam());
  EXPECT_EQ(pixel(opaque, 32, 32).a, 255);
  EXPECT_EQ(pixel(opaque, 0, 0).a, 0);
  scene.objects[0].material.diffuse.a = 0.4f;  // translucent: blended over alpha-0 background
  scene.objects[0].cull = CullMode::Back;      // one layer: a = 0.4 * 1 + 0 * 0.6
  const Image translucent = renderAndCompare(scene, 64, 64, GetParam());
  EXPECT_NEAR(pixel(translucent, 32, 32).a, 102, 1);
}

INSTANTIATE_TEST_SUITE_P(Methods, MaterialTerms, ::testing::ValuesIn(kAllMethods), methodName);

}  // namespace
}  // namespace facet::test
