// SPDX-License-Identifier: MIT
// The typed pipeline key (engine/src/pipeline_key.hpp), without a device: its specialization
// data uses the constant IDs of shaders/spec_constants.h, which lighting.glsl declares by the
// same names and nowhere by number; equal keys hash equal.
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "gpu_layout.hpp"
#include "pipeline_key.hpp"
#include "spec_constants.h"

namespace facet {
namespace {

PipelineKey sampleKey() {
  PipelineKey key;
  key.method = ShadingMethod::Gouraud;
  key.lightCount = 3;
  key.lightKinds = 0b100100;
  key.sides = pipeline::Sides::Two;
  key.specular = pipeline::Specular::Off;
  key.flatAssembly = pipeline::FlatAssembly::GeometryStage;
  key.lightAttenuated = 0b010;
  key.lightGltfFalloff = 0b100;
  key.gouraudClamp = GouraudClamp::Vertex;
  key.surface = gpu::kSurfaceDraw | gpu::kSurfaceBaseColor | gpu::kSurfaceMask;
  return key;
}

TEST(RenderPipelineKey, SpecializationDataIsIndexedByTheSharedIds) {
  const SpecializationData data = sampleKey().specialization();
  const VkSpecializationInfo info = data.info();
  ASSERT_EQ(info.mapEntryCount, static_cast<std::uint32_t>(FACET_SC_COUNT));
  EXPECT_EQ(info.dataSize, FACET_SC_COUNT * sizeof(std::uint32_t));
  std::set<std::uint32_t> ids;
  for (std::uint32_t i = 0; i < info.mapEntryCount; ++i) {
    const VkSpecializationMapEntry& entry = info.pMapEntries[i];
    ids.insert(entry.constantID);
    EXPECT_EQ(entry.size, sizeof(std::uint32_t));
    EXPECT_LE(entry.offset + entry.size, info.dataSize);
  }
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(FACET_SC_COUNT));
  const auto value = [&](std::uint32_t id) {
    for (std::uint32_t i = 0; i < info.mapEntryCount; ++i)
      if (info.pMapEntries[i].constantID == id)
        return static_cast<const std::uint32_t*>(info.pData)[info.pMapEntries[i].offset / 4];
    ADD_FAILURE() << "no constant " << id;
    return 0xFFFFFFFFu;
  };
  EXPECT_EQ(value(FACET_SC_METHOD), 1u);
  EXPECT_EQ(value(FACET_SC_LIGHT_COUNT), 3u);
  EXPECT_EQ(value(FACET_SC_LIGHT_KINDS), 0b100100u);
  EXPECT_EQ(value(FACET_SC_TWO_SIDED), VK_TRUE);
  EXPECT_EQ(value(FACET_SC_SPECULAR), VK_FALSE);
  EXPECT_EQ(value(FACET_SC_FLAT_IN_GEOMETRY_STAGE), VK_TRUE);
  EXPECT_EQ(value(FACET_SC_LIGHT_ATTENUATED), 0b010u);
  EXPECT_EQ(value(FACET_SC_LIGHT_GLTF_FALLOFF), 0b100u);
  EXPECT_EQ(value(FACET_SC_GOURAUD_CLAMP_VERTEX), VK_TRUE);
  // The surface-draw marker picks modules; the shaders see only the feature bits.
  EXPECT_EQ(value(FACET_SC_SURFACE_FEATURES), gpu::kSurfaceBaseColor | gpu::kSurfaceMask);
}

TEST(RenderPipelineKey, DefaultKeyIsPlainPhong) {
  const SpecializationData data = PipelineKey{}.specialization();
  EXPECT_EQ(data.values[FACET_SC_METHOD], 2u);
  EXPECT_EQ(data.values[FACET_SC_SPECULAR], VK_TRUE);
  EXPECT_EQ(data.values[FACET_SC_TWO_SIDED], VK_FALSE);
  EXPECT_EQ(data.values[FACET_SC_GOURAUD_CLAMP_VERTEX], VK_FALSE);
}

TEST(RenderPipelineKey, EqualKeysHashEqualAndEveryFieldCounts) {
  const PipelineKeyHash hash;
  EXPECT_EQ(sampleKey(), sampleKey());
  EXPECT_EQ(hash(sampleKey()), hash(sampleKey()));
  PipelineKey other = sampleKey();
  other.cullMode = CullMode::Back;
  EXPECT_FALSE(other == sampleKey());
  other = sampleKey();
  other.blend = pipeline::Blend::Translucent;
  EXPECT_FALSE(other == sampleKey());
  other = sampleKey();
  other.samples = pipeline::Samples::Four;
  EXPECT_FALSE(other == sampleKey());
  other = sampleKey();
  other.packedSlots = 8;
  EXPECT_FALSE(other == sampleKey());
  EXPECT_NE(hash(other), hash(sampleKey()));
}

// The IDs are written once: lighting.glsl names every constant_id by its FACET_SC_ macro.
TEST(RenderPipelineKey, ShadersDeclareConstantsByTheSharedNames) {
  std::ifstream file(std::string(FACET_SOURCE_DIR) + "/shaders/lighting.glsl");
  ASSERT_TRUE(file) << "shaders/lighting.glsl";
  std::stringstream text;
  text << file.rdbuf();
  const std::string source = text.str();
  // A line-by-line scan, not std::regex: GCC 12's <regex> trips -Wmaybe-uninitialized under
  // the sanitizer build's -O2.
  std::set<std::string> names;
  std::istringstream lines(source);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string layout, equals, id, qualifier, type, name;
    if (!(words >> layout >> equals >> id >> qualifier >> type >> name)) continue;
    if (layout != "layout(constant_id" || equals != "=" || qualifier != "const") continue;
    ASSERT_FALSE(id.empty());
    ASSERT_EQ(id.back(), ')') << line;
    id.pop_back();
    EXPECT_EQ(id, "FACET_SC_" + name) << line;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(FACET_SC_COUNT));
}

}  // namespace
}  // namespace facet
