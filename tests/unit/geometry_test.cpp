// Geometry: the procedural shapes are closed where they should be, wound counter-clockwise seen
// from outside, with unit normals that agree with their faces; the teapot tessellates cleanly.
#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "facet/errors.hpp"
#include "facet/mesh.hpp"
#include "facet/scene.hpp"

namespace facet {
namespace {

// Signed volume by the divergence theorem: positive when faces are counter-clockwise from outside.
double signedVolume(const Mesh& mesh) {
  double volume = 0.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 a = mesh.positions[mesh.indices[t]];
    const glm::dvec3 b = mesh.positions[mesh.indices[t + 1]];
    const glm::dvec3 c = mesh.positions[mesh.indices[t + 2]];
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

// Every vertex normal is unit and on the same side as the faces that use it.
void expectNormalsAgreeWithFaces(const Mesh& mesh) {
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f);
  long disagreeing = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3 a = mesh.positions[mesh.indices[t]];
    const glm::vec3 face = glm::cross(mesh.positions[mesh.indices[t + 1]] - a,
                                      mesh.positions[mesh.indices[t + 2]] - a);
    if (glm::length(face) < 1e-9f) continue;
    for (int k = 0; k < 3; ++k)
      disagreeing += glm::dot(face, mesh.normals[mesh.indices[t + k]]) <= 0.0f ? 1 : 0;
  }
  EXPECT_EQ(disagreeing, 0);
}

TEST(Geometry, UvSphereHasThePeerLayoutAndEnclosesItsVolume) {
  const Mesh sphere = makeUvSphere(64, 32);
  EXPECT_EQ(sphere.positions.size(), 65u * 33u);
  EXPECT_EQ(sphere.triangleCount(), 64u * 32u * 2u);  // 4096, as the peer's --seg 64
  EXPECT_NEAR(signedVolume(sphere), 4.0 / 3.0 * M_PI, 0.02);
  expectNormalsAgreeWithFaces(sphere);
  for (std::size_t i = 0; i < sphere.positions.size(); ++i)
    EXPECT_NEAR(glm::distance(sphere.positions[i], sphere.normals[i]), 0.0f, 1e-5f);
}

TEST(Geometry, CubeTorusAndPlaneAreWoundOutward) {
  const Mesh cube = makeCube(2.0f);
  EXPECT_NEAR(signedVolume(cube), 8.0, 1e-5);
  expectNormalsAgreeWithFaces(cube);
  const Mesh torus = makeTorus(1.0f, 0.25f, 96, 48);
  EXPECT_NEAR(signedVolume(torus), 2.0 * M_PI * M_PI * 1.0 * 0.25 * 0.25, 0.01);
  expectNormalsAgreeWithFaces(torus);
  const Mesh plane = makePlane(2.0f, 4);
  expectNormalsAgreeWithFaces(plane);
  for (const glm::vec3& n : plane.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
}

TEST(Geometry, TeapotTessellatesWithFiniteOutwardNormals) {
  const Mesh teapot = tessellateBezierPatches(utahTeapotPatches(), 8);
  EXPECT_EQ(utahTeapotPatches().patches.size(), 32u);
  EXPECT_EQ(teapot.positions.size(), 32u * 9u * 9u);
  EXPECT_EQ(teapot.triangleCount(), 32u * 8u * 8u * 2u);
  for (const glm::vec3& n : teapot.normals) {
    EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-3f);
  }
  // Y up after conversion: the body spans y = 0 .. 3.15 (rim) and the lid reaches higher.
  float top = -1e9f, bottom = 1e9f;
  for (const glm::vec3& p : teapot.positions) {
    top = std::max(top, p.y);
    bottom = std::min(bottom, p.y);
  }
  EXPECT_NEAR(bottom, 0.0f, 1e-4f);
  EXPECT_GT(top, 3.5f);
  EXPECT_GT(signedVolume(teapot), 0.0);
}

TEST(Geometry, BadShapeParametersAreRejected) {
  EXPECT_THROW(makeUvSphere(2, 8), InputError);
  EXPECT_THROW(makeUvSphere(8, 1), InputError);
  EXPECT_THROW(makeTorus(1.0f, 0.0f, 8, 8), InputError);
  EXPECT_THROW(tessellateBezierPatches(utahTeapotPatches(), 0), InputError);
  EXPECT_THROW(parseBezierPatches("2\n3 3\n0 0 0\n", "bad.bpt"), InputError);
  EXPECT_THROW(parseBezierPatches("1\n3 3\n0 0 x\n", "bad.bpt"), InputError);
}

// SHADING_MODEL.md, "Vertex normals": a mesh without normals gets the normalised sum of the
// normals of the faces around each vertex (the lecture's rule); weighted sums are named options.
TEST(VertexNormals, AreTheNormalisedSumOfTheSurroundingFaceNormals) {
  // A fan of 5 triangles around p = origin, with different tilts.
  Mesh fan;
  fan.positions = {{0, 0, 0}};
  const int n = 5;
  for (int i = 0; i < n; ++i) {
    const float a = glm::radians(72.0f * static_cast<float>(i));
    fan.positions.push_back({std::cos(a), std::sin(a), 0.2f * static_cast<float>(i)});
  }
  glm::vec3 sum(0.0f);
  for (int i = 0; i < n; ++i) {
    const auto b = static_cast<std::uint32_t>(1 + i);
    const auto c = static_cast<std::uint32_t>(1 + (i + 1) % n);
    fan.indices.insert(fan.indices.end(), {0u, b, c});
    sum += glm::normalize(
        glm::cross(fan.positions[b] - fan.positions[0], fan.positions[c] - fan.positions[0]));
  }
  computeVertexNormals(fan);
  const glm::vec3 expected = glm::normalize(sum);
  EXPECT_NEAR(glm::distance(fan.normals[0], expected), 0.0f, 1e-5f);

  Mesh byArea = fan;
  computeVertexNormals(byArea, NormalWeighting::Area);
  EXPECT_GT(glm::distance(byArea.normals[0], expected), 1e-3f);  // a different, named rule
  Mesh byAngle = fan;
  computeVertexNormals(byAngle, NormalWeighting::Angle);
  EXPECT_NEAR(glm::length(byAngle.normals[0]), 1.0f, 1e-5f);
}

TEST(VertexNormals, DegenerateTrianglesContributeNothing) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  mesh.indices = {0, 1, 2, 0, 1, 3};  // the second triangle has zero area
  computeVertexNormals(mesh);
  EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(mesh.normals[3], glm::vec3(0, 0, 0));  // used only by the degenerate triangle
}

