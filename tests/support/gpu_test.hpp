// The shared Vulkan renderer of the test suite and the fixture every GPU test derives from.
// Validation (core + synchronization) is always on; a message during a test fails that test.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "facet/errors.hpp"
#include "facet/renderer.hpp"
#include "image_compare.hpp"

namespace facet::test {

// One renderer per test process: creating a Vulkan instance with validation costs ~0.3 s.
Renderer& sharedRenderer();
// Validation messages received since the last call.
std::vector<std::string> takeValidationMessages();

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  Renderer& renderer() { return sharedRenderer(); }

  // Renders on the device and with the CPU reference, and expects them to match within the
  // suite's tolerances. Returns the device image for further checks.
  Image renderAndCompare(const Scene& scene, int width, int height,
                         std::optional<ShadingMethod> method = {},
                         OutputFormat format = OutputFormat::Rgba8, int samples = 1);
  Image render(const Scene& scene, int width, int height, std::optional<ShadingMethod> method = {},
               OutputFormat format = OutputFormat::Rgba8, int samples = 1);
};

template <typename Param>
class GpuTestWithParam : public GpuTest, public ::testing::WithParamInterface<Param> {};

}  // namespace facet::test
