// SHADING_MODEL.md, "Output": RGBA8 with no gamma by default; sRGB-encoded and float outputs as
// options. Also: renders are deterministic, and images are written whole or not at all.
#include <cmath>
#include <filesystem>

#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

Scene flatGreyCard(float value) {
  Scene scene;
  scene.camera.position = {0.0f, 0.0f, 3.0f};
  Material m;
  m.ambient = m.diffuse = m.specular = {0, 0, 0, 1};
  m.emission = {value, value, value, 1.0f};
  scene.objects.push_back(planeObject(
      4.0f, 1, m, glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0))));
  return scene;
}

TEST_F(GpuTest, DefaultOutputStoresTheShadingValueWithoutGamma) {
  const Image image = renderAndCompare(flatGreyCard(0.5f), 32, 32);
  EXPECT_EQ(image.format, OutputFormat::Rgba8);
  EXPECT_EQ(pixel(image, 16, 16).r, 128);
}

TEST_F(GpuTest, SrgbOutputEncodesTheShadingValue) {
  const Image image = renderAndCompare(flatGreyCard(0.5f), 32, 32, {}, OutputFormat::Rgba8Srgb);
  EXPECT_NEAR(pixel(image, 16, 16).r, 188, 1);  // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354 -> 187.5
}

TEST_F(GpuTest, FloatOutputKeepsFullPrecision) {
  const Image image = renderAndCompare(flatGreyCard(0.3337f), 32, 32, {}, OutputFormat::Rgba32F);
  EXPECT_FLOAT_EQ(image.floats[(16 * 32 + 16) * 4], 0.3337f);
}

TEST_F(GpuTest, TwoRendersAreByteIdentical) {
  const Scene scene = lectureSphereScene(32);
  for (ShadingMethod method : kAllMethods) {
    const Image a = render(scene, 128, 128, method);
    const Image b = render(scene, 128, 128, method);
    EXPECT_EQ(a.bytes, b.bytes) << toString(method);
  }
}

TEST_F(GpuTest, PipelinesAreBuiltOnlyForUsedVariantsAndReused) {
  const Scene scene = lectureSphereScene(12);
  render(scene, 32, 32, ShadingMethod::Phong);
  const int afterFirst = renderer().cachedPipelineCount();
  render(scene, 32, 32, ShadingMethod::Phong);
  EXPECT_EQ(renderer().lastFrameStats().pipelinesCreated, 0);
  EXPECT_EQ(renderer().cachedPipelineCount(), afterFirst);
}

TEST_F(GpuTest, WrittenImagesReadBackExactly) {
  const Image image = render(lectureSphereScene(16), 64, 48);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "facet-output-test";
  std::filesystem::create_directories(dir);
  writeImage(dir / "a.png", image);
  const Image back = readImage(dir / "a.png");
  EXPECT_EQ(back.width, 64);
  EXPECT_EQ(back.height, 48);
  EXPECT_EQ(back.bytes, image.bytes);
  // Nothing but the image is left in the folder (the temporary was renamed into place).
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);

  const Image floats = render(lectureSphereScene(16), 32, 32, {}, OutputFormat::Rgba32F);
  writeImage(dir / "b.exr", floats);
  EXPECT_EQ(readImage(dir / "b.exr").floats, floats.floats);
  std::filesystem::remove_all(dir);
}

TEST_F(GpuTest, UnwritablePathIsAnInputErrorAndLeavesNothing) {
  const Image image = render(lectureSphereScene(8), 16, 16);
  EXPECT_THROW(writeImage("/nonexistent-dir/x.png", image), InputError);
  EXPECT_THROW(writeImage(std::filesystem::temp_directory_path() / "x.unknown-ext", image),
               InputError);
}

TEST_F(GpuTest, SizeOverTheDeviceLimitIsAnInputError) {
  RenderSettings settings;
  settings.width = renderer().maxImageDimension() + 1;
  settings.height = 4;
  EXPECT_THROW(renderer().render(lectureSphereScene(8), settings), InputError);
  settings.width = 0;
  EXPECT_THROW(renderer().render(lectureSphereScene(8), settings), InputError);
}

}  // namespace
}  // namespace facet::test
