// SHADING_MODEL.md, "The three methods", Gouraud: the unclamped vertex colour is interpolated and
// clamped per fragment (the lecture's way, the default); `gouraud_clamp: vertex` clamps each
// vertex colour first (the fixed-function rule). Both against the CPU reference.
#include <cstdlib>

#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

// A coarse sphere under a bright light: the vertices nearest the highlight are far over 1, so
// the two rules differ over whole triangles around it.
Scene brightCoarseSphere(GouraudClamp clamp) {
  Scene scene = lectureSphereScene(12);
  // Three coincident white lights (a colour is at most 1): up to three times over 1.
  scene.lights.push_back(scene.lights[0]);
  scene.lights.push_back(scene.lights[0]);
  scene.gouraudClamp = clamp;
  return scene;
}

TEST_F(GpuTest, GouraudInterpolatesTheUnclampedColourByDefault) {
  EXPECT_EQ(Scene{}.gouraudClamp, GouraudClamp::Fragment);
  renderAndCompare(brightCoarseSphere(GouraudClamp::Fragment), 128, 128, ShadingMethod::Gouraud);
}

TEST_F(GpuTest, GouraudVertexClampIsTheFixedFunctionRule) {
  renderAndCompare(brightCoarseSphere(GouraudClamp::Vertex), 128, 128, ShadingMethod::Gouraud);
}

TEST_F(GpuTest, TheTwoGouraudClampsDifferWhereVerticesSaturate) {
  const Image unclamped =
      render(brightCoarseSphere(GouraudClamp::Fragment), 128, 128, ShadingMethod::Gouraud);
  const Image clamped =
      render(brightCoarseSphere(GouraudClamp::Vertex), 128, 128, ShadingMethod::Gouraud);
  long brighter = 0, darker = 0;
  for (std::size_t i = 0; i < unclamped.bytes.size(); i += 4) {
    const int d = unclamped.bytes[i] - clamped.bytes[i];
    brighter += d > 2 ? 1 : 0;
    darker += d < -2 ? 1 : 0;
  }
  // Interpolating values over 1 can only make a fragment brighter, never darker.
  EXPECT_GT(brighter, 200);
  EXPECT_EQ(darker, 0);
}

TEST_F(GpuTest, TheGouraudClampOptionLeavesFlatAndPhongAlone) {
  for (ShadingMethod method : {ShadingMethod::Flat, ShadingMethod::Phong}) {
    const Image a = render(brightCoarseSphere(GouraudClamp::Fragment), 96, 96, method);
    const Image b = render(brightCoarseSphere(GouraudClamp::Vertex), 96, 96, method);
    EXPECT_EQ(a.bytes, b.bytes) << toString(method);
  }
}

}  // namespace
}  // namespace facet::test
