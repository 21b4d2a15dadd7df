// The picture does not depend on the scene's size: a uniform scale of everything (objects,
// camera, lights, near and far planes) from 1e-6 to 1e6 gives the same image, with every
// method. Before the normal matrix was normalised (by cbrt |det|) a scale of 1e6 shrank every
// normal below the zero-normal threshold and dropped every diffuse and specular term.
#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>

#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

Scene scaled(double factor) {
  const float s = static_cast<float>(factor);
  Scene scene;
  scene.camera.position = glm::vec3(0.5f, 0.8f, 3.0f) * s;
  scene.camera.target = glm::vec3(0.0f);
  scene.camera.nearPlane = 0.1f * s;
  scene.camera.farPlane = 20.0f * s;
  scene.lights.push_back(pointLight(glm::vec3(2.0f, 2.0f, 1.0f) * s));
  scene.lights.push_back(directionalLight({-1.0f, 0.5f, 1.0f}));
  scene.lights.back().diffuse = {0.3f, 0.3f, 0.3f, 1.0f};
  scene.objects.push_back(
      sphereObject(24, 12, lectureMaterial(), glm::scale(glm::mat4(1.0f), glm::vec3(s))));
  scene.objects.push_back(
      torusObject(0.6f, 0.2f, 24, 12, lectureMaterial(),
                  glm::scale(glm::mat4(1.0f), glm::vec3(s)) *
                      glm::translate(glm::mat4(1.0f), glm::vec3(0.9f, -0.4f, 0.6f))));
  return scene;
}

class ScaleInvariance : public GpuTestWithParam<ShadingMethod> {};

TEST_P(ScaleInvariance, AUniformScaleOfEverythingLeavesTheImage) {
  const Image unit = renderAndCompare(scaled(1.0), 128, 128, GetParam());
  for (double factor : {1e-6, 1e-3, 1e3, 1e6}) {
    SCOPED_TRACE(factor);
    const Image image = renderAndCompare(scaled(factor), 128, 128, GetParam());
    long far = 0;
    for (std::size_t i = 0; i < image.bytes.size(); ++i)
      far += std::abs(image.bytes[i] - unit.bytes[i]) > 2 ? 1 : 0;
    // Float rounding of the scaled positions may move a pixel's coverage at an edge; the shading
    // itself is the same.
    EXPECT_LE(far, static_cast<long>(image.bytes.size() / 200));
    EXPECT_GT(pixel(image, 64, 64).r, 60);  // still lit
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, ScaleInvariance, ::testing::ValuesIn(kAllMethods), methodName);

}  // namespace
}  // namespace facet::test
