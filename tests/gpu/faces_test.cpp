// SHADING_MODEL.md, "Faces": front faces are counter-clockwise in window space; cull none, back,
// front; two-sided lighting uses -N and the back material.
#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

class Faces : public GpuTestWithParam<ShadingMethod> {
 protected:
  // One triangle, counter-clockwise as seen from the camera at +Z.
  static Mesh counterClockwiseTriangle() {
    Mesh mesh;
    mesh.positions = {{-1.0f, -1.0f, 0.0f}, {1.0f, -1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    mesh.indices = {0, 1, 2};
    return mesh;
  }
  static Scene triangleScene(CullMode cull, bool flipWinding) {
    Scene scene;
    scene.camera.position = {0.0f, 0.0f, 3.0f};
    scene.lights.push_back(directionalLight({0.0f, 0.0f, 1.0f}));
    Mesh mesh = counterClockwiseTriangle();
    if (flipWinding) std::swap(mesh.indices[1], mesh.indices[2]);
    Material m;
    m.emission = {0.0f, 0.5f, 0.0f, 1.0f};
    scene.objects.push_back(meshObject(mesh, m));
    scene.objects[0].cull = cull;
    return scene;
  }
  bool centreDrawn(const Scene& scene) {
    return pixel(renderAndCompare(scene, 64, 64, GetParam()), 32, 36).g > 0;
  }
};

TEST_P(Faces, FrontFaceIsCounterClockwise) {
  EXPECT_TRUE(centreDrawn(triangleScene(CullMode::Back, false)));
  EXPECT_FALSE(centreDrawn(triangleScene(CullMode::Back, true)));
}

TEST_P(Faces, CullFrontDropsCounterClockwise) {
  EXPECT_FALSE(centreDrawn(triangleScene(CullMode::Front, false)));
  EXPECT_TRUE(centreDrawn(triangleScene(CullMode::Front, true)));
}

TEST_P(Faces, CullNoneDrawsBoth) {
  EXPECT_TRUE(centreDrawn(triangleScene(CullMode::None, false)));
  EXPECT_TRUE(centreDrawn(triangleScene(CullMode::None, true)));
}

// An open hemisphere's inside, lit from the camera: without two-sided lighting the inside is
// shaded with normals pointing away (dark); with it, with -N (lit) and the back material.
Scene openBowl(bool twoSided, bool backMaterial) {
  Scene scene;
  scene.camera.position = {0.0f, 2.5f, 2.5f};
  scene.lights.push_back(directionalLight({0.0f, 1.0f, 1.0f}));
  scene.lights[0].attachment = LightAttachment::Camera;
  scene.lights[0].position = {0.0f, 0.0f, 1.0f, 0.0f};
  Object sphere = sphereObject(24, 12);
  Mesh bowl = *sphere.mesh;
  // Keep only the lower half: triangles whose vertices all have y <= 0.
  std::vector<std::uint32_t> kept;
  for (std::size_t t = 0; t + 2 < bowl.indices.size(); t += 3) {
    bool lower = true;
    for (int k = 0; k < 3; ++k) lower = lower && bowl.positions[bowl.indices[t + k]].y <= 1e-6f;
    if (lower) kept.insert(kept.end(), bowl.indices.begin() + t, bowl.indices.begin() + t + 3);
  }
  bowl.indices = kept;
  Material m = lectureMaterial();
  m.shininess = 10.0f;
  scene.objects.push_back(meshObject(bowl, m));
  scene.objects[0].twoSided = twoSided;
  if (backMaterial) {
    Material back = m;
    back.diffuse = {0.1f, 0.2f, 0.9f, 1.0f};
    back.specular = {0.0f, 0.0f, 0.0f, 1.0f};
    scene.objects[0].backMaterial = back;
  }
  return scene;
}

TEST_P(Faces, TwoSidedLightingUsesTheNegatedNormal) {
  const Image oneSided = renderAndCompare(openBowl(false, false), 96, 96, GetParam());
  const Image twoSided = renderAndCompare(openBowl(true, false), 96, 96, GetParam());
  // The bowl's inside near the image centre: dark without, lit with two-sided lighting.
  EXPECT_LT(pixel(oneSided, 48, 48).r, 40);
  EXPECT_GT(pixel(twoSided, 48, 48).r, 100);
}

TEST_P(Faces, BackFacesUseTheBackMaterial) {
  const Image image = renderAndCompare(openBowl(true, true), 96, 96, GetParam());
  const Rgba8 inside = pixel(image, 48, 48);
  EXPECT_GT(inside.b, inside.r);  // the back material is blue, the front red
}

INSTANTIATE_TEST_SUITE_P(Methods, Faces, ::testing::ValuesIn(kAllMethods), methodName);

}  // namespace
}  // namespace facet::test
