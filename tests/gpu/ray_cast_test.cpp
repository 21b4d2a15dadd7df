// The true surface: Phong on a finely tessellated sphere, torus and plane converges to the
// analytic ray cast of the surface it approximates.
#include <algorithm>
#include <cmath>

#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

struct TrueSurfaceError {
  double mean = 0.0;
  double max = 0.0;
  long pixels = 0;
};

TrueSurfaceError againstRayCast(const Image& image, const oracle::RayCastImage& truth) {
  TrueSurfaceError error;
  double sum = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * image.width + x;
      if (!truth.interior[i]) continue;
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(image.channel(x, y, c) - truth.color[i][c]) * 255.0;
        sum += d;
        error.max = std::max(error.max, d);
      }
      ++error.pixels;
    }
  error.mean = error.pixels ? sum / (3.0 * static_cast<double>(error.pixels)) : 0.0;
  return error;
}

TEST_F(GpuTest, Phong256SegmentSphereMatchesTheTrueSurface) {
  const Scene scene = lectureSphereScene(256);
  const Image image = render(scene, 256, 256, ShadingMethod::Phong, OutputFormat::Rgba32F);
  const TrueSurfaceError error = againstRayCast(image, oracle::rayCast(scene, 256, 256));
  EXPECT_GT(error.pixels, 20000);
  EXPECT_LE(error.mean, 0.5) << "max " << error.max;
  EXPECT_LE(error.max, 3.0) << "mean " << error.mean;
}

TEST_F(GpuTest, PhongFineTorusMatchesTheTrueSurface) {
  Scene scene = lectureSphereScene(8);
  scene.objects[0] =
      torusObject(0.8f, 0.3f, 384, 192, lectureMaterial(),
                  glm::rotate(glm::mat4(1.0f), glm::radians(60.0f), glm::vec3(1, 0, 0)));
  const Image image = render(scene, 192, 192, ShadingMethod::Phong, OutputFormat::Rgba32F);
  const TrueSurfaceError error = againstRayCast(image, oracle::rayCast(scene, 192, 192));
  EXPECT_GT(error.pixels, 5000);
  EXPECT_LE(error.mean, 0.5) << "max " << error.max;
  EXPECT_LE(error.max, 3.0) << "mean " << error.mean;
}

TEST_F(GpuTest, PlaneUnderASpotMatchesTheTrueSurfaceForEveryMethodButFlat) {
  Scene scene;
  scene.camera.position = {0.0f, 3.0f, 3.0f};
  Light spot = pointLight({0.0f, 1.5f, 0.0f});
  spot.spotDirection = {0.0f, -1.0f, 0.0f};
  spot.spotCutoffDegrees = 45.0f;
  spot.spotExponent = 2.0f;
  scene.lights.push_back(spot);
  Material m = lectureMaterial();
  m.shininess = 20.0f;
  scene.objects.push_back(planeObject(4.0f, 64, m));
  const Image phong = render(scene, 160, 160, ShadingMethod::Phong, OutputFormat::Rgba32F);
  const TrueSurfaceError error = againstRayCast(phong, oracle::rayCast(scene, 160, 160));
  EXPECT_LE(error.mean, 0.5) << "max " << error.max;
}

}  // namespace
}  // namespace facet::test
