// CPU models of the study's claims that need no device, and the automatic choice's own rules.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "auto/auto_candidates.hpp"
#include "auto/auto_features.hpp"
#include "auto/auto_model.hpp"
#include "auto/tessellation_ladder.hpp"
#include "facet/auto_method.hpp"
#include "facet/errors.hpp"
#include "facet/mesh.hpp"
#include "facet/scene.hpp"

namespace {

// ---- A non-normalised interpolated normal (a test-only model, never shipped) ---------------
//
// Phong interpolates the vertex normals across a triangle; between the vertices the
// interpolated vector is shorter than 1 (|n| = cos(theta / 2) halfway along an edge whose
// normals are theta apart). Left unnormalised, N.L and above all (N.H)^beta shrink with it. This
// model shades points inside the triangles of a UV sphere (radius 1, centre (0, 0, -3), the eye at
// the origin, a point light at (2, 2, 1)) with the lecture's equation and compares them with the
// true sphere seen at the same spot (the eye ray through the interpolated point), with the
// normal normalised and without, over the points that face the eye (cos > 0.5).

struct Sample {
  double normalised;    // error of Phong, |I - I_true|, in 1/255
  double unnormalised;  // error of the variant that skips normalize()
};

double blinnPhong(const glm::dvec3& p, const glm::dvec3& n) {
  const glm::dvec3 light(2.0, 2.0, 1.0);
  const glm::dvec3 l = glm::normalize(light - p);
  const glm::dvec3 v = glm::normalize(-p);
  const glm::dvec3 h = glm::normalize(l + v);
  const double kd = 0.3;  // the lecture's green channel: k_a 0.1, k_d 0.3, k_s 1, beta 100
  const double nl = glm::dot(n, l);
  double value = 0.1 + kd * std::max(nl, 0.0);
  if (nl > 0.0) value += std::pow(std::max(glm::dot(n, h), 0.0), 100.0);
  return std::min(value, 1.0) * 255.0;
}

Sample worstError(int segments) {
  const facet::Mesh mesh = facet::makeUvSphere(segments, segments / 2);
  const glm::dvec3 centre(0.0, 0.0, -3.0);
  Sample worst{0.0, 0.0};
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    glm::dvec3 p[3], n[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = glm::dvec3(mesh.positions[mesh.indices[t + static_cast<std::size_t>(k)]]) + centre;
      n[k] = glm::dvec3(mesh.normals[mesh.indices[t + static_cast<std::size_t>(k)]]);
    }
    for (int i = 0; i <= 4; ++i) {
      for (int j = 0; i + j <= 4; ++j) {
        const double a = i / 4.0, b = j / 4.0, c = 1.0 - a - b;
        const glm::dvec3 point = a * p[0] + b * p[1] + c * p[2];
        const glm::dvec3 normal = a * n[0] + b * n[1] + c * n[2];
        // Points that face the eye (away from the silhouette, where the chord and the sphere are
        // seen at very different spots).
        if (glm::dot(normal, normal) < 1e-12 ||
            glm::dot(glm::normalize(normal), glm::normalize(-point)) < 0.5) {
          continue;
        }
        // The true sphere along the same eye ray.
        const glm::dvec3 d = glm::normalize(point);
        const double bq = glm::dot(d, centre);
        const double disc = bq * bq - (glm::dot(centre, centre) - 1.0);
        if (disc <= 0.0) continue;
        const glm::dvec3 hit = d * (bq - std::sqrt(disc));
        const double truth = blinnPhong(hit, hit - centre);
        worst.normalised =
            std::max(worst.normalised, std::abs(blinnPhong(point, glm::normalize(normal)) - truth));
        worst.unnormalised =
            std::max(worst.unnormalised, std::abs(blinnPhong(point, normal) - truth));
      }
    }
  }
  return worst;
}

TEST(NonNormalisedNormal, MakesPhongsErrorGrow) {
  std::vector<Sample> errors;
  for (int segments : {8, 16, 32, 64, 128}) errors.push_back(worstError(segments));
  for (std::size_t i = 0; i < errors.size(); ++i) {
    // Skipping the normalisation always costs accuracy ...
    EXPECT_GT(errors[i].unnormalised, errors[i].normalised) << "level " << i;
  }
  // ... and most where the mesh is coarse: the error grows as the tessellation coarsens, and at
  // 16 segments it is several times that of true Phong.
  for (std::size_t i = 1; i < errors.size(); ++i) {
    EXPECT_LT(errors[i].unnormalised, errors[i - 1].unnormalised) << "level " << i;
  }
  EXPECT_GT(errors[1].unnormalised, 3.0 * errors[1].normalised);
  EXPECT_GT(errors[1].unnormalised, 50.0);  // the highlight is dimmed by cos(theta/2)^100
}

