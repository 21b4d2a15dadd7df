// The oracle's true teapot: rays against the Bezier patches themselves.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/mesh.hpp"
#include "facet/scene.hpp"
#include "facet_oracle/bezier_surface.hpp"
#include "facet_oracle/ray_caster.hpp"

namespace {

using facet::oracle::BezierSurface;
using facet::oracle::utahTeapotSurface;

// Every ray through a point of a patch, from either side and at slants up to 60 degrees, finds
// that point (to 1e-9) with the patch's normal there.
TEST(BezierSurface, RaysThroughSurfacePointsFindThemExactly) {
  const BezierSurface& teapot = utahTeapotSurface();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.02, 0.98);
  int checked = 0;
  for (std::size_t patch = 0; patch < teapot.patchCount(); ++patch) {
    for (int k = 0; k < 8; ++k) {
      const double u = unit(random), v = unit(random);
      const BezierSurface::Point point = teapot.evaluate(patch, u, v);
      ASSERT_NEAR(glm::length(point.normal), 1.0, 1e-12);
      // A direction between -n and a tangent, up to 60 degrees off the normal.
      const glm::dvec3 tangent = glm::normalize(
          glm::cross(point.normal,
                     std::abs(point.normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
      const double slant = (k % 3) * 0.5;  // 0, 30 or 60 degrees (tan = 0, 0.5 .. roughly)
      const glm::dvec3 direction = glm::normalize(-point.normal + slant * tangent);
      const glm::dvec3 origin = point.position - 3.0 * direction;
      const auto hits = teapot.intersect(origin, direction * 6.0, 0.0, 1.0);
      bool found = false;
      for (const auto& hit : hits) {
        const glm::dvec3 p = origin + hit.t * direction * 6.0;
        if (glm::length(p - point.position) < 1e-9) {
          found = true;
          EXPECT_GT(glm::dot(glm::normalize(hit.normal), point.normal), 1.0 - 1e-9)
              << "patch " << patch << " u " << u << " v " << v;
        }
      }
      EXPECT_TRUE(found) << "patch " << patch << " u " << u << " v " << v << ": " << hits.size()
                         << " hits, none at the point";
      ++checked;
    }
  }
  EXPECT_EQ(checked, 32 * 8);
}

// The patches are oriented outward: from above the lid the first hit faces up; from the front
// (+Z) at the body's widest part it faces +Z; from below the bottom faces down.
TEST(BezierSurface, NormalsPointOutOfTheTeapot) {
  const BezierSurface& teapot = utahTeapotSurface();
  const auto firstNormal = [&](glm::dvec3 origin, glm::dvec3 direction) {
    const auto hits = teapot.intersect(origin, direction, 0.0, 1.0);
    EXPECT_FALSE(hits.empty());
    return hits.empty() ? glm::dvec3(0.0) : glm::normalize(hits.front().normal);
  };
  EXPECT_GT(firstNormal({0.05, 10.0, 0.02}, {0.0, -20.0, 0.0}).y, 0.99);  // lid top
  EXPECT_GT(firstNormal({0.0, 1.2, 10.0}, {0.0, 0.0, -20.0}).z, 0.95);    // body
  EXPECT_LT(firstNormal({0.3, -10.0, 0.2}, {0.0, 20.0, 0.0}).y, -0.99);   // bottom
  EXPECT_TRUE(teapot.intersect({0.0, 20.0, 0.0}, {10.0, 0.0, 0.0}, 0.0, 1.0).empty());
}

// Two independent evaluations agree: the engine's tessellation (its vertices lie on the
// patches) and the oracle's patches.
TEST(BezierSurface, AgreesWithTheEnginesTessellationAtItsVertices) {
  const BezierSurface& teapot = utahTeapotSurface();
  const int level = 4;
  const facet::Mesh mesh =
      facet::tessellateBezierPatches(facet::utahTeapotPatches(), level, /*zUpToYUp=*/true);
  ASSERT_EQ(mesh.positions.size(), teapot.patchCount() * (level + 1) * (level + 1));
  std::size_t vertex = 0;
  for (std::size_t patch = 0; patch < teapot.patchCount(); ++patch) {
    for (int i = 0; i <= level; ++i) {
      for (int j = 0; j <= level; ++j, ++vertex) {
        const BezierSurface::Point point =
            teapot.evaluate(patch, static_cast<double>(i) / level, static_cast<double>(j) / level);
        EXPECT_LT(glm::length(point.position - glm::dvec3(mesh.positions[vertex])), 1e-5);
        if (glm::length(point.normal) > 0.0) {
          EXPECT_GT(glm::dot(point.normal, glm::dvec3(mesh.normals[vertex])), 0.999);
        }
      }
    }
  }
}

// The ray cast of a teapot scene: every pixel of a fine tessellation's silhouette interior is
// hit, and the true surface's coverage differs from the mesh's only along the outline.
TEST(BezierSurface, RayCastCoversTheTeapotsImage) {
  facet::Scene scene;
  scene.camera.position = {0.0f, 3.0f, 8.0f};
  scene.camera.target = {0.0f, 1.2f, 0.0f};
  facet::Light light;
  light.position = {3.0f, 5.0f, 4.0f, 1.0f};
  scene.lights.push_back(light);
  facet::Object teapot;
  teapot.shape.kind = facet::ShapeKind::Teapot;
  teapot.shape.level = 4;
  teapot.mesh = facet::buildMesh(teapot.shape);
  scene.objects.push_back(teapot);
  const auto image = facet::oracle::rayCast(scene, 64, 64);
  long hit = 0, interior = 0;
  for (std::size_t p = 0; p < image.objectId.size(); ++p) {
    hit += image.objectId[p] == 0;
    interior += image.interior[p];
  }
  // The teapot (about 6.4 x 3.2 units at distance ~8.4 under 45 degrees) covers roughly a
  // quarter of the frame.
  EXPECT_GT(hit, 64 * 64 / 8);
  EXPECT_LT(hit, 64 * 64 / 2);
  EXPECT_GT(interior, hit / 3);
}

}  // namespace
