// SPDX-License-Identifier: MIT
// Facet against the peer, the lecture's own OpenGL shaders (apps/facet_bench/peer_gl.py, moderngl
// on Mesa llvmpipe), on the lecture sphere at 64 segments: Facet's default Gouraud and its Phong
// are at least as close to the true surface as the peer's image of the same scene, by the study's
// figures (oracle::measureError against oracle::rayCast, as apps/facet_study/peer.cpp scores
// both). The peer's images were rendered once and are kept in tests/data/peer/ (its README says
// how); the test checks that each file is the image it should be before it compares.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "facet/image.hpp"
#include "facet/scene.hpp"
#include "facet_oracle/error_metrics.hpp"
#include "facet_oracle/ray_caster.hpp"
#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 256;     // the peer's --size
constexpr int kSegments = 64;  // the peer's --seg (rings: half as many)

// Facet renders on a background with alpha 0 (the study's), so its uncovered pixels are known;
// the peer clears to opaque black, which no pixel of the sphere is (its ambient alone is 0.1).
const glm::vec4 kFacetBackground{0.0f, 0.0f, 0.0f, 0.0f};
const glm::vec4 kPeerBackground{0.0f, 0.0f, 0.0f, 1.0f};

fs::path peerImagePath(ShadingMethod method) {
  return fs::path(FACET_SOURCE_DIR) / "tests/data/peer" /
         (std::string(toString(method)) + "-" + std::to_string(kSize) + "-seg" +
          std::to_string(kSegments) + ".png");
}

// The scene peer.cpp builds for a peer run (facet_study's buildScene with lectureLight): the
// lecture material, camera at (0, 0, 3) looking at the origin, 45 degrees, one point light at
// (2, 2, 1) attached to the camera with I_a = I_d = I_s = 1, no global ambient; the peer's
// ModelView, Projection and LightPosition are the same.
Scene peerScene() {
  Scene scene = lectureSphereScene(kSegments);
  scene.background = kFacetBackground;
  scene.lights[0].diffuse = scene.lights[0].specular = {1.0f, 1.0f, 1.0f, 1.0f};
  return scene;
}

// Whether the pixel at byte offset `p` of an 8-bit image differs from the background
// (measureError's "covered").
bool covers(const Image& image, std::size_t p, const glm::vec4& background) {
  for (std::size_t c = 0; c < 4; ++c)
    if (image.bytes[p + c] != std::lround(background[int(c)] * 255.0f)) return true;
  return false;
}

double coveredPixels(const Image& image, const glm::vec4& background) {
  long covered = 0;
  for (std::size_t p = 0; p < image.bytes.size(); p += 4) covered += covers(image, p, background);
  return double(covered);
}

double coveredPixels(const oracle::RayCastImage& truth) {
  long covered = 0;
  for (const int id : truth.objectId) covered += id >= 0;
  return double(covered);
}

// The centre of the highlight: the mean position of the pixels whose blue reaches 1/2, which
// only the specular term does (the diffuse term's blue is at most k_a + k_d = 0.3); (-1, -1)
// where there is none.
template <typename Blue>
glm::dvec2 highlightCentre(int width, int height, Blue blue) {
  glm::dvec2 sum(0.0);
  long n = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      if (blue(x, y) < 0.5) continue;
      sum += glm::dvec2(x, y);
      ++n;
    }
  return n ? sum / double(n) : glm::dvec2(-1.0);
}

glm::dvec2 highlightCentre(const Image& image) {
  return highlightCentre(image.width, image.height,
                         [&](int x, int y) { return image.channel(x, y, 2); });
}

glm::dvec2 highlightCentre(const oracle::RayCastImage& truth) {
  return highlightCentre(truth.width, truth.height,
                         [&](int x, int y) { return truth.color[truth.index(x, y)].b; });
}

// The mean difference (max over R, G, B, in 1/255) of two 8-bit images over the pixels both
// cover.
double meanDifference(const Image& a, const glm::vec4& backgroundA, const Image& b,
                      const glm::vec4& backgroundB) {
  double sum = 0.0;
  long n = 0;
  for (std::size_t p = 0; p < a.bytes.size() && p < b.bytes.size(); p += 4) {
    if (!covers(a, p, backgroundA) || !covers(b, p, backgroundB)) continue;
    int most = 0;
    for (std::size_t c = 0; c < 3; ++c)
      most = std::max(most, std::abs(a.bytes[p + c] - b.bytes[p + c]));
    sum += most;
    ++n;
  }
  return n ? sum / double(n) : 255.0;
}

std::string position(glm::dvec2 p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", p.x, p.y);
  return text;
}

std::string figures(const char* who, const oracle::ErrorStats& e) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%-5s p99 %5.2f  max %5.1f  mean %.4f  (1/255; %ld interior, %ld silhouette "
                "pixels, %ld covered by one image only)",
                who, e.p99, e.max, e.mean, e.interiorPixels, e.silhouettePixels,
                e.coverageMismatch);
  return line;
}