// ---- The automatic choice -----------------------------------------------------------------

facet::Scene sphereScene(float shininess) {
  facet::Scene scene;
  scene.camera.position = {0.0f, 0.0f, 3.0f};
  facet::Light light;
  light.position = {2.0f, 2.0f, 1.0f, 1.0f};
  light.attachment = facet::LightAttachment::Camera;
  scene.lights.push_back(light);
  facet::Object sphere;
  sphere.name = "ball";
  sphere.mesh = facet::buildMesh(sphere.shape);
  sphere.material.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  sphere.material.shininess = shininess;
  scene.objects.push_back(sphere);
  return scene;
}

TEST(AutoMethod, FinerTessellationTurnsLessAndIsEstimatedCloser) {
  const facet::Scene scene = sphereScene(50.0f);
  const auto ladder = facet::tessellationLadder(scene.objects[0].shape);
  ASSERT_GE(ladder.size(), 5u);
  const facet::AutoModel& model = facet::fittedAutoModel();
  double previousTurn = 1e9, previousError = 1e9, previousEstimate = 1e9;
  for (const facet::Shape& shape : ladder) {
    const auto mesh = facet::buildMesh(shape);
    const facet::AutoFeatures f = facet::measureFeatures(scene, scene.objects[0], *mesh, 256, 256);
    // A UV sphere's normals turn 2 pi / segments along its equator and up to sqrt(2) times that
    // along a quad's diagonal (rings = segments / 2).
    const double step = 2.0 * std::numbers::pi / shape.segments;
    EXPECT_GE(f.normalTurn, 0.99 * step) << shape.segments;
    EXPECT_LE(f.normalTurn, std::sqrt(2.0) * step) << shape.segments;
    EXPECT_LT(f.normalTurn, previousTurn);
    // The estimate falls as the mesh nears the sphere (up to a unit of 8-bit rounding), and
    // the calibrated prediction with it.
    const double estimate = f.estimatedP99[static_cast<std::size_t>(facet::ShadingMethod::Phong)];
    EXPECT_LE(estimate, previousEstimate + 1.0) << shape.segments;
    EXPECT_GT(f.estimatedInterior, 10000) << shape.segments;
    const double error = model.predictError(facet::ShadingMethod::Phong, f);
    if (estimate <= previousEstimate) {
      EXPECT_LE(error, previousError) << shape.segments;
    }
    previousTurn = f.normalTurn;
    previousError = error;
    previousEstimate = estimate;
  }
}

// A plane that runs on behind the camera: its two triangles cross the near plane, and are clipped
// as the device clips them, not dropped. Under a near point light Gouraud's two triangles miss the
// pool of light Phong keeps. An image far larger than the raster is estimated at a capped size.
TEST(AutoMethod, TheEstimateClipsAtTheNearPlaneAndCapsItsRaster) {
  facet::Scene scene;
  scene.camera.position = {0.0f, 0.6f, 0.0f};
  scene.camera.target = {0.0f, 0.2f, -3.0f};
  facet::Light light;
  light.position = {0.0f, 0.8f, -2.5f, 1.0f};
  scene.lights.push_back(light);
  facet::Object plane;
  plane.shape.kind = facet::ShapeKind::Plane;
  plane.shape.size = 20.0f;
  plane.shape.divisions = 1;
  plane.mesh = facet::buildMesh(plane.shape);
  plane.material.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  plane.material.shininess = 20.0f;
  scene.objects.push_back(plane);
  const facet::AutoFeatures f =
      facet::measureFeatures(scene, scene.objects[0], *scene.objects[0].mesh, 160, 160);
  EXPECT_GT(f.estimatedInterior, 5000);
  EXPECT_GT(f.estimatedP99[static_cast<std::size_t>(facet::ShadingMethod::Gouraud)], 20.0);
  EXPECT_LE(f.estimatedP99[static_cast<std::size_t>(facet::ShadingMethod::Phong)], 1.0);

  const facet::AutoFeatures huge =
      facet::measureFeatures(scene, scene.objects[0], *scene.objects[0].mesh, 16384, 16384);
  EXPECT_GT(huge.estimatedInterior, 5000);
  EXPECT_LE(huge.estimatedInterior, 1L << 20);
  EXPECT_GT(huge.estimatedP99[static_cast<std::size_t>(facet::ShadingMethod::Gouraud)], 20.0);
}

