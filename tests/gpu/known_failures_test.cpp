// The speed / accuracy study's known failures of each method, held as numbers (docs/STUDY.md):
// Gouraud loses the highlight of a coarse shiny surface, flat shading jumps at every edge (Mach
// bands), Phong and Gouraud converge to the true surface as the tessellation grows (Gouraud more
// slowly), and the automatic choice keeps its tolerance on scenes the model was not fitted to.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "auto/auto_features.hpp"
#include "auto/tessellation_ladder.hpp"
#include "facet/auto_method.hpp"
#include "facet_oracle/error_metrics.hpp"
#include "facet_oracle/ray_caster.hpp"
#include "facet_oracle/reference_renderer.hpp"
#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

const glm::vec4 kNoBackground{0.0f, 0.0f, 0.0f, 0.0f};

double peakBlue(const Image& image) {
  int peak = 0;
  for (std::size_t p = 0; p < image.bytes.size(); p += 4) {
    if (image.bytes[p + 3] != 0) peak = std::max(peak, int(image.bytes[p + 2]));
  }
  return peak;
}

double peakBlue(const oracle::RayCastImage& truth) {
  double peak = 0.0;
  for (std::size_t p = 0; p < truth.color.size(); ++p) {
    if (truth.objectId[p] >= 0) peak = std::max(peak, truth.color[p].b * 255.0);
  }
  return peak;
}

using KnownFailures = GpuTest;

// The lecture's material with another shininess.
Material shiny(float shininess) {
  Material m = lectureMaterial();
  m.shininess = shininess;
  return m;
}

// The teapot scaled by 0.45 and lowered by `drop`.
glm::mat4 teapotPlacement(float drop) {
  return glm::scale(glm::translate(glm::mat4(1.0f), {0.0f, drop, 0.0f}), glm::vec3(0.45f));
}

// A 12-segment sphere under the lecture's light, shininess 100: the highlight falls between
// vertices, so Gouraud interpolates it away; Phong keeps it.
TEST_F(KnownFailures, GouraudLosesTheHighlightOfACoarseShinySurface) {
  Scene scene = lectureSphereScene(12);
  scene.background = kNoBackground;
  const auto truth = oracle::rayCast(scene, 96, 96);
  const double truthPeak = peakBlue(truth);
  const double phongPeak = peakBlue(render(scene, 96, 96, ShadingMethod::Phong));
  const double gouraudPeak = peakBlue(render(scene, 96, 96, ShadingMethod::Gouraud));
  EXPECT_GE(truthPeak, 250.0);
  EXPECT_GE(phongPeak, 0.95 * truthPeak);
  EXPECT_LT(gouraudPeak, 0.75 * truthPeak) << "Phong " << phongPeak << ", truth " << truthPeak;
}

