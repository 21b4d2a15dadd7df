// Multisampling (RenderSettings::samples = 4): coverage and depth per sample at the standard 4x
// positions, shading once per pixel at its centre, the samples averaged into the image. The CPU
// reference does the same (renderReference with samples = 4), so the device matches it with the
// suite's tolerances; and an edge is smoother than with one sample.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "facet_oracle/reference_renderer.hpp"
#include "facet_oracle/transforms.hpp"
#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

class Multisample : public GpuTestWithParam<ShadingMethod> {};

TEST_P(Multisample, TheLectureSphereMatchesTheReferenceAtTheSameSamplePositions) {
  const Image image =
      renderAndCompare(lectureSphereScene(24), 128, 128, GetParam(), OutputFormat::Rgba8, 4);
  EXPECT_GT(pixel(image, 64, 64).r, 60);
}

TEST_P(Multisample, TranslucencyAndTwoSidedFacesMatchTheReference) {
  Scene scene = lectureSphereScene(16);
  Object glass = sphereObject(16, 8, lectureMaterial(),
                              glm::translate(glm::mat4(1.0f), glm::vec3(0.4f, 0.2f, 0.6f)) *
                                  glm::scale(glm::mat4(1.0f), glm::vec3(0.5f)));
  glass.material.diffuse.a = 0.5f;
  scene.objects.push_back(glass);
  Object plane = planeObject(3.0f, 2, lectureMaterial(),
                             glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -1.0f, 0.0f)));
  plane.twoSided = true;
  scene.objects.push_back(plane);
  renderAndCompare(scene, 128, 96, GetParam(), OutputFormat::Rgba8, 4);
  renderAndCompare(scene, 96, 96, GetParam(), OutputFormat::Rgba8Srgb, 4);
}

TEST_P(Multisample, InteriorPixelsAreTheSameAsWithOneSample) {
  // Shading is once per pixel at its centre either way: only pixels that some edge crosses move.
  const Scene scene = lectureSphereScene(32);
  const Image one = render(scene, 128, 128, GetParam(), OutputFormat::Rgba8, 1);
  const Image four = render(scene, 128, 128, GetParam(), OutputFormat::Rgba8, 4);
  const auto reference = oracle::renderReference(scene, 128, 128, GetParam());
  long interior = 0, moved = 0, worst = 0;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      const std::size_t i = reference.index(x, y);
      if (reference.nearEdge[i]) continue;
      ++interior;
      for (int c = 0; c < 4; ++c) {
        const int d = std::abs(one.bytes[4 * i + c] - four.bytes[4 * i + c]);
        moved += d != 0 ? 1 : 0;
        worst = std::max<long>(worst, d);
      }
    }
  }
  EXPECT_GT(interior, 5000);
  // lavapipe sets up the interpolation of a multisampled triangle its own way: the last bit of a
  // float may differ, which moves an 8-bit value by one where it rounds at one half.
  EXPECT_LE(worst, 1);
  EXPECT_LE(moved, 4 * interior / 1000);  // of the channel values: 99.9% identical
  std::printf("interior channel values moved by multisampling: %ld of %ld pixels\n", moved,
              interior);
}

// Against the true circle of the lecture sphere (a ray cast with 64 samples a pixel): the
// outline's mean error with 4 samples is at most half that with one. At p99 it is bounded by the
// pattern itself: 4 samples see coverage in quarters, so an edge can be a quarter off (plus the
// reference's own 1/64 steps), where one sample can be a half off: measured 0.25-0.28 against
// 0.48-0.52 at 128, 256 and 512 pixels, a ratio of 0.51-0.56, not quite one half.
TEST_F(GpuTest, FourSamplesHalveTheOutlineErrorOfTheLectureSphere) {
  Scene scene = lectureSphereScene(256);
  scene.objects[0].material.diffuse = scene.objects[0].material.ambient = {1, 1, 1, 1};
  scene.objects[0].material.specular = {0, 0, 0, 1};
  scene.objects[0].material.emission = {1, 1, 1, 1};  // a white disc: coverage alone
  const int size = 256;
  const Image one = render(scene, size, size, ShadingMethod::Flat, OutputFormat::Rgba8, 1);
  const Image four = render(scene, size, size, ShadingMethod::Flat, OutputFormat::Rgba8, 4);
  // The true coverage of each pixel by the unit sphere's silhouette, 8 x 8 samples a pixel.
  const glm::dmat4 view = oracle::viewMatrix(scene.camera);
  const glm::dmat4 projection = oracle::projectionMatrix(scene.camera, 1.0);
  const glm::dmat4 toWorld = glm::inverse(projection * view);
  const glm::dvec3 eye(scene.camera.position);
  std::vector<double> errorOne, errorFour;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      int hits = 0;
      for (int sy = 0; sy < 8; ++sy) {
        for (int sx = 0; sx < 8; ++sx) {
          const double fx = (x + (sx + 0.5) / 8.0) / size * 2.0 - 1.0;
          const double fy = 1.0 - (y + (sy + 0.5) / 8.0) / size * 2.0;
          const glm::dvec4 far = toWorld * glm::dvec4(fx, fy, 1.0, 1.0);
          const glm::dvec3 d = glm::normalize(glm::dvec3(far) / far.w - eye);
          const double b = glm::dot(eye, d);
          hits += b * b - (glm::dot(eye, eye) - 1.0) >= 0.0 ? 1 : 0;
        }
      }
      const double truth = hits / 64.0;
      if (hits == 0 || hits == 64) continue;  // the outline: pixels the true edge crosses
      const std::size_t i = static_cast<std::size_t>(y * size + x) * 4;
      errorOne.push_back(std::abs(one.bytes[i] / 255.0 - truth));
      errorFour.push_back(std::abs(four.bytes[i] / 255.0 - truth));
    }
  }
  ASSERT_GT(errorOne.size(), 200u);
  auto mean = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double e : v) s += e;
    return s / static_cast<double>(v.size());
  };
  auto p99 = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(0.99 * static_cast<double>(v.size() - 1))];
  };
  std::printf(
      "outline error against 64 samples a pixel, 1 / 4 samples: mean %.4f / %.4f, p99 %.4f / %.4f, "
      "%zu pixels\n",
      mean(errorOne), mean(errorFour), p99(errorOne), p99(errorFour), errorOne.size());
  EXPECT_LE(mean(errorFour), 0.5 * mean(errorOne));
  EXPECT_LE(p99(errorFour), 0.25 + 2.0 / 64.0);
  EXPECT_GE(p99(errorOne), 0.45);
}

TEST_F(GpuTest, OnlyOneOrFourSamplesAreAccepted) {
  RenderSettings settings;
  settings.samples = 2;
  EXPECT_THROW(renderer().render(lectureSphereScene(8), settings), InputError);
  settings.samples = 0;
  EXPECT_THROW(renderer().render(lectureSphereScene(8), settings), InputError);
}

INSTANTIATE_TEST_SUITE_P(Methods, Multisample, ::testing::ValuesIn(kAllMethods), methodName);

}  // namespace
}  // namespace facet::test
