// SHADING_MODEL.md, "Spaces": lighting in eye space, normals by the normal matrix, and lights
// attached to the world, the camera or a node (the lecture's four cases of moving lights).
#include <glm/gtc/matrix_inverse.hpp>

#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

class Spaces : public GpuTestWithParam<ShadingMethod> {};

double meanDifference(const Image& a, const Image& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.bytes.size(); ++i)
    sum += std::abs(static_cast<int>(a.bytes[i]) - static_cast<int>(b.bytes[i]));
  return sum / static_cast<double>(a.bytes.size());
}

// A non-uniformly scaled sphere: the renderer must transform normals by the inverse transpose.
// Baking the scale into the vertices with inverse-transpose normals gives the same image; baking
// it with normals multiplied by the scale itself (the lecture's shortcut) does not.
TEST_P(Spaces, NormalMatrixIsTheInverseTransposeOfModelView) {
  if (GetParam() == ShadingMethod::Flat) GTEST_SKIP() << "flat shading uses no vertex normals";
  const glm::mat4 squash = glm::scale(glm::mat4(1.0f), glm::vec3(1.6f, 0.6f, 1.0f));
  Scene scene = lectureSphereScene(32);
  scene.lights[0].position = {-1.0f, 2.0f, 2.0f, 1.0f};
  scene.objects[0].model = squash;
  const Image scaled = renderAndCompare(scene, 128, 128, GetParam());

  const Mesh& sphere = *scene.objects[0].mesh;
  Mesh right = sphere, shortcut = sphere;
  const glm::mat3 inverseTranspose = glm::inverseTranspose(glm::mat3(squash));
  for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
    right.positions[i] = shortcut.positions[i] =
        glm::vec3(squash * glm::vec4(sphere.positions[i], 1));
    right.normals[i] = glm::normalize(inverseTranspose * sphere.normals[i]);
    shortcut.normals[i] = glm::normalize(glm::mat3(squash) * sphere.normals[i]);
  }
  scene.objects[0] = meshObject(right, lectureMaterial());
  const Image baked = render(scene, 128, 128, GetParam());
  scene.objects[0] = meshObject(shortcut, lectureMaterial());
  const Image wrong = render(scene, 128, 128, GetParam());
  EXPECT_LT(meanDifference(scaled, baked), 0.25);  // float rounding only
  EXPECT_GT(meanDifference(scaled, wrong), 1.0);
}

// Rotating the sphere by whole segments maps the mesh onto itself, so only the light decides
// whether the image changes.
glm::mat4 wholeSegmentTurn(int segments, int count) {
  return glm::rotate(
      glm::mat4(1.0f),
      glm::radians(360.0f * static_cast<float>(count) / static_cast<float>(segments)),
      glm::vec3(0, 1, 0));
}

// Case 1: the light moves with the object (attached to its node).
TEST_P(Spaces, LightMovesWithTheObject) {
  Scene scene = lectureSphereScene(16);
  scene.lights[0] = pointLight({2.0f, 1.0f, 2.0f}, LightAttachment::Node);
  scene.lights[0].node = 0;
  const Image before = renderAndCompare(scene, 96, 96, GetParam());
  scene.objects[0].model = wholeSegmentTurn(16, 3);
  const Image after = renderAndCompare(scene, 96, 96, GetParam());
  // The lit side turned with the sphere.
  EXPECT_GT(meanDifference(before, after), 2.0);
  scene.lights[0].attachment = LightAttachment::World;
  scene.lights[0].position =
      glm::vec4(glm::vec3(wholeSegmentTurn(16, 3) * glm::vec4(2.0f, 1.0f, 2.0f, 1.0f)), 1.0f);
  const Image same = render(scene, 96, 96, GetParam());
  EXPECT_LT(meanDifference(after, same), 0.05);
}

// Case 2: the object is fixed and the light moves (in the world).
TEST_P(Spaces, ObjectFixedLightMoves) {
  Scene scene = lectureSphereScene(16);
  scene.lights[0] = pointLight({2.0f, 1.0f, 2.0f});
  const Image before = renderAndCompare(scene, 96, 96, GetParam());
  scene.lights[0].position = {-2.0f, 1.0f, 2.0f, 1.0f};
  const Image after = renderAndCompare(scene, 96, 96, GetParam());
  EXPECT_GT(meanDifference(before, after), 2.0);
  // Mirror symmetry: the highlight moved from the right half to the left.
  EXPECT_GT(pixel(before, 70, 40).r, pixel(before, 26, 40).r);
  EXPECT_GT(pixel(after, 26, 40).r, pixel(after, 70, 40).r);
}

// Case 3: the light is fixed and the object moves: a symmetric turn changes nothing.
TEST_P(Spaces, LightFixedObjectMoves) {
  Scene scene = lectureSphereScene(16);
  scene.lights[0] = pointLight({2.0f, 1.0f, 2.0f});
  const Image before = renderAndCompare(scene, 96, 96, GetParam());
  scene.objects[0].model = wholeSegmentTurn(16, 3);
  const Image after = renderAndCompare(scene, 96, 96, GetParam());
  EXPECT_LT(meanDifference(before, after), 0.05);
}

// Case 4: both move independently; and a light attached to the camera moves with the camera.
TEST_P(Spaces, LightAndObjectMoveIndependently) {
  Scene scene = lectureSphereScene(16);
  scene.lights[0] = pointLight({2.0f, 1.0f, 2.0f});
  scene.objects[0].model = glm::translate(wholeSegmentTurn(16, 2), glm::vec3(0.3f, 0.0f, 0.0f));
  scene.lights[0].position = {-1.0f, 2.0f, 1.5f, 1.0f};
  renderAndCompare(scene, 96, 96, GetParam());
}

TEST_P(Spaces, CameraLightMovesWithTheCamera) {
  Scene scene = lectureSphereScene(16);  // the light is attached to the camera
  const Image before = renderAndCompare(scene, 96, 96, GetParam());
  // Orbit the camera by whole segments: the sphere looks the same from there, and so does its
  // camera-attached lighting.
  const glm::mat4 turn = wholeSegmentTurn(16, 5);
  scene.camera.position = glm::vec3(turn * glm::vec4(scene.camera.position, 1.0f));
  const Image after = renderAndCompare(scene, 96, 96, GetParam());
  EXPECT_LT(meanDifference(before, after), 0.05);
  // A world-attached light stays behind when the camera orbits.
  scene.lights[0].attachment = LightAttachment::World;
  const Image world = renderAndCompare(scene, 96, 96, GetParam());
  EXPECT_GT(meanDifference(after, world), 2.0);
}

INSTANTIATE_TEST_SUITE_P(Methods, Spaces, ::testing::ValuesIn(kAllMethods), methodName);

}  // namespace
}  // namespace facet::test