// Along a row below the middle of a flat-shaded 16-segment sphere, the colour is constant inside
// each triangle and jumps where the row crosses an edge (the reference rasterizer says where the
// edges are); Gouraud, on the same row, is continuous across the same edges.
TEST_F(KnownFailures, FlatShowsAJumpAtEveryEdge) {
  // Off the equator (a ring edge of the mesh, which the row would run along).
  const int size = 256, row = 150;
  Scene scene = lectureSphereScene(16);
  scene.lights = {directionalLight({0.3f, 0.4f, 1.0f})};
  scene.lights[0].ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  scene.objects[0].material.specular = {0.0f, 0.0f, 0.0f, 1.0f};
  const Image flat = render(scene, size, size, ShadingMethod::Flat);
  const Image gouraud = render(scene, size, size, ShadingMethod::Gouraud);
  const oracle::ReferenceImage reference =
      oracle::renderReference(scene, size, size, ShadingMethod::Flat);
  const auto id = [&](int x) { return reference.triangleId[reference.index(x, row)]; };
  // Two triangles of one quad of a UV sphere are coplanar: the diagonal between them is no edge
  // of the surface's shape, and flat shades both alike. Only creases count.
  const Mesh& mesh = *scene.objects[0].mesh;
  const auto faceNormal = [&](std::int64_t triangle) {
    const auto t = static_cast<std::size_t>(triangle & 0xffffffff) * 3;
    const glm::dvec3 a(mesh.positions[mesh.indices[t]]), b(mesh.positions[mesh.indices[t + 1]]),
        c(mesh.positions[mesh.indices[t + 2]]);
    return glm::normalize(glm::cross(b - a, c - a));
  };
  const auto crease = [&](std::int64_t s, std::int64_t t) {
    return glm::dot(faceNormal(s), faceNormal(t)) < 1.0 - 1e-6;
  };
  const auto lit = [&](int x) {
    const std::uint8_t* p = &flat.bytes[static_cast<std::size_t>((row * size + x) * 4)];
    return p[0] + p[1] + p[2] > 0;
  };
  const auto jump = [&](const Image& image, int a, int b) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(int(image.bytes[(row * size + a) * 4 + c]) -
                                       int(image.bytes[(row * size + b) * 4 + c])));
    }
    return worst;
  };
  int edges = 0, flatInside = 0, gouraudInsideStep = 0;
  std::vector<int> flatJumps, gouraudJumps;
  for (int x = 3; x + 3 < size; ++x) {
    if (id(x - 2) < 0 || id(x + 3) < 0) continue;
    // Inside one triangle: pixels x-1 and x (two pixels clear of its edges).
    if (id(x - 2) == id(x - 1) && id(x - 1) == id(x) && id(x) == id(x + 1)) {
      flatInside = std::max(flatInside, jump(flat, x - 1, x));
      gouraudInsideStep = std::max(gouraudInsideStep, jump(gouraud, x - 1, x));
    }
    // An edge between x and x + 1, with two pixels of each triangle on either side.
    if (id(x - 1) == id(x) && id(x) != id(x + 1) && id(x + 1) == id(x + 2) && lit(x - 1) &&
        lit(x + 2) && crease(id(x), id(x + 1))) {
      ++edges;
      flatJumps.push_back(jump(flat, x - 1, x + 2));
      gouraudJumps.push_back(jump(gouraud, x - 1, x + 2));
    }
  }
  ASSERT_GE(edges, 4) << "the row should cross most of the visible segments";
  EXPECT_EQ(flatInside, 0) << "flat is one colour per triangle";
  for (std::size_t i = 0; i < flatJumps.size(); ++i) {
    EXPECT_GE(flatJumps[i], 2) << "edge " << i << " of " << edges;
    // Over the same three pixels Gouraud changes no more than three of its in-triangle steps.
    EXPECT_LE(gouraudJumps[i], 3 * gouraudInsideStep + 1) << "edge " << i;
  }
}

// Interior RMSE against the true sphere for 8 .. 128 segments: it falls (within 0.25/255) at
// every step for both methods, and Gouraud's stays above Phong's: it converges more slowly.
TEST_F(KnownFailures, PhongAndGouraudConvergeToTheTruthGouraudMoreSlowly) {
  const int segments[] = {8, 16, 32, 64, 128};
  std::vector<double> phong, gouraud;
  for (int s : segments) {
    Scene scene = lectureSphereScene(s);
    scene.background = kNoBackground;
    const auto truth = oracle::rayCast(scene, 96, 96);
    phong.push_back(
        oracle::measureError(render(scene, 96, 96, ShadingMethod::Phong), truth, kNoBackground)
            .rmse);
    gouraud.push_back(
        oracle::measureError(render(scene, 96, 96, ShadingMethod::Gouraud), truth, kNoBackground)
            .rmse);
  }
  constexpr double kNoise = 0.25;
  for (std::size_t i = 1; i < phong.size(); ++i) {
    EXPECT_LE(phong[i], phong[i - 1] + kNoise) << segments[i] << " segments";
    EXPECT_LE(gouraud[i], gouraud[i - 1] + kNoise) << segments[i] << " segments";
  }
  for (std::size_t i = 0; i + 1 < phong.size(); ++i) {
    EXPECT_GT(gouraud[i], phong[i]) << segments[i] << " segments";
  }
  EXPECT_LT(phong.back(), 0.5) << "Phong at 128 segments is within rounding of the truth";
  EXPECT_LT(phong.back(), phong.front() / 10.0);
  EXPECT_LT(gouraud.back(), gouraud.front() / 4.0);
}

