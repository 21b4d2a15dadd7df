// Image assertions against the CPU reference, with the suite's tolerances. On failure the actual,
// expected and diff images are written next to the test binary (test-failures/) and named in
// the failure message.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "facet/image.hpp"
#include "facet_oracle/ray_caster.hpp"
#include "facet_oracle/reference_renderer.hpp"

namespace facet::test {

// The tolerances of the suite (docs/TESTING.md):
//  - interior (not within one pixel of a triangle edge or silhouette): at least 99.9% of the
//    pixels within 2/255 in every channel, and all within 8/255;
//  - next to edges: at most 0.5% of those pixels more than 8/255 off (coverage decided
//    differently by the two rasterisers).
struct Tolerance {
  double interiorClose = 2.0;  // in 1/255
  double interiorShareClose = 0.999;
  double interiorMax = 8.0;
  double edgeMax = 8.0;
  double edgeShareOver = 0.005;
};

struct Comparison {
  long interiorPixels = 0;
  long edgePixels = 0;
  long interiorOverClose = 0;
  long interiorOverMax = 0;
  long edgeOverMax = 0;
  double interiorMaxDiff = 0.0;  // in 1/255
  double interiorMeanDiff = 0.0;
  std::string summary() const;
};

// Per-pixel difference (max over RGBA, in 1/255) of `actual` against the reference's values.
Comparison compare(const Image& actual, const oracle::ReferenceImage& expected,
                   const Tolerance& tolerance = {});

// Writes actual / expected / diff PNGs under test-failures/<name>-*.png; returns their paths.
std::string writeFailureImages(const std::string& name, const Image& actual,
                               const oracle::ReferenceImage& expected);

::testing::AssertionResult matchesReference(const Image& actual,
                                            const oracle::ReferenceImage& expected,
                                            const Tolerance& tolerance = {});

// Pixel (x, y) of an 8-bit image as 0..255 values.
struct Rgba8 {
  int r, g, b, a;
};
Rgba8 pixel(const Image& image, int x, int y);

// The name of the running test, usable as a file name.
std::string currentTestName();

}  // namespace facet::test

#define EXPECT_MATCHES_REFERENCE(actual, expected) \
  EXPECT_TRUE(::facet::test::matchesReference((actual), (expected)))
