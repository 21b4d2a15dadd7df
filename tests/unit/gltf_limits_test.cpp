// The glTF loader is linear in its input, and its counts are checked before the work they bound
// (docs/GLTF.md, "Hostile input"; docs/LIMITS.md, "Time"). Proven by counting the loader's work
// (JSON values built, nodes visited, primitives converted, objects made), not by timing. The
// hostile files are written here as JSON text.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "../../engine/src/gltf/load_work.hpp"
#include "../support/gltf_writer.hpp"
#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "facet/strict_json.hpp"

namespace facet {
namespace {

// Three positions of one triangle, base64 (nine floats: 0,0,0 1,0,0 0,1,0).
const std::string kTriangleUri =
    "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";

std::string repeated(std::size_t n, const std::string& element) {
  std::string text;
  text.reserve(n * (element.size() + 1));
  for (std::size_t i = 0; i < n; ++i) {
    if (i) text += ',';
    text += element;
  }
  return text;
}

// A glTF of one triangle mesh (of `primitives` primitives) with the given nodes, scene roots and
// extra top-level members.
std::string document(const std::string& nodes, const std::string& roots, std::size_t primitives = 1,
                     const std::string& extra = "") {
  return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [)" + roots + R"(]}], "nodes": [)" +
         nodes + R"(], "meshes": [{"primitives": [)" +
         repeated(primitives, R"({"attributes": {"POSITION": 0}})") +
         R"(]}], "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
         "bufferViews": [{"buffer": 0, "byteLength": 36}],
         "buffers": [{"byteLength": 36, "uri": ")" +
         kTriangleUri + "\"}]" + extra + "}";
}

std::string indices(std::size_t n) {
  std::string text;
  for (std::size_t i = 0; i < n; ++i) {
    if (i) text += ',';
    text += std::to_string(i);
  }
  return text;
}

// Node i has child i + 1; the last one draws the mesh.
std::string chain(std::size_t n) {
  std::string nodes;
  for (std::size_t i = 0; i + 1 < n; ++i)
    nodes.append(R"({"children": [)").append(std::to_string(i + 1)).append("]},");
  return document(nodes + R"({"mesh": 0})", "0");
}

// n nodes that all draw the one mesh, every one a root of the scene.
std::string instances(std::size_t n, std::size_t primitives = 1) {
  return document(repeated(n, R"({"mesh": 0})"), indices(n), primitives);
}

struct Load {
  gltf::LoadWork work;
  std::string error;  // empty: loaded
  std::size_t objects = 0;
};

Load load(const std::string& text, const GltfOptions& options = {}) {
  Load result;
  try {
    const GltfModel model =
        gltf::parseGltfCounted(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(),
                               "t.gltf", {}, options, &result.work);
    result.objects = model.scene.objects.size();
  } catch (const InputError& e) {
    result.error = e.what();
  }
  return result;
}

TEST(GltfWork, TheJsonIsReadInOneStepPerValue) {
  // Each empty material {} is one value: ten times the materials, ten times the added values.
  const Load small = load(
      document(R"({"mesh": 0})", "0", 1, R"(, "materials": [)" + repeated(10'000, "{}") + "]"));
  const Load large = load(
      document(R"({"mesh": 0})", "0", 1, R"(, "materials": [)" + repeated(100'000, "{}") + "]"));
  EXPECT_EQ(small.error, "");
  EXPECT_EQ(large.error, "");
  EXPECT_EQ(large.work.jsonValues - small.work.jsonValues, 90'000u);
}

TEST(GltfWork, FourHundredThousandMaterialsAreRefusedByTheirCountBeforeTinygltf) {
  const std::string text =
      document(R"({"mesh": 0})", "0", 1, R"(, "materials": [)" + repeated(400'000, "{}") + "]");
  const Load refused = load(text);
  EXPECT_EQ(refused.error, "t.gltf: materials = 400000 entries: more than the limit of 100000");
  const Load one = load(document(R"({"mesh": 0})", "0", 1, R"(, "materials": [{}])"));
  EXPECT_EQ(refused.work.jsonValues - one.work.jsonValues, 399'999u);
  EXPECT_EQ(refused.work.nodesVisited, 0u);
}

TEST(GltfWork, ADeepChainOfNodesIsWalkedOnceEach) {
  for (const std::size_t n : {10'000u, 99'990u}) {
    const Load chained = load(chain(n));
    EXPECT_EQ(chained.error, "") << n;
    EXPECT_EQ(chained.objects, 1u) << n;
    EXPECT_EQ(chained.work.nodesVisited, n);
    EXPECT_EQ(chained.work.primitivesConverted, 1u);
  }
  // The chain has one more node than the limit allows: refused by the count.
  EXPECT_EQ(load(chain(100'001)).error,
            "t.gltf: nodes = 100001 entries: more than the limit of 100000");
}

TEST(GltfWork, InstancesShareOnePrimitiveAndEachIsOneObject) {
  const Load loaded = load(instances(10'000));
  EXPECT_EQ(loaded.error, "");
  EXPECT_EQ(loaded.objects, 10'000u);
  EXPECT_EQ(loaded.work.nodesVisited, 10'000u);
  EXPECT_EQ(loaded.work.primitivesCounted, 10'000u);
  EXPECT_EQ(loaded.work.primitivesConverted, 1u);
  EXPECT_EQ(loaded.work.objectsMade, 10'000u);
}

TEST(GltfWork, InstancedPrimitivesOverTheLimitAreRefusedBeforeAnyIsConverted) {
  const Load refused = load(instances(65'537));
  EXPECT_EQ(refused.error,
            "t.gltf: nodes[65536] = nodes[65536]: more than 65536 primitives to draw");
  EXPECT_EQ(refused.work.primitivesCounted, 65'537u);
  EXPECT_EQ(refused.work.primitivesConverted, 0u);
  EXPECT_EQ(refused.work.objectsMade, 0u);
  // The same count from the primitives of one node's mesh.
  const Load many = load(instances(1, 65'537));
  EXPECT_EQ(many.error, "t.gltf: nodes[0] = nodes[0]: more than 65536 primitives to draw");
  EXPECT_EQ(many.work.primitivesConverted, 0u);
  // 40 nodes of a mesh of 2,000 primitives: 80,000 to draw, refused at the 33rd node.
  const Load product = load(instances(40, 2'000));
  EXPECT_EQ(product.error, "t.gltf: nodes[32] = nodes[32]: more than 65536 primitives to draw");
  EXPECT_EQ(product.work.nodesVisited, 33u);
  EXPECT_EQ(product.work.primitivesConverted, 0u);
}

TEST(GltfWork, AKeyGivenTwiceIsRefused) {
  // tinygltf would keep one of the two silently; the precheck must see what tinygltf sees.
  EXPECT_EQ(load(document(R"({"mesh": 0, "mesh": 0})", "0")).error,
            "t.gltf: nodes[0].mesh = (given twice): duplicate key (each key may appear once per "
            "JSON object)");
}

TEST(GltfWork, CommentsAreNotGltf) {
  EXPECT_EQ(load("// a comment\n" + instances(1))
                .error.rfind("t.gltf: (document) = JSON: invalid "
                             "JSON: parse error at line 1",
                             0),
            0u);
}

TEST(JsonDocument, NestingPastTheLimitIsThrownForTheCallerToWord) {
  try {
    parseJsonDocument("[[[1]]]", "t.json", 2);
    FAIL() << "no error";
  } catch (const JsonTooDeep& e) {
    EXPECT_EQ(e.depth(), 3u);
    EXPECT_EQ(e.limit(), 2u);
  }
  std::size_t values = 0;
  EXPECT_EQ(parseJsonDocument("[[1, 2]]", "t.json", 2, &values).dump(), "[[1,2]]");
  EXPECT_EQ(values, 4u);
  EXPECT_THROW(parseJsonDocument("[1] // no comments", "t.json", 2), nlohmann::json::parse_error);
}

// ---- Textures: checked on their headers, before any pixel is decoded --------------------------

// The triangle with TEXCOORD_0 (all zeros: an accessor without a buffer view), its material's
// base colour from image 0 and its emission from image 1, both PNGs of w x h texels.
std::string texturedTriangle(int w, int h) {
  const std::string png = test::pngBytes(w, h, 4, 8, std::vector<std::uint16_t>(w * h * 4, 7));
  const std::string uri = "data:image/png;base64," + test::base64(png);
  return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}},
                   "emissiveTexture": {"index": 1}}],
    "textures": [{"source": 0}, {"source": 1}],
    "images": [{"uri": ")" +
         uri + R"("}, {"uri": ")" + uri + R"("}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"componentType": 5126, "count": 3, "type": "VEC2"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "buffers": [{"byteLength": 36, "uri": ")" +
         kTriangleUri + "\"}]}";
}

std::string imageField(int w, int h, int image) {
  const std::size_t bytes =
      test::pngBytes(w, h, 4, 8, std::vector<std::uint16_t>(w * h * 4, 7)).size();
  return "t.gltf: images[" + std::to_string(image) + "].uri = \"data:image/png;base64,...\" (" +
         std::to_string(bytes) + " bytes): ";
}

TEST(GltfTextureLimits, EachImageIsCheckedOnItsHeader) {
  EXPECT_EQ(load(texturedTriangle(3, 2)).error, "");
  GltfOptions options;
  options.limits.maxTextureSide = 2;
  EXPECT_EQ(load(texturedTriangle(3, 2), options).error,
            imageField(3, 2, 0) +
                "3 x 2 texels: over the limit of 2 a side (textures[0].source of "
                "materials[0].pbrMetallicRoughness.baseColorTexture)");
  options = {};
  options.limits.maxTextureTexels = 5;
  EXPECT_EQ(load(texturedTriangle(3, 2), options).error,
            imageField(3, 2, 0) +
                "3 x 2 texels: over the limit of 5 texels an image (textures[0].source of "
                "materials[0].pbrMetallicRoughness.baseColorTexture)");
}

TEST(GltfTextureLimits, TheModelsImagesTogetherHaveABudget) {
  GltfOptions options;
  options.limits.maxTotalTexels = 12;
  EXPECT_EQ(load(texturedTriangle(3, 2), options).error, "");  // 6 + 6
  options.limits.maxTotalTexels = 11;
  EXPECT_EQ(load(texturedTriangle(3, 2), options).error,
            imageField(3, 2, 1) +
                "the model's textures exceed the limit of 11 texels in all (textures[1].source of "
                "materials[0].emissiveTexture)");
}

}  // namespace
}  // namespace facet
