// Frames in flight (Renderer::submit / collect): several frames recorded and rendering at once
// give exactly the images of one-at-a-time rendering, whatever the order they are collected in,
// and a frame keeps what it was submitted with even when the caller changes or drops the scene.
#include <stdexcept>

#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

Scene sceneWithDiffuse(float red, int segments) {
  Scene scene = lectureSphereScene(segments);
  scene.objects[0].material.diffuse.r = red;
  return scene;
}

TEST_F(GpuTest, FramesCollectedOutOfOrderMatchOneAtATimeRendering) {
  ASSERT_GE(renderer().framesInFlight(), 2);
  const Scene a = sceneWithDiffuse(0.8f, 24);
  const Scene b = sceneWithDiffuse(0.2f, 24);
  RenderSettings phong{64, 64, OutputFormat::Rgba8, ShadingMethod::Phong};
  RenderSettings gouraud{96, 80, OutputFormat::Rgba8, ShadingMethod::Gouraud};
  const Image expectedA = renderer().render(a, phong);
  const Image expectedB = renderer().render(b, gouraud);
  ASSERT_NE(expectedA.bytes, expectedB.bytes);

  const FrameId first = renderer().submit(a, phong);
  const FrameId second = renderer().submit(b, gouraud);
  EXPECT_NE(first, second);
  const Image gotB = renderer().collect(second);
  const Image gotA = renderer().collect(first);
  EXPECT_EQ(gotA.width, 64);
  EXPECT_EQ(gotB.width, 96);
  EXPECT_EQ(gotA.bytes, expectedA.bytes);
  EXPECT_EQ(gotB.bytes, expectedB.bytes);
  EXPECT_TRUE(renderer().hasFreeFrame());
}

TEST_F(GpuTest, SubmittedFrameKeepsTheSceneItWasGiven) {
  RenderSettings settings{48, 48, OutputFormat::Rgba8, ShadingMethod::Phong};
  const Image expected = renderer().render(sceneWithDiffuse(0.8f, 20), settings);
  FrameId frame = 0;
  {
    // A mesh nobody else holds: the scene, its only owner, dies before the frame is collected.
    Scene scene = sceneWithDiffuse(0.8f, 20);
    scene.objects[0].mesh = buildMesh(scene.objects[0].shape);
    frame = renderer().submit(scene, settings);
    scene.objects[0].material.diffuse.r = 0.0f;
  }
  const Image got = renderer().collect(frame);
  EXPECT_EQ(got.bytes, expected.bytes);
}

TEST_F(GpuTest, OneFrameMoreThanInFlightIsRefusedAndNothingIsLost) {
  const Scene scene = lectureSphereScene(12);
  const RenderSettings settings{16, 16, OutputFormat::Rgba8, ShadingMethod::Flat};
  const Image expected = renderer().render(scene, settings);
  std::vector<FrameId> frames;
  for (int i = 0; i < renderer().framesInFlight(); ++i)
    frames.push_back(renderer().submit(scene, settings));
  EXPECT_FALSE(renderer().hasFreeFrame());
  EXPECT_THROW(renderer().submit(scene, settings), std::logic_error);
  for (FrameId frame : frames) EXPECT_EQ(renderer().collect(frame).bytes, expected.bytes);
  EXPECT_THROW(renderer().collect(frames.front()), std::logic_error);  // already collected
}

TEST_F(GpuTest, WaitIdleFreesEveryFrame) {
  const Scene scene = lectureSphereScene(12);
  const RenderSettings settings{16, 16, OutputFormat::Rgba8, ShadingMethod::Gouraud};
  const FrameId frame = renderer().submit(scene, settings);
  renderer().waitIdle();
  EXPECT_TRUE(renderer().hasFreeFrame());
  EXPECT_THROW(renderer().collect(frame), std::logic_error);
}

TEST(RendererOptionsTest, FramesInFlightOutOfRangeIsAClearError) {
  RendererOptions options;
  options.framesInFlight = 0;
  try {
    Renderer renderer(options);
    FAIL() << "no error for framesInFlight = 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("framesInFlight"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace facet::test
