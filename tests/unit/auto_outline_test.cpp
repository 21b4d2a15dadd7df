// The outline in the automatic choice (docs/STUDY.md, "The outline"): the predicted gap between
// a tessellation's polygonal outline and the true surface's, the choice that keeps it within
// --outline-tolerance, and the gap of that choice measured with the oracle's ray cast.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../../apps/facet_study/outline_measure.hpp"
#include "auto/auto_candidates.hpp"
#include "auto/auto_features.hpp"
#include "auto/tessellation_ladder.hpp"
#include "facet/auto_method.hpp"
#include "facet/errors.hpp"
#include "facet/mesh.hpp"
#include "facet/scene.hpp"
#include "facet/scene_loader.hpp"

namespace {

facet::Scene oneObject(facet::ShapeKind kind) {
  facet::Scene scene;
  scene.camera.position = {0.0f, 0.0f, 3.0f};
  facet::Light light;
  light.position = {2.0f, 2.0f, 1.0f, 1.0f};
  scene.lights.push_back(light);
  facet::Object object;
  object.name = "thing";
  object.shape.kind = kind;
  if (kind == facet::ShapeKind::Torus) {
    object.shape.majorRadius = 1.0f;
    object.shape.minorRadius = 0.4f;
  }
  if (kind != facet::ShapeKind::Mesh) object.mesh = facet::buildMesh(object.shape);
  scene.objects.push_back(object);
  return scene;
}

facet::AutoFeatures featuresAt(const facet::Scene& scene, const facet::Shape& shape, int size) {
  facet::Object object = scene.objects[0];
  object.shape = shape;
  object.mesh = facet::buildMesh(shape);
  return facet::measureFeatures(scene, object, *object.mesh, size, size);
}

facet::Scene lectureSphere() {
  return facet::loadSceneFile(FACET_SOURCE_DIR "/scenes/lecture_sphere.json");
}

TEST(AutoOutline, ASpheresGapIsItsChordsSagittaOnScreen) {
  facet::Scene scene = oneObject(facet::ShapeKind::Sphere);
  facet::Shape shape = scene.objects[0].shape;
  shape.segments = 20;
  shape.rings = 10;
  // Orthographic, 4 units over 512 pixels: 128 px per unit. A 20-gon's sagitta is
  // 1 - cos(9 degrees) = 0.0123117 of the radius; in the worst orientation the outline crosses a
  // 18 x 18 degree cell's middle, 1 - cos(9 degrees)^2 = 0.0244717 inside: 3.1324 px.
  scene.camera.projection = facet::Camera::Projection::Orthographic;
  scene.camera.orthoHeight = 4.0f;
  const facet::AutoFeatures ortho = featuresAt(scene, shape, 512);
  EXPECT_NEAR(ortho.outlinePx, 3.1324, 1e-3);
  EXPECT_NEAR(ortho.outlineP99Px, 3.1324, 1e-3);
  // The lecture's view, 1024 px: focal 512 / tan(22.5 degrees) = 1236.077 px; the silhouette's
  // rays are sqrt(3^2 - 1) = 2.8284 long at asin(1/3) off the axis, cos^2 = 8/9: 491.644 px per
  // unit across them; 12.031 px.
  scene.camera.projection = facet::Camera::Projection::Perspective;
  const facet::AutoFeatures lecture = featuresAt(scene, shape, 1024);
  EXPECT_NEAR(lecture.outlinePx, 12.031, 5e-3);
  // Coarser rings widen the cell: 20 x 5, 1 - cos(9 degrees) cos(18 degrees) = 0.0606480.
  shape.rings = 5;
  EXPECT_NEAR(
      featuresAt(scene, shape, 1024).outlinePx,
      491.644 * (1.0 - std::cos(0.05 * std::numbers::pi) * std::cos(0.1 * std::numbers::pi)), 0.02);
}

TEST(AutoOutline, AFinerTessellationNeverHasALargerGap) {
  for (facet::ShapeKind kind :
       {facet::ShapeKind::Sphere, facet::ShapeKind::Torus, facet::ShapeKind::Teapot}) {
    const facet::Scene scene = oneObject(kind);
    double previous = 1e300;
    const auto ladder = facet::tessellationLadder(scene.objects[0].shape);
    ASSERT_FALSE(ladder.empty());
    for (const facet::Shape& shape : ladder) {
      const facet::AutoFeatures f = featuresAt(scene, shape, 128);
      EXPECT_GT(f.outlinePx, 0.0) << facet::tessellationText(shape);
      EXPECT_LE(f.outlinePx, previous)
          << facet::toString(kind) << " " << facet::tessellationText(shape);
      EXPECT_LE(f.outlineP99Px, f.outlinePx);
      previous = f.outlinePx;
    }
  }
}

TEST(AutoOutline, PlanesCubesAndMeshesHaveNoGap) {
  for (facet::ShapeKind kind :
       {facet::ShapeKind::Plane, facet::ShapeKind::Cube, facet::ShapeKind::Mesh}) {
    facet::Scene scene = oneObject(kind);
    if (kind == facet::ShapeKind::Mesh) {
      facet::Shape sphere;
      sphere.kind = facet::ShapeKind::Sphere;
      sphere.segments = 8;
      sphere.rings = 4;
      scene.objects[0].mesh = facet::buildMesh(sphere);  // a coarse mesh, but its own truth
    }
    const facet::AutoFeatures f =
        facet::measureFeatures(scene, scene.objects[0], *scene.objects[0].mesh, 256, 256);
    EXPECT_EQ(f.outlinePx, 0.0) << facet::toString(kind);
    EXPECT_EQ(f.outlineP99Px, 0.0) << facet::toString(kind);
  }
}

TEST(AutoOutline, ATightOutlineToleranceTakesMoreSegmentsAndIsPrinted) {
  const facet::Scene scene = lectureSphere();
  const auto loose = facet::chooseAutomatically(scene, 512, 512, {16.0, facet::kOutlineIgnored});
  const auto tight = facet::chooseAutomatically(scene, 512, 512, {16.0, 0.5});
  ASSERT_EQ(loose.size(), 1u);
  ASSERT_EQ(tight.size(), 1u);
  EXPECT_GT(tight[0].shape.segments, loose[0].shape.segments);
  EXPECT_GT(loose[0].predictedOutlinePx, 0.5);
  EXPECT_TRUE(tight[0].meetsTolerance);
  EXPECT_TRUE(tight[0].meetsOutline);
  EXPECT_LE(tight[0].predictedOutlinePx, 0.5);
  EXPECT_LE(tight[0].predictedError, 16.0);
  // The default outline tolerance is the tight one.
  const auto byDefault = facet::chooseAutomatically(scene, 512, 512, 16.0);
  EXPECT_EQ(byDefault[0].shape.segments, tight[0].shape.segments);

  const std::string line = facet::describeChoice(scene, tight[0], {16.0, 0.5});
  EXPECT_NE(line.find("predicted p99 "), std::string::npos) << line;
  EXPECT_NE(line.find("<= 16"), std::string::npos) << line;
  EXPECT_NE(line.find("outline "), std::string::npos) << line;
  EXPECT_NE(line.find(" px (p99 "), std::string::npos) << line;
  EXPECT_NE(line.find("<= 0.5"), std::string::npos) << line;
  const std::string ignored =
      facet::describeChoice(scene, loose[0], {16.0, facet::kOutlineIgnored});
  EXPECT_NE(ignored.find("(ignored)"), std::string::npos) << ignored;
}

TEST(AutoOutline, NothingWithinTheOutlineTakesTheFinestOutline) {
  const facet::Scene scene = lectureSphere();
  // 0.001 px is out of reach of every candidate: the one of least gap is used.
  const auto choices = facet::chooseAutomatically(scene, 256, 256, {16.0, 0.001});
  ASSERT_EQ(choices.size(), 1u);
  EXPECT_FALSE(choices[0].meetsTolerance);
  EXPECT_FALSE(choices[0].meetsOutline);
  const auto candidates = facet::autoCandidates(scene, 0, 256, 256);
  double least = 1e300;
  for (const auto& c : candidates) least = std::min(least, c.features.outlinePx);
  EXPECT_EQ(choices[0].predictedOutlinePx, least);
  EXPECT_NE(facet::describeChoice(scene, choices[0], {16.0, 0.001}).find("most accurate"),
            std::string::npos);
}

TEST(AutoOutline, ABadOutlineToleranceIsRejected) {
  const facet::Scene scene = oneObject(facet::ShapeKind::Sphere);
  EXPECT_THROW(facet::chooseAutomatically(scene, 64, 64, {4.0, 0.0}), facet::InputError);
  EXPECT_THROW(facet::chooseAutomatically(scene, 64, 64, {4.0, -1.0}), facet::InputError);
  EXPECT_THROW(facet::chooseAutomatically(scene, 64, 64, {4.0, std::nan("")}), facet::InputError);
}

// The case, measured against the analytic ray cast (the study's own measurement): the
// lecture sphere at 1024 x 1024 with E = 16. Ignoring the outline, the choice's outline lies
// more than 0.5 px inside the circle; with the default outline tolerance it is within 0.5 px.
TEST(AutoOutline, TheLectureSphereAt1024WithE16HasItsMeasuredOutlineWithinHalfAPixel) {
  facet::Scene before = lectureSphere();
  facet::applyChoices(
      before, facet::chooseAutomatically(before, 1024, 1024, {16.0, facet::kOutlineIgnored}));
  const facet::study::OutlineMeasure ignored = facet::study::measureOutline(before, 0, 1024, 1024);
  EXPECT_GT(ignored.maxPx, 0.5);

  facet::Scene after = lectureSphere();
  const auto choices = facet::chooseAutomatically(after, 1024, 1024, 16.0);
  facet::applyChoices(after, choices);
  const facet::study::OutlineMeasure measured = facet::study::measureOutline(after, 0, 1024, 1024);
  EXPECT_GT(measured.directions, 2000);
  EXPECT_LE(measured.maxPx, 0.5) << facet::describeChoice(after, choices[0], 16.0);
  EXPECT_LE(measured.maxPx, choices[0].predictedOutlinePx);  // the estimate is a bound
}

// The estimate against the ray cast over a range of tessellations in the lecture's view: a bound
// (never under the measured gap), and not a loose one (the view is near the worst orientation).
TEST(AutoOutline, TheEstimateBoundsTheMeasuredGapOfTheLectureSphere) {
  for (int segments : {20, 32, 48, 64}) {
    facet::Scene scene = lectureSphere();
    facet::Object& sphere = scene.objects[0];
    sphere.shape.segments = segments;
    sphere.shape.rings = segments / 2;
    sphere.mesh = facet::buildMesh(sphere.shape);
    const facet::AutoFeatures f = facet::measureFeatures(scene, sphere, *sphere.mesh, 1024, 1024);
    const facet::study::OutlineMeasure measured =
        facet::study::measureOutline(scene, 0, 1024, 1024);
    EXPECT_LE(measured.maxPx, f.outlinePx) << segments;
    EXPECT_GE(measured.maxPx, 0.6 * f.outlinePx) << segments;
    std::printf("segments %d: predicted %.3f px, measured max %.3f p99 %.3f px\n", segments,
                f.outlinePx, measured.maxPx, measured.p99Px);
  }
}

}  // namespace
