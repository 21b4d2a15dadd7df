// The loaders' work is linear in their input, and limits are checked before the work they bound
// (docs/LIMITS.md, "Time" and "Memory"). Proven by counting work (values built, images
// expanded), not by timing.
#include <gtest/gtest.h>

#include <string>

#include "facet/errors.hpp"
#include "facet/limits.hpp"
#include "facet/scene_loader.hpp"
#include "facet/strict_json.hpp"

namespace facet {
namespace {

std::string arrayOf(std::size_t n, const std::string& element) {
  std::string text = "[";
  for (std::size_t i = 0; i < n; ++i) text += (i ? "," : "") + element;
  return text + "]";
}

std::size_t valuesRead(const std::string& text) {
  std::size_t values = 0;
  StrictJsonOptions options;
  options.valuesRead = &values;
  parseStrictJson(text, "t.json", options);
  return values;
}

TEST(StrictJsonWork, ABigArrayIsReadInOneStepPerValue) {
  // Each element {"a": 1} is two values (the object and its member): 2 n + 1 with the array.
  EXPECT_EQ(valuesRead(arrayOf(10'000, R"({"a": 1})")), 20'001u);
  EXPECT_EQ(valuesRead(arrayOf(100'000, R"({"a": 1})")), 200'001u);
}

TEST(StrictJsonWork, AnObjectOfManyKeysIsReadInOrderAndADuplicateAtItsEndIsFound) {
  std::string text = "{";
  for (int i = 0; i < 100'000; ++i) text += (i ? ",\"k" : "\"k") + std::to_string(i) + "\": 0";
  const nlohmann::ordered_json read = parseStrictJson(text + "}", "t.json");
  ASSERT_EQ(read.size(), 100'000u);
  EXPECT_EQ(read.begin().key(), "k0");
  EXPECT_EQ((--read.end()).key(), "k99999");
  EXPECT_EQ(read["k5000"], 0);
  try {
    parseStrictJson(text + ", \"k7\": 1}", "t.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.json: k7 = (given twice): duplicate key (each key may appear once per JSON "
              "object)");
  }
}

TEST(SceneLimits, TwoHundredThousandLightsAreRefusedByTheirCount) {
  const std::string text =
      R"({"lights": )" + arrayOf(200'000, R"({"type": "point", "position": [1, 2, 3]})") + "}";
  try {
    parseScene(text, "lights.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lights.json: lights = "), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(": 200000 lights; at most 16 are supported"),
              std::string::npos)
        << e.what();
  }
}

TEST(SceneLimits, MeshesOverTheImageBudgetAreRefusedBeforeAnyIsBuilt) {
  // Eight maximum-size spheres (different radii, so no mesh is shared): about 833 MiB each.
  std::string objects;
  for (int i = 0; i < 8; ++i)
    objects += std::string(i ? "," : "") + R"({"shape": "sphere", "segments": 4096,
        "rings": 2048, "radius": )" +
               std::to_string(1 + i) + "}";
  try {
    parseScene(R"({"objects": [)" + objects + "]}", "spheres.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("spheres.json: objects[4].shape = sphere: its mesh needs about 833 MiB, "
                        "and the scene's meshes before it 3330 MiB; one image may use at most "
                        "4096 MiB"),
              std::string::npos)
        << what;
  }
  // The same sphere eight times is one mesh, within the budget (its size is only checked).
  EXPECT_EQ(shapeMemoryBytes(Shape{ShapeKind::Sphere, 4096, 2048}),
            meshMemoryBytes(4097ull * 2049, 4096ull * 2048 * 6));
}

TEST(SceneLimits, ImageMemoryIsTwentyBytesAPixelOr68ForFloat) {
  EXPECT_EQ(imageMemoryBytes(16384, 16384, OutputFormat::Rgba8), 16384ull * 16384 * 20);
  EXPECT_EQ(imageMemoryBytes(100, 10, OutputFormat::Rgba32F), 68'000u);
  EXPECT_EQ(mebibytes(kImageMemoryBudget), "4096 MiB");
}

}  // namespace
}  // namespace facet