TEST(VertexNormals, RecomputedSphereNormalsApproachTheTrueNormals) {
  Mesh sphere = makeUvSphere(48, 24);
  const std::vector<glm::vec3> exact = sphere.normals;
  computeVertexNormals(sphere);
  double worst = 0.0;
  // Away from the seam and the poles, where the UV sphere duplicates or collapses vertices.
  for (std::size_t i = 0; i < exact.size(); ++i)
    if (std::abs(exact[i].y) < 0.9f &&
        !(std::abs(sphere.positions[i].z) < 1e-5f && sphere.positions[i].x > 0.0f))
      worst = std::max(worst, static_cast<double>(glm::distance(sphere.normals[i], exact[i])));
  EXPECT_LT(worst, 0.01);
}

// The topology behind the automatic culling of hidden back faces.
TEST(Geometry, ClosedOutwardMeshesAreRecognised) {
  EXPECT_TRUE(isClosedOutward(makeUvSphere(64, 32)));  // seam and poles welded
  EXPECT_TRUE(isClosedOutward(makeUvSphere(3, 2)));
  EXPECT_TRUE(isClosedOutward(makeTorus(1.0f, 0.25f, 48, 24)));
  EXPECT_TRUE(isClosedOutward(makeCube(2.0f)));  // 24 vertices: faces share positions only
  EXPECT_FALSE(isClosedOutward(makePlane(2.0f, 4)));
  EXPECT_FALSE(isClosedOutward(Mesh{}));

  Mesh holed = makeCube(2.0f);
  holed.indices.resize(holed.indices.size() - 3);  // one triangle missing
  EXPECT_FALSE(isClosedOutward(holed));

  Mesh inverted = makeCube(2.0f);
  for (std::size_t t = 0; t < inverted.indices.size(); t += 3)
    std::swap(inverted.indices[t + 1], inverted.indices[t + 2]);
  EXPECT_FALSE(isClosedOutward(inverted));  // closed, but wound inwards

  Mesh flipped = makeCube(2.0f);
  std::swap(flipped.indices[1], flipped.indices[2]);  // one face wound against its neighbours
  EXPECT_FALSE(isClosedOutward(flipped));

  Mesh doubled = makeCube(2.0f);  // a face drawn twice: an edge shared by three faces
  doubled.indices.insert(doubled.indices.end(), doubled.indices.begin(),
                         doubled.indices.begin() + 3);
  EXPECT_FALSE(isClosedOutward(doubled));

  Mesh broken = makeCube(2.0f);
  broken.positions[0].x = std::nanf("");
  EXPECT_FALSE(isClosedOutward(broken));
}

}  // namespace
}  // namespace facet