// The automatic choice on small scenes unlike the study's (other placements, sizes, shininess and
// lights): the measured p99 of what it chose stays within the tolerance.
// The automatic choice's estimate (a CPU raster of the object against its true surface) follows
// the device image's measured error against the oracle's ray cast: within 2/255 + 25% wherever
// the measured p99 is up to 30/255 (the range the tolerances live in), and large where it is
// large. Scenes and views unlike the study's; every method; sphere, torus and teapot.
TEST_F(KnownFailures, TheAutomaticChoicesEstimateFollowsTheMeasuredError) {
  struct Case {
    Scene scene;
    const char* what;
  };
  std::vector<Case> cases;
  for (int segments : {16, 32, 64}) {
    Scene s = lectureSphereScene(segments);
    s.objects[0].model = glm::translate(glm::mat4(1.0f), glm::vec3(-0.2f, 0.15f, 0.3f));
    s.objects[0].material.shininess = 40.0f;
    cases.push_back({s, "sphere"});
  }
  for (int minor : {12, 24, 48}) {
    Scene s;
    s.camera.position = {0.5f, 2.0f, 3.0f};
    s.lights.push_back(pointLight({-1.5f, 2.5f, 1.5f}));
    s.objects.push_back(torusObject(1.0f, 0.3f, 2 * minor, minor, shiny(25.0f)));
    cases.push_back({s, "torus"});
  }
  for (int level : {6, 12}) {
    Scene s;
    s.camera.position = {-1.0f, 1.2f, 3.5f};
    s.lights.push_back(directionalLight({0.3f, 1.0f, 0.8f}));
    s.objects.push_back(teapotObject(level, shiny(60.0f), teapotPlacement(-0.5f)));
    cases.push_back({s, "teapot"});
  }
  const int size = 128;
  int compared = 0;
  for (Case& c : cases) {
    c.scene.background = kNoBackground;
    const auto truth = oracle::rayCast(c.scene, size, size);
    const AutoFeatures f =
        measureFeatures(c.scene, c.scene.objects[0], *c.scene.objects[0].mesh, size, size);
    EXPECT_GT(f.estimatedInterior, 2000) << c.what;
    for (ShadingMethod method :
         {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong}) {
      const double measured =
          oracle::measureError(render(c.scene, size, size, method), truth, kNoBackground).p99;
      const double estimate = f.estimatedP99[static_cast<std::size_t>(method)];
      const std::string what = std::string(c.what) + " " +
                               tessellationText(c.scene.objects[0].shape) + " " + toString(method);
      if (measured <= 30.0) {
        EXPECT_LE(std::abs(estimate - measured), 2.0 + 0.25 * measured)
            << what << ": measured " << measured << ", estimated " << estimate;
        ++compared;
      } else {
        EXPECT_GT(estimate, 20.0) << what << ": measured " << measured;
      }
    }
  }
  EXPECT_GE(compared, 12);
}

TEST_F(KnownFailures, AutomaticChoiceKeepsItsToleranceOnHeldOutScenes) {
  std::vector<Scene> scenes;
  {
    Scene s = lectureSphereScene(32);
    s.objects[0].model = glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, -0.2f, -0.4f));
    s.objects[0].material.shininess = 60.0f;
    scenes.push_back(s);
  }
  {
    Scene s;
    s.camera.position = {0.0f, 1.5f, 3.5f};
    s.lights.push_back(directionalLight({-0.4f, 1.0f, 0.6f}));
    s.objects.push_back(torusObject(1.0f, 0.35f, 48, 24, shiny(20.0f)));
    scenes.push_back(s);
  }
  {
    Scene s;
    s.camera.position = {0.0f, 2.5f, 2.5f};
    Light spot = pointLight({0.5f, 2.0f, 0.5f});
    spot.spotDirection = glm::normalize(glm::vec3(-0.5f, -2.0f, -0.5f));
    spot.spotCutoffDegrees = 30.0f;
    spot.spotExponent = 4.0f;
    s.lights.push_back(spot);
    s.objects.push_back(planeObject(3.0f, 1, shiny(30.0f)));
    scenes.push_back(s);
  }
  {
    Scene s;
    s.camera.position = {1.0f, 1.5f, 4.0f};
    s.lights.push_back(pointLight({3.0f, 3.0f, 3.0f}));
    s.objects.push_back(teapotObject(8, shiny(15.0f), teapotPlacement(-0.6f)));
    scenes.push_back(s);
  }
  const int size = 96;
  int cases = 0;
  for (Scene& scene : scenes) {
    scene.background = kNoBackground;
    const auto truth = oracle::rayCast(scene, size, size);
    for (double tolerance : {4.0, 8.0}) {
      Scene chosen = scene;
      const auto choices = chooseAutomatically(chosen, size, size, tolerance);
      ASSERT_EQ(choices.size(), 1u);
      applyChoices(chosen, choices);
      const std::string line = describeChoice(chosen, choices[0], tolerance);
      const auto error = oracle::measureError(render(chosen, size, size), truth, kNoBackground);
      EXPECT_LE(error.p99, tolerance) << line;
      EXPECT_GT(error.interiorPixels, 500) << line;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 8);
}

}  // namespace
}  // namespace facet::test
