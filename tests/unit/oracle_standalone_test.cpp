// SPDX-License-Identifier: MIT
// The oracle links no engine code (oracle/CMakeLists.txt, facet_oracle_standalone); for the
// teapot it parses assets/teapot.bpt itself, and the engine embeds its own transcription of the
// same file (engine/src/geometry/utah_teapot.cpp). The two must agree, control point for
// control point.
#include <gtest/gtest.h>

#include "facet/mesh.hpp"
#include "facet_oracle/bezier_surface.hpp"

TEST(OracleStandalone, TeapotPatchesMatchTheEngines) {
  const facet::BezierPatchSet asset = facet::oracle::teapotPatchesFromAsset();
  const facet::BezierPatchSet& engine = facet::utahTeapotPatches();
  ASSERT_EQ(asset.patches.size(), 32u);
  ASSERT_EQ(asset.patches.size(), engine.patches.size());
  for (std::size_t p = 0; p < asset.patches.size(); ++p) {
    for (std::size_t k = 0; k < 16; ++k) {
      EXPECT_EQ(asset.patches[p][k], engine.patches[p][k]) << "patch " << p << " point " << k;
    }
  }
}