class PeerRegression : public GpuTestWithParam<ShadingMethod> {};

TEST_P(PeerRegression, FacetIsAtLeastAsCloseToTheTrueSurfaceAsThePeer) {
  const ShadingMethod method = GetParam();
  const fs::path path = peerImagePath(method);
  ASSERT_TRUE(fs::exists(path)) << path << " is missing (tests/data/peer/README.md)";
  const Image peer = readImage(path);

  const Scene scene = peerScene();
  const oracle::RayCastImage truth = oracle::rayCast(scene, kSize, kSize);
  // Gouraud with the scene's default clamp (GouraudClamp::Fragment), as the peer's shaders do:
  // the unclamped vertex colours interpolated, clamped per fragment.
  const Image facet = render(scene, kSize, kSize, method);
  const ShadingMethod other =
      method == ShadingMethod::Gouraud ? ShadingMethod::Phong : ShadingMethod::Gouraud;
  const Image facetOther = render(scene, kSize, kSize, other);

  // The data: the peer's image of this scene at this size, not some other (or a corrupt) file
  // that would make the comparison below pass trivially.
  ASSERT_EQ(peer.width, kSize) << path;
  ASSERT_EQ(peer.height, kSize) << path;
  ASSERT_EQ(peer.format, OutputFormat::Rgba8) << path;
  const double truthCovered = coveredPixels(truth);
  const double peerCovered = coveredPixels(peer, kPeerBackground);
  const oracle::ErrorStats peerError = oracle::measureError(peer, truth, kPeerBackground, 0);
  ASSERT_GT(truthCovered, kSize * kSize / 2.0);
  // The mesh's outline is a polygon inside the true circle (a 64-gon inscribed in it covers
  // 0.16% less); 1% allows for that and the pixels along the outline.
  EXPECT_NEAR(peerCovered, truthCovered, 0.01 * truthCovered)
      << path << ": " << peerCovered << " pixels covered, the true sphere " << truthCovered;
  // Covered where the sphere is, not elsewhere (a shifted or scaled sphere covers as many).
  EXPECT_LT(double(peerError.coverageMismatch), 0.01 * truthCovered)
      << path << ": " << peerError.coverageMismatch << " pixels covered by it or the truth only";
  EXPECT_GT(double(peerError.interiorPixels), 0.9 * truthCovered) << path;
  // Lit from where the scene's light is (a mirrored or flipped image covers the same pixels).
  const glm::dvec2 truthHighlight = highlightCentre(truth);
  const glm::dvec2 peerHighlight = highlightCentre(peer);
  ASSERT_GE(truthHighlight.x, 0.0);
  EXPECT_LE(glm::distance(peerHighlight, truthHighlight), 2.0)
      << path << ": the highlight's centre at " << position(peerHighlight)
      << ", the true surface's at " << position(truthHighlight);

  // Of this method (the other method's file in its place covers the same pixels and has the
  // same highlight): nearer Facet's image of this method than Facet's image of the other.
  const double toSame = meanDifference(peer, kPeerBackground, facet, kFacetBackground);
  const double toOther = meanDifference(peer, kPeerBackground, facetOther, kFacetBackground);
  EXPECT_LT(toSame, toOther) << path << ": mean difference " << toSame << "/255 to Facet's "
                             << toString(method) << ", " << toOther << "/255 to its "
                             << toString(other);

  const oracle::ErrorStats facetError = oracle::measureError(facet, truth, kFacetBackground, 0);
  const std::string report = std::string(toString(method)) + ", " + std::to_string(kSize) +
                             " px, " + std::to_string(kSegments) + " segments, interior:\n  " +
                             figures("Facet", facetError) + "\n  " + figures("peer", peerError) +
                             "\n  highlight centre: true surface " + position(truthHighlight) +
                             ", peer " + position(peerHighlight) +
                             "\n  mean difference of the peer to Facet's " + toString(method) +
                             " " + std::to_string(toSame) + "/255, to its " + toString(other) +
                             " " + std::to_string(toOther) + "/255";
  std::printf("%s\n", report.c_str());
  RecordProperty("facet_p99", std::to_string(facetError.p99));
  RecordProperty("facet_max", std::to_string(facetError.max));
  RecordProperty("facet_mean", std::to_string(facetError.mean));
  RecordProperty("peer_p99", std::to_string(peerError.p99));
  RecordProperty("peer_max", std::to_string(peerError.max));
  RecordProperty("peer_mean", std::to_string(peerError.mean));

  EXPECT_GT(double(facetError.interiorPixels), 0.9 * truthCovered);
  EXPECT_LE(facetError.p99, peerError.p99) << report;
  EXPECT_LE(facetError.max, peerError.max) << report;
}

INSTANTIATE_TEST_SUITE_P(, PeerRegression,
                         ::testing::Values(ShadingMethod::Gouraud, ShadingMethod::Phong),
                         methodName);

}  // namespace
}  // namespace facet::test