TEST(AutoMethod, ChoosesOncePerObjectAndSaysWhat) {
  facet::Scene scene = sphereScene(80.0f);
  const auto choices = facet::chooseAutomatically(scene, 128, 128, 6.0);
  ASSERT_EQ(choices.size(), 1u);
  EXPECT_TRUE(choices[0].meetsTolerance);
  EXPECT_LE(choices[0].predictedError, 6.0);
  facet::applyChoices(scene, choices);
  EXPECT_EQ(scene.objects[0].method, choices[0].method);
  EXPECT_EQ(scene.objects[0].mesh, choices[0].mesh);
  const std::string line = facet::describeChoice(scene, choices[0], 6.0);
  EXPECT_NE(line.find("ball: "), std::string::npos) << line;
  EXPECT_NE(line.find("segments"), std::string::npos) << line;
  // A looser tolerance never costs more.
  const auto loose = facet::chooseAutomatically(sphereScene(80.0f), 128, 128, 24.0);
  EXPECT_LE(loose[0].predictedMs, choices[0].predictedMs);
}

TEST(AutoMethod, ABadToleranceOrModelIsRejected) {
  const facet::Scene scene = sphereScene(10.0f);
  EXPECT_THROW(facet::chooseAutomatically(scene, 64, 64, 0.0), facet::InputError);
  EXPECT_THROW(facet::chooseAutomatically(scene, 64, 64, -1.0), facet::InputError);
  EXPECT_THROW(facet::chooseAutomatically(scene, 64, 64, std::nan("")), facet::InputError);
  EXPECT_THROW(facet::parseAutoModel("{", "m.json"), facet::InputError);
  EXPECT_THROW(facet::parseAutoModel(R"({"methods": {}})", "m.json"), facet::InputError);
  const facet::AutoModel round =
      facet::parseAutoModel(facet::toJson(facet::fittedAutoModel()), "round trip");
  for (int m = 0; m < 3; ++m) {
    const auto& fitted = facet::fittedAutoModel().methods[m];
    ASSERT_EQ(round.methods[m].tables.size(), fitted.tables.size());
    EXPECT_EQ(round.methods[m].tables.at("any").error, fitted.tables.at("any").error);
    EXPECT_EQ(round.methods[m].cost.perPixel, fitted.cost.perPixel);
    EXPECT_EQ(round.methods[m].tables.at("any").zUpper, fitted.tables.at("any").zUpper);
  }
  EXPECT_EQ(round.zMargin, facet::fittedAutoModel().zMargin);
  std::string json = facet::toJson(facet::fittedAutoModel());
  const auto at = json.find("\"z_margin\"");
  ASSERT_NE(at, std::string::npos);
  json.replace(at, json.find(',', at) - at, "\"z_margin\": 0.5");
  EXPECT_THROW(facet::parseAutoModel(json, "m.json"), facet::InputError);
}

TEST(AutoMethod, CandidatesHoldEverySweptRungAndStepsOfAboutEightPercent) {
  facet::Shape sphere;
  sphere.kind = facet::ShapeKind::Sphere;
  const auto ladder = facet::tessellationLadder(sphere);
  const auto candidates = facet::autoTessellationCandidates(sphere);
  ASSERT_GT(candidates.size(), ladder.size());
  for (const facet::Shape& rung : ladder) {
    EXPECT_TRUE(std::any_of(candidates.begin(), candidates.end(), [&](const facet::Shape& s) {
      return s.segments == rung.segments && s.rings == rung.rings;
    })) << rung.segments;
  }
  EXPECT_EQ(candidates.front().segments, ladder.front().segments);
  EXPECT_EQ(candidates.back().segments, ladder.back().segments);
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    EXPECT_GT(candidates[i].segments, candidates[i - 1].segments);
    EXPECT_EQ(candidates[i].segments % 2, 0);
    // Two segments (the even step) or 8% more, rounded to an even count.
    const int previous = candidates[i - 1].segments;
    EXPECT_LE(candidates[i].segments,
              std::max(previous + 2, 2 * static_cast<int>(std::lround(previous * 1.08 / 2.0))))
        << candidates[i].segments;
  }
  facet::Shape cube;
  cube.kind = facet::ShapeKind::Cube;
  EXPECT_TRUE(facet::autoTessellationCandidates(cube).empty());
}

TEST(AutoMethod, StoppingEarlyChoosesWhatTheWholeListChooses) {
  for (float shininess : {5.0f, 60.0f, 400.0f}) {
    const facet::Scene scene = sphereScene(shininess);
    const auto all = facet::autoCandidates(scene, 0, 160, 160);
    for (double tolerance : {2.0, 4.0, 8.0, 16.0}) {
      const auto early = facet::chooseAutomatically(scene, 160, 160, tolerance);
      const auto full = facet::chooseAmong(0, all, tolerance, facet::fittedAutoModel());
      ASSERT_EQ(early.size(), 1u);
      EXPECT_EQ(early[0].method, full.method) << shininess << " " << tolerance;
      EXPECT_EQ(facet::tessellationText(early[0].shape), facet::tessellationText(full.shape))
          << shininess << " " << tolerance;
      EXPECT_EQ(early[0].predictedMs, full.predictedMs);
    }
  }
}

}  // namespace
