// The glTF loader without a device: tinygltf's broken inputs, the path rules, the limits, and
// each mapping onto Facet's scene (docs/GLTF.md). Every error is checked by its whole message.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "../support/gltf_writer.hpp"
#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "facet/mesh.hpp"
#include "facet/scene_loader.hpp"

namespace facet {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const fs::path kCases = fs::path(FACET_SOURCE_DIR) / "tests/data/gltf/tinygltf-cases";

std::string messageOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("facet-gltf-unit-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A triangle in the z = 0 plane, counter-clockwise seen from +Z: 36 bytes of positions.
std::string trianglePositions() {
  const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  return std::string(reinterpret_cast<const char*>(p), sizeof p);
}

using test::base64;  // tests/support/gltf_writer.hpp

// One triangle (or `count` positions) on node 0 of scene 0, the buffer given by `uri`.
Json triangleDocument(const std::string& uri, int mode = 4) {
  return Json::parse(R"({
    "asset": {"version": "2.0"},
    "scenes": [{"nodes": [0]}],
    "nodes": [{"name": "tri", "mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": )" +
                     std::to_string(mode) + R"(}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "buffers": [{"byteLength": 36, "uri": )" +
                     Json(uri).dump() + "}]}");
}

std::string embedded() {
  return "data:application/octet-stream;base64," + base64(trianglePositions());
}

GltfModel parseText(const std::string& text, const GltfOptions& options = {}) {
  return parseGltf(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), "t.gltf", {},
                   options);
}

std::string errorOf(const Json& document, const GltfOptions& options = {}) {
  return messageOf([&] { parseText(document.dump(), options); });
}

// ---- tinygltf's own broken inputs ---------------------------------------------------------

struct Case {
  const char* file;
  const char* message;  // after "<path>: "
};

class TinygltfCases : public ::testing::TestWithParam<Case> {};

TEST_P(TinygltfCases, GiveTheirExactMessage) {
  const fs::path path = kCases / GetParam().file;
  EXPECT_EQ(messageOf([&] { loadGltf(path); }), path.string() + ": " + GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Rejected, TinygltfCases,
    ::testing::Values(
        Case{"integer-out-of-bounds.gltf",
             "bufferViews[0].byteLength = 1e+300: expected a non-negative integer"},
        Case{"invalid-buffer-index.gltf",
             "bufferViews[1].buffer = 1: no such entry in \"buffers\" (the file has 1)"},
        Case{"invalid-buffer-view-index.gltf",
             "accessors[0].bufferView = 1: no such entry in \"bufferViews\" (the file has 1)"},
        Case{
            "invalid-primitive-indices.gltf",
            "meshes[0].primitives[0].indices = 1: no such entry in \"accessors\" (the file has 1)"},
        Case{"issue-416.gltf", "asset.version = \"\": only glTF 2.x is supported"},
        Case{"issue-492.glb",
             "scenes[0] = (unnamed): the scene has no triangles to draw (no node with a triangle "
             "mesh)"}),
    [](const ::testing::TestParamInfo<Case>& caseInfo) {
      std::string name = fs::path(caseInfo.param.file).stem().string();
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(TinygltfCasesLoad, ZeroSizedBinChunkIssue440IsATriangle) {
  const GltfModel model = loadGltf(kCases / "zero-sized-bin-chunk-issue-440.glb");
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].mesh->triangleCount(), 1u);
  // doubleSided: true, baseColorFactor (1, 0.9, 0.9, 1), metallic and roughness by default 1.
  EXPECT_TRUE(model.scene.objects[0].twoSided);
  EXPECT_EQ(model.scene.objects[0].cull, CullMode::None);
  EXPECT_FLOAT_EQ(model.scene.objects[0].material.specular.g, 0.9f);
  EXPECT_FLOAT_EQ(model.scene.objects[0].material.diffuse.r, 0.0f);
}

TEST(TinygltfCasesLoad, Box01IsTwelveTriangles) {
  const GltfModel model = loadGltf(kCases / "box01.glb");
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].mesh->triangleCount(), 12u);
  EXPECT_FALSE(model.cameraFromFile);
}

// ---- Paths ----------------------------------------------------------------------------------

class PathRules : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = scratch(::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir / "model" / "bin");
    fs::create_directories(dir / "shared");
    for (const fs::path& p : {dir / "outside.bin", dir / "model" / "tri.bin",
                              dir / "model" / "bin" / "tri.bin", dir / "shared" / "tri.bin"}) {
      std::ofstream(p, std::ios::binary) << trianglePositions();
    }
  }
  std::string load(const std::string& uri, const GltfOptions& options = {}) {
    std::ofstream(dir / "model" / "m.gltf") << triangleDocument(uri).dump();
    return messageOf([&] { loadGltf(dir / "model" / "m.gltf", options); });
  }
  std::string prefix() const { return (dir / "model" / "m.gltf").string() + ": "; }
  fs::path dir;
};

TEST_F(PathRules, FilesInTheModelsFolderAreRead) {
  EXPECT_EQ(load("tri.bin"), "(no error)");
  EXPECT_EQ(load("bin/tri.bin"), "(no error)");
  EXPECT_EQ(load("bin%2Ftri.bin"), "(no error)");  // percent-encoded, as URIs may be
}

TEST_F(PathRules, ParentFoldersAreRefused) {
  EXPECT_EQ(load("../outside.bin"),
            prefix() +
                "buffers[0].uri = \"../outside.bin\": \"..\" is not allowed: files must lie inside "
                "the model's folder (or an allowed root)");
  EXPECT_EQ(load("bin/../../outside.bin"),
            prefix() +
                "buffers[0].uri = \"bin/../../outside.bin\": \"..\" is not allowed: files must lie "
                "inside the model's folder (or an allowed root)");
  EXPECT_EQ(load("%2e%2e/outside.bin"),
            prefix() +
                "buffers[0].uri = \"%2e%2e/outside.bin\": \"..\" is not allowed: files must lie "
                "inside the model's folder (or an allowed root)");
}

TEST_F(PathRules, AbsolutePathsAndSchemesAreRefused) {
  // Refused before any file is touched (the message quotes the URI as written).
  EXPECT_EQ(load("/etc/passwd"), prefix() +
                                     "buffers[0].uri = \"/etc/passwd\": absolute paths are not "
                                     "allowed: a URI is relative to the glTF file's folder");
  EXPECT_EQ(load("file:///etc/passwd"),
            prefix() +
                "buffers[0].uri = \"file:///etc/passwd\": URI schemes (file:) are not followed: "
                "only relative file paths and base64 data URIs are read");
  EXPECT_EQ(load("http://example.com/tri.bin"),
            prefix() +
                "buffers[0].uri = \"http://example.com/tri.bin\": URI schemes (http:) are not "
                "followed: only relative file paths and base64 data URIs are read");
  EXPECT_EQ(load("data:text/plain;base64,AAAA"),
            prefix() +
                "buffers[0].uri = \"data:text/plain;base64,AAAA\": only base64 data URIs of type "
                "application/octet-stream or application/gltf-buffer are read");
  EXPECT_EQ(load("bin\\tri.bin"),
            prefix() +
                "buffers[0].uri = \"bin\\\\tri.bin\": backslashes are not allowed (use '/' between "
                "folders)");
}

TEST_F(PathRules, ASymbolicLinkOutOfTheFolderIsRefused) {
  fs::create_symlink(dir / "outside.bin", dir / "model" / "link.bin");
  EXPECT_EQ(load("link.bin"),
            prefix() +
                "uri = \"link.bin\": resolves outside the model's folder (symbolic links are "
                "followed before the check)");
}

TEST_F(PathRules, AnAllowedRootOpensItsFolderOnly) {
  GltfOptions options;
  options.allowedRoots = {dir / "shared"};
  EXPECT_EQ(load("../shared/tri.bin", options), "(no error)");
  EXPECT_EQ(load("../outside.bin", options),
            prefix() +
                "uri = \"../outside.bin\": resolves outside the model's folder and every allowed "
                "root (symbolic links are followed before the check)");
}

TEST(PathRulesInMemory, NoExternalFileIsReadWithoutAFolder) {
  EXPECT_EQ(errorOf(triangleDocument("tri.bin")),
            "t.gltf: uri = \"tri.bin\": external files are not read for a glTF given in memory");
  EXPECT_EQ(errorOf(triangleDocument(embedded())), "(no error)");
}

// ---- Containers, JSON and limits ------------------------------------------------------------

std::string glb(const std::string& json, const std::string& bin, std::uint32_t lengthDelta = 0,
                std::uint32_t binLengthDelta = 0) {
  auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  std::string text = json;
  while (text.size() % 4) text += ' ';
  std::string body = u32(static_cast<std::uint32_t>(text.size())) + "JSON" + text;
  if (!bin.empty())
    body += u32(static_cast<std::uint32_t>(bin.size()) + binLengthDelta) + std::string("BIN\0", 4) +
            bin;
  return "glTF" + u32(2) + u32(static_cast<std::uint32_t>(12 + body.size()) + lengthDelta) + body;
}

TEST(GlbContainer, AValidGlbLoads) {
  Json document = triangleDocument("");
  document["buffers"][0].erase("uri");
  const std::string bytes = glb(document.dump(), trianglePositions());
  EXPECT_EQ(parseText(bytes).scene.objects.size(), 1u);
}

TEST(GlbContainer, TruncatedOrOverlongChunksAreRefused) {
  Json document = triangleDocument("");
  document["buffers"][0].erase("uri");
  EXPECT_EQ(messageOf([&] { parseText(glb(document.dump(), trianglePositions(), 8)); }),
            "t.gltf: GLB header.length = " +
                std::to_string(glb(document.dump(), trianglePositions()).size() + 8) +
                ": longer than the file (" +
                std::to_string(glb(document.dump(), trianglePositions()).size()) +
                " bytes): the file is truncated");
  // A BIN chunk claiming 8 bytes more than the GLB holds (tinygltf 2.7 reads past the end here).
  const std::string overlong = glb(document.dump(), trianglePositions(), 0, 8);
  EXPECT_EQ(messageOf([&] { parseText(overlong); }),
            "t.gltf: GLB chunk 1.length = 44: the BIN chunk must be non-empty, a multiple of 4 "
            "bytes, and fit in the GLB's " +
                std::to_string(overlong.size()) + " bytes");
  EXPECT_EQ(messageOf([&] { parseText(std::string("glTF\2\0\0\0", 8)); }),
            "t.gltf: GLB header = 8 bytes: too short for a .glb (a header and a JSON chunk need "
            "20 bytes)");
}

TEST(JsonLimits, DeepNestingIsRefusedBeforeTinygltfRecursesIntoIt) {
  Json document = triangleDocument(embedded());
  Json extras = 1;
  for (int i = 0; i < 200; ++i) extras = Json::array({extras});
  document["nodes"][0]["extras"] = extras;
  EXPECT_EQ(errorOf(document),
            "t.gltf: (document) = (nested 65 deep): JSON nested deeper than 64 levels");
}

TEST(JsonLimits, CountsAndSizesAreCapped) {
  GltfOptions options;
  options.limits.maxTriangles = 0;
  EXPECT_EQ(errorOf(triangleDocument(embedded()), options),
            "t.gltf: meshes[0].primitives[0] = 1 triangles: the model's triangles exceed the "
            "limit of 0");
  options = {};
  options.limits.maxElements = 2;
  Json document = triangleDocument(embedded());
  document["nodes"] = Json::array({document["nodes"][0], {}, {}});
  EXPECT_EQ(errorOf(document, options), "t.gltf: nodes = 3 entries: more than the limit of 2");
  options = {};
  options.limits.maxFileBytes = 10;
  EXPECT_EQ(errorOf(triangleDocument(embedded()), options).rfind("t.gltf: file = ", 0), 0u);
  Json huge = triangleDocument(embedded());
  huge["buffers"][0]["byteLength"] = 1ull << 40;
  EXPECT_EQ(errorOf(huge), "t.gltf: buffers[0].byteLength = 1099511627776: over the limit of " +
                               std::to_string(GltfLimits{}.maxFileBytes) + " bytes a buffer");
}

TEST(JsonLimits, UnsupportedRequiredExtensionsAreRefused) {
  Json document = triangleDocument(embedded());
  document["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  EXPECT_EQ(errorOf(document),
            "t.gltf: extensionsRequired[0] = \"KHR_draco_mesh_compression\": a required "
            "extension that Facet does not implement (Draco-compressed meshes)");
  document["extensionsRequired"] = {"KHR_mesh_quantization", "KHR_texture_transform"};
  EXPECT_EQ(errorOf(document), "(no error)");
}

// ---- Accessors and primitives ---------------------------------------------------------------

TEST(Accessors, ReadsPastTheViewAreRefused) {
  Json document = triangleDocument(embedded());
  document["accessors"][0]["count"] = 4;
  EXPECT_EQ(errorOf(document),
            "t.gltf: accessors[0] = offset 0, 4 x 12 bytes every 12: reads past the end of buffer "
            "view 0 (36 bytes)");
  document["accessors"][0]["count"] = 3;
  document["accessors"][0]["byteOffset"] = 4;
  EXPECT_EQ(errorOf(document),
            "t.gltf: accessors[0] = offset 4, 3 x 12 bytes every 12: reads past the end of buffer "
            "view 0 (36 bytes)");
  document["accessors"][0]["byteOffset"] = 0;
  document["bufferViews"][0]["byteOffset"] = 8;
  EXPECT_EQ(errorOf(document),
            "t.gltf: bufferViews[0] = bytes 8 + 36: past the end of buffer 0 (36 bytes)");
}

TEST(Accessors, IndicesOutOfRangeAreRefused) {
  Json document =
      triangleDocument("data:application/octet-stream;base64," +
                       base64(trianglePositions() + std::string("\0\0\1\0\3\0\0\0", 8)));
  document["buffers"][0]["byteLength"] = 44;
  document["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}});
  document["accessors"].push_back(
      {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}});
  document["meshes"][0]["primitives"][0]["indices"] = 1;
  EXPECT_EQ(errorOf(document),
            "t.gltf: accessors[1] = element 2 = 3: index out of range for 3 positions "
            "(meshes[0].primitives[0].indices)");
}

TEST(Primitives, PointsAndLinesAreSkippedWithAWarning) {
  Json document = triangleDocument(embedded());
  Json& primitives = document["meshes"][0]["primitives"];
  for (int mode : {0, 1, 2, 3})
    primitives.push_back({{"attributes", {{"POSITION", 0}}}, {"mode", mode}});
  const GltfModel model = parseText(document.dump());
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].name, "tri");
  const auto warned = [&](const std::string& text) {
    return std::find(model.warnings.begin(), model.warnings.end(), text) != model.warnings.end();
  };
  EXPECT_TRUE(
      warned("t.gltf: meshes[0].primitives[1].mode = 0 (POINTS): skipped: Facet draws "
             "triangles only"));
  EXPECT_TRUE(
      warned("t.gltf: meshes[0].primitives[2].mode = 1 (LINES): skipped: Facet draws "
             "triangles only"));
  EXPECT_TRUE(
      warned("t.gltf: meshes[0].primitives[4].mode = 3 (LINE_STRIP): skipped: Facet "
             "draws triangles only"));
  // Nothing drawable left is still an error.
  EXPECT_EQ(errorOf(triangleDocument(embedded(), 1)),
            "t.gltf: scenes[0] = (unnamed): the scene has no triangles to draw (no node with a "
            "triangle mesh)");
}

TEST(Primitives, StripsAndFansBecomeCounterClockwiseTriangles) {
  // Four positions of a unit square: a strip 0 1 2 3 and a fan 0 1 3 2 cover it with 2 triangles.
  const float square[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const std::string bytes(reinterpret_cast<const char*>(square), sizeof square);
  for (int mode : {5, 6}) {
    Json document = triangleDocument("data:application/octet-stream;base64," + base64(bytes), mode);
    document["buffers"][0]["byteLength"] = 48;
    document["bufferViews"][0]["byteLength"] = 48;
    document["accessors"][0]["count"] = 4;
    if (mode == 6) {
      const float fan[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
      document["buffers"][0]["uri"] =
          "data:application/octet-stream;base64," +
          base64(std::string(reinterpret_cast<const char*>(fan), sizeof fan));
    }
    const GltfModel model = parseText(document.dump());
    const Mesh& mesh = *model.scene.objects[0].mesh;
    ASSERT_EQ(mesh.triangleCount(), 2u) << "mode " << mode;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
      const glm::vec3 a = mesh.positions[mesh.indices[t]];
      const glm::vec3 n = glm::cross(mesh.positions[mesh.indices[t + 1]] - a,
                                     mesh.positions[mesh.indices[t + 2]] - a);
      EXPECT_GT(n.z, 0.0f) << "mode " << mode << ", triangle " << t / 3;
      // Flat normals: each corner carries its triangle's normal.
      EXPECT_EQ(mesh.normals[mesh.indices[t]], glm::vec3(0, 0, 1));
    }
  }
}

// ---- Nodes -----------------------------------------------------------------------------------

TEST(Nodes, WorldTransformsComposeParentTimesChild) {
  Json document = triangleDocument(embedded());
  document["scenes"][0]["nodes"] = {1};
  document["nodes"] = Json::parse(R"([
    {"name": "tri", "mesh": 0, "translation": [1, 2, 3], "scale": [2, 1, 1]},
    {"name": "parent", "children": [0], "rotation": [0, 0.7071067811865476, 0, 0.7071067811865476]}
  ])");
  const GltfModel model = parseText(document.dump());
  const glm::dmat4 expected =
      glm::rotate(glm::dmat4(1.0), std::numbers::pi / 2, glm::dvec3(0, 1, 0)) *
      glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) *
      glm::scale(glm::dmat4(1.0), glm::dvec3(2, 1, 1));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(model.scene.objects[0].model[c][r], expected[c][r], 1e-6) << c << "," << r;
  EXPECT_EQ(model.nodes[0].object, 0);
  EXPECT_EQ(model.nodes[1].object, -1);
}

TEST(Nodes, ACycleOrASharedChildIsRefused) {
  Json document = triangleDocument(embedded());
  document["nodes"] = Json::parse(R"([{"mesh": 0, "children": [1]}, {"children": [0]}])");
  EXPECT_EQ(errorOf(document),
            "t.gltf: nodes[0] = (its own ancestor): the children form a cycle (nodes[0] -> "
            "nodes[1] -> nodes[0]): glTF's nodes form trees");
  document["nodes"] = Json::parse(R"([{"mesh": 0, "children": [2]}, {"children": [2]}, {}])");
  EXPECT_EQ(errorOf(document),
            "t.gltf: nodes[1].children[0] = 2: nodes[2] already has a parent (nodes[0]): a node "
            "may have one parent (glTF's nodes form trees)");
  // A scene listing a root twice reaches it twice.
  document["nodes"] = Json::parse(R"([{"mesh": 0}])");
  document["scenes"][0]["nodes"] = {0, 0};
  EXPECT_EQ(errorOf(document),
            "t.gltf: nodes[0] = (reached twice): a node may have one parent and appear once in a "
            "scene (glTF's nodes form trees)");
}

TEST(Nodes, AMirroringNodeDrawsTheMirroredMeshFrontFacing) {
  Json document = triangleDocument(embedded());
  document["nodes"][0]["scale"] = {-1, 1, 1};
  const GltfModel model = parseText(document.dump());
  const Object& o = model.scene.objects[0];
  EXPECT_GT(glm::determinant(glm::mat3(o.model)), 0.0f);
  // Every vertex lands where the mirroring transform puts it: (0,0,0), (-1,0,0), (0,1,0).
  std::vector<glm::vec3> world;
  for (std::uint32_t i : o.mesh->indices)
    world.push_back(glm::vec3(o.model * glm::vec4(o.mesh->positions[i], 1)));
  EXPECT_EQ(world[0], glm::vec3(0, 0, 0));
  EXPECT_EQ(world[1], glm::vec3(0, 1, 0));  // winding reversed: 0, 2, 1
  EXPECT_EQ(world[2], glm::vec3(-1, 0, 0));
}

// ---- Cameras ---------------------------------------------------------------------------------

TEST(Cameras, ChosenByNameOrIndexFromTheirNode) {
  Json document = triangleDocument(embedded());
  document["scenes"][0]["nodes"] = {0, 1, 2};
  document["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 5}}});
  document["nodes"].push_back({{"camera", 1}, {"translation", {0, 0, 9}}});
  document["cameras"] = Json::parse(R"([
    {"name": "wide", "type": "perspective", "perspective": {"yfov": 1.2, "znear": 0.5}},
    {"name": "flat", "type": "orthographic",
     "orthographic": {"xmag": 3, "ymag": 2, "znear": 0.1, "zfar": 20}}])");
  GltfModel model = parseText(document.dump());
  EXPECT_TRUE(model.cameraFromFile);
  EXPECT_EQ(model.scene.camera.position, glm::vec3(0, 0, 5));
  EXPECT_EQ(model.scene.camera.target, glm::vec3(0, 0, 4));
  EXPECT_NEAR(model.scene.camera.fovYDegrees, 1.2 * 180 / std::numbers::pi, 1e-4);
  EXPECT_GT(model.scene.camera.farPlane, 9.0f);  // infinite in glTF: past the whole scene
  GltfOptions options;
  options.camera = "flat";
  model = parseText(document.dump(), options);
  EXPECT_EQ(model.scene.camera.projection, Camera::Projection::Orthographic);
  EXPECT_FLOAT_EQ(model.scene.camera.orthoHeight, 4.0f);
  options.camera = "1";
  EXPECT_EQ(parseText(document.dump(), options).scene.camera.position, glm::vec3(0, 0, 9));
  options.camera = "tele";
  EXPECT_EQ(errorOf(document, options), "t.gltf: cameras = \"tele\": no camera has this name");
}

TEST(Cameras, WithoutOneTheViewFramesTheBounds) {
  const GltfModel model = parseText(triangleDocument(embedded()).dump());
  EXPECT_FALSE(model.cameraFromFile);
  const Camera& c = model.scene.camera;
  const glm::mat4 clip = c.projectionZeroToOne(1.0f) * c.view();
  for (const glm::vec3& p : model.scene.objects[0].mesh->positions) {
    const glm::vec4 q = clip * glm::vec4(p, 1.0f);
    EXPECT_LT(std::abs(q.x / q.w), 0.9f);
    EXPECT_LT(std::abs(q.y / q.w), 0.9f);
    EXPECT_GT(q.z / q.w, 0.0f);
    EXPECT_LT(q.z / q.w, 1.0f);
  }
}

// ---- Materials and lights ----------------------------------------------------------------------

TEST(Mapping, RoughnessToShininess) {
  EXPECT_FLOAT_EQ(shininessFromRoughness(1.0f), 0.0f);
  EXPECT_FLOAT_EQ(shininessFromRoughness(0.5f), 30.0f);  // alpha 1/4: 2 * 16 - 2
  EXPECT_FLOAT_EQ(shininessFromRoughness(0.0f), kGltfMaxShininess);
  EXPECT_GT(shininessFromRoughness(0.2f), shininessFromRoughness(0.3f));
}

TEST(Mapping, SpotExponentHalvesWhereGltfHalves) {
  const double inner = 0.2, outer = 0.6;
  const double e = spotExponentFromCone(static_cast<float>(inner), static_cast<float>(outer));
  const double cosHalf = std::cos(outer) + (std::cos(inner) - std::cos(outer)) / std::sqrt(2.0);
  EXPECT_NEAR(std::pow(cosHalf, e), 0.5, 1e-5);
  // ... where glTF's t^2 is 1/2.
  const double t = (cosHalf - std::cos(outer)) / (std::cos(inner) - std::cos(outer));
  EXPECT_NEAR(t * t, 0.5, 1e-12);
}

// docs/GLTF.md, "Materials": k_d = base (1 - m) (1 - F0), F0 = mix(0.04, base, m).
float gltfDiffuse(float base, float metallic) {
  const float f0 = 0.04f * (1.0f - metallic) + base * metallic;
  return base * (1.0f - metallic) * (1.0f - f0);
}

TEST(Mapping, MaterialsFollowTheDocumentedRules) {
  Json document = triangleDocument(embedded());
  document["materials"] = Json::parse(R"([{"alphaMode": "BLEND", "emissiveFactor": [0.1, 0.2, 0.3],
    "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.4, 0.2, 0.5], "metallicFactor": 0.25,
                             "roughnessFactor": 0.5}}])");
  document["meshes"][0]["primitives"][0]["material"] = 0;
  const Material m = parseText(document.dump()).scene.objects[0].material;
  EXPECT_FLOAT_EQ(m.diffuse.r, gltfDiffuse(0.8f, 0.25f));
  EXPECT_FLOAT_EQ(m.diffuse.a, 0.5f);
  EXPECT_FLOAT_EQ(m.ambient.g, gltfDiffuse(0.4f, 0.25f));
  EXPECT_FLOAT_EQ(m.specular.r, 0.04f * 0.75f + 0.8f * 0.25f);
  EXPECT_FLOAT_EQ(m.emission.b, 0.3f);
  EXPECT_FLOAT_EQ(m.shininess, 30.0f);
  document["materials"][0]["alphaMode"] = "OPAQUE";
  EXPECT_FLOAT_EQ(parseText(document.dump()).scene.objects[0].material.diffuse.a, 1.0f);
  document["materials"][0]["alphaMode"] = "MASK";  // 0.5 against the default cut-off 0.5: drawn
  EXPECT_EQ(parseText(document.dump()).scene.objects.size(), 1u);
  document["materials"][0]["alphaCutoff"] = 0.6;  // under the cut-off: nothing left to draw
  EXPECT_EQ(errorOf(document),
            "t.gltf: scenes[0] = (unnamed): the scene has no triangles to draw (no node with a "
            "triangle mesh)");
  document["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1.5, 0, 0, 1};
  EXPECT_EQ(errorOf(document),
            "t.gltf: materials[0].pbrMetallicRoughness.baseColorFactor = 1.5: must be in [0, 1]");
}

TEST(Mapping, LightsByTheLectureRuleAndByGltfs) {
  Json document = triangleDocument(embedded());
  document["scenes"][0]["nodes"] = {0, 1, 2};
  document["nodes"].push_back(
      {{"translation", {0, 2, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  document["nodes"].push_back(
      {{"rotation", {0, 0, 0, 1}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  document["extensions"]["KHR_lights_punctual"]["lights"] = Json::parse(R"([
    {"type": "spot", "color": [1, 0.5, 0.25], "intensity": 4, "range": 7,
     "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
    {"type": "directional", "intensity": 3}])");
  GltfModel model = parseText(document.dump());
  ASSERT_EQ(model.scene.lights.size(), 2u);
  const Light& spot = model.scene.lights[0];
  EXPECT_EQ(spot.attachment, LightAttachment::World);  // its node draws nothing
  EXPECT_EQ(spot.position, glm::vec4(0, 2, 0, 1));
  EXPECT_EQ(spot.spotDirection, glm::vec3(0, 0, -1));
  EXPECT_EQ(spot.attenuation, glm::vec3(0, 0, 0.25f));
  EXPECT_EQ(spot.diffuse, glm::vec4(1, 0.5f, 0.25f, 1));
  EXPECT_NEAR(spot.spotCutoffDegrees, 0.6 * 180 / std::numbers::pi, 1e-4);
  EXPECT_FLOAT_EQ(spot.spotExponent, spotExponentFromCone(0.2f, 0.6f));
  EXPECT_EQ(spot.falloff, LightFalloff::Lecture);
  EXPECT_EQ(spot.range, 0.0f);  // the lecture's rule has no range window
  const Light& sun = model.scene.lights[1];
  EXPECT_EQ(sun.position, glm::vec4(0, 0, 1, 0));  // shines down -Z, so comes from +Z
  EXPECT_EQ(sun.diffuse, glm::vec4(1, 1, 1, 1));   // 3 lux clamped to 1, with a warning
  EXPECT_NE(model.warnings.size(), 0u);

  GltfOptions options;
  options.lightFalloff = LightFalloff::Gltf;
  model = parseText(document.dump(), options);
  EXPECT_EQ(model.scene.lights[0].falloff, LightFalloff::Gltf);
  EXPECT_FLOAT_EQ(model.scene.lights[0].range, 7.0f);
  EXPECT_NEAR(model.scene.lights[0].spotInnerDegrees, 0.2 * 180 / std::numbers::pi, 1e-4);
  EXPECT_EQ(model.scene.lights[0].spotExponent, 0.0f);

  document["extensions"]["KHR_lights_punctual"]["lights"][0]["spot"]["innerConeAngle"] = 0.7;
  EXPECT_EQ(errorOf(document),
            "t.gltf: extensions.KHR_lights_punctual.lights[0].spot.innerConeAngle = 0.7: must be "
            "in [0, outerConeAngle)");
}

TEST(Mapping, ALightOnANodeWithAMeshMovesWithItsObject) {
  Json document = triangleDocument(embedded());
  document["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
  document["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}}};
  const GltfModel model = parseText(document.dump());
  ASSERT_EQ(model.scene.lights.size(), 1u);
  EXPECT_EQ(model.scene.lights[0].attachment, LightAttachment::Node);
  EXPECT_EQ(model.scene.lights[0].node, 0);
  EXPECT_EQ(model.scene.lights[0].position, glm::vec4(0, 0, 0, 1));
}

// ---- Scene files ---------------------------------------------------------------------------

TEST(SceneFileModels, PlaceOverrideAndAttach) {
  const fs::path dir = scratch("scene-models");
  std::ofstream(dir / "tri.gltf") << triangleDocument(embedded()).dump();
  std::ofstream(dir / "scene.json") << R"({
    "materials": {"gold": {"diffuse": [0.9, 0.7, 0.2]}},
    "models": [{"name": "a", "file": "tri.gltf", "translate": [5, 0, 0], "material": "gold"}],
    "lights": [{"type": "point", "position": [0, 0, 1], "attach": {"node": "a/tri"}}]
  })";
  const Scene scene = loadSceneFile(dir / "scene.json");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].model[3], glm::vec4(5, 0, 0, 1));
  EXPECT_FLOAT_EQ(scene.objects[0].material.diffuse.g, 0.7f);
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0].attachment, LightAttachment::Node);
  EXPECT_EQ(scene.lights[0].node, 0);
}

TEST(SceneFileModels, BadReferencesNameTheField) {
  const fs::path dir = scratch("scene-model-errors");
  fs::create_directories(dir / "scene");
  std::ofstream(dir / "tri.gltf") << triangleDocument(embedded()).dump();
  std::ofstream(dir / "scene" / "tri.gltf") << triangleDocument(embedded()).dump();
  auto error = [&](const std::string& json) {
    std::ofstream(dir / "scene" / "s.json") << json;
    return messageOf([&] { loadSceneFile(dir / "scene" / "s.json"); });
  };
  const std::string s = (dir / "scene" / "s.json").string() + ": ";
  EXPECT_EQ(error(R"({"models": [{"file": "../tri.gltf"}]})"),
            s + "models[0].file = \"../tri.gltf\": \"..\" is not allowed: files must lie inside "
                "the model's folder (or an allowed root)");
  EXPECT_EQ(error(R"({"models": [{"file": "tri.obj"}]})"),
            s + "models[0].file = \"tri.obj\": expected a .gltf or .glb file");
  EXPECT_EQ(error(R"({"models": [{"file": "tri.gltf", "override_materials": {"Steel": {}}}]})"),
            s + "models[0].override_materials.Steel = {}: the model has no material of this name "
                "(its materials: none)");
  EXPECT_EQ(error(R"({"models": [{"file": "tri.gltf"}],
                      "lights": [{"type": "point", "attach": {"node": "tri/lamp"}}]})"),
            s + "lights[0].attach.node = \"tri/lamp\": no object has this name, and no model node "
                "either (a model's node is \"model name/node name\")");
  EXPECT_EQ(messageOf([] { parseScene(R"({"models": [{"file": "x.gltf"}]})", "mem.json"); }),
            "mem.json: models[0].file = \"x.gltf\": models are loaded only from a scene file "
            "(loadSceneFile)");
}

// ---- Textured documents ------------------------------------------------------------------------

std::string floatBytes(std::initializer_list<float> values) {
  std::string out;
  for (float v : values) out.append(reinterpret_cast<const char*>(&v), sizeof v);
  return out;
}

template <typename T>
std::string valueBytes(std::initializer_list<T> values) {
  std::string out;
  for (T v : values) out.append(reinterpret_cast<const char*>(&v), sizeof v);
  return out;
}

// A glTF under construction whose one buffer is `blob`, embedded as a data URI by text().
struct Document {
  Json json;
  std::string blob;

  int view(const std::string& bytes) {
    while (blob.size() % 4) blob += '\0';
    json["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", blob.size()}, {"byteLength", bytes.size()}});
    blob += bytes;
    return static_cast<int>(json["bufferViews"].size()) - 1;
  }
  int accessor(const std::string& bytes, int componentType, std::size_t count, const char* type,
               bool normalized = false) {
    Json a = {{"bufferView", view(bytes)},
              {"componentType", componentType},
              {"count", count},
              {"type", type}};
    if (normalized) a["normalized"] = true;
    json["accessors"].push_back(a);
    return static_cast<int>(json["accessors"].size()) - 1;
  }
  Json& primitive() { return json["meshes"][0]["primitives"][0]; }
  Json& material() { return json["materials"][0]; }
  std::string text() {
    Json copy = json;
    copy["buffers"] = {{{"byteLength", blob.size()},
                        {"uri", "data:application/octet-stream;base64," + base64(blob)}}};
    return copy.dump();
  }
};

// 2 x 2 RGBA: red, green / blue, white.
std::string pngTexture() {
  return test::pngBytes(2, 2, 4, 8,
                        {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255});
}

std::string pngUri(const std::string& png = pngTexture()) {
  return "data:image/png;base64," + base64(png);
}

// A unit quad in z = 0 facing +Z, the image upright on it: (0, 1) top-left has uv (0, 0),
// (1, 0) bottom-right uv (1, 1). Material 0 has a base-colour texture of image 0 (a PNG).
Document texturedQuad(bool withTexcoords = true, bool withNormals = true) {
  Document d;
  d.json = Json::parse(R"({
    "asset": {"version": "2.0"},
    "scenes": [{"nodes": [0]}],
    "nodes": [{"name": "quad", "mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {}, "material": 0}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                   "baseColorFactor": [0.5, 1, 1, 1], "metallicFactor": 0}}],
    "textures": [{"source": 0}],
    "accessors": [], "bufferViews": []})");
  d.json["images"] = {{{"uri", pngUri()}}};
  Json& attributes = d.primitive()["attributes"];
  attributes["POSITION"] =
      d.accessor(floatBytes({0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0}), 5126, 4, "VEC3");
  if (withNormals)
    attributes["NORMAL"] =
        d.accessor(floatBytes({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}), 5126, 4, "VEC3");
  if (withTexcoords)
    attributes["TEXCOORD_0"] = d.accessor(floatBytes({0, 0, 0, 1, 1, 1, 1, 0}), 5126, 4, "VEC2");
  d.primitive()["indices"] =
      d.accessor(valueBytes<std::uint16_t>({0, 1, 2, 0, 2, 3}), 5123, 6, "SCALAR");
  return d;
}

bool hasWarning(const GltfModel& model, const std::string& text) {
  return std::find(model.warnings.begin(), model.warnings.end(), text) != model.warnings.end();
}

std::string warningsOf(const GltfModel& model) {
  std::string all;
  for (const std::string& w : model.warnings) all += w + "\n";
  return all;
}

const std::string kUsedBy =
    " (textures[0].source of materials[0].pbrMetallicRoughness.baseColorTexture)";

TEST(Textures, ABaseColorTextureIsDecodedAndBoundWithGltfsDefaults) {
  Document d = texturedQuad();
  const GltfModel model = parseText(d.text());
  ASSERT_EQ(model.scene.objects.size(), 1u);
  const Object& o = model.scene.objects[0];
  ASSERT_TRUE(o.material.surface);
  const SurfaceMaterial& s = *o.material.surface;
  ASSERT_TRUE(s.baseColor);
  EXPECT_FALSE(s.metallicRoughness || s.normal || s.occlusion || s.emissive);
  const TextureBinding& b = *s.baseColor;
  ASSERT_TRUE(b.image);
  EXPECT_EQ(b.image->name, "images[0]");
  EXPECT_EQ(b.image->width, 2);
  EXPECT_EQ(b.image->height, 2);
  EXPECT_EQ(b.image->rgba, std::vector<std::uint8_t>({255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255,
                                                      255, 255, 255, 255, 255}));
  // No sampler: REPEAT, LINEAR magnification, LINEAR_MIPMAP_LINEAR minification.
  EXPECT_EQ(b.sampler.wrapU, TextureWrap::Repeat);
  EXPECT_EQ(b.sampler.wrapV, TextureWrap::Repeat);
  EXPECT_EQ(b.sampler.magFilter, TextureFilter::Linear);
  EXPECT_EQ(b.sampler.minFilter, TextureFilter::Linear);
  EXPECT_TRUE(b.sampler.mipmaps);
  EXPECT_EQ(b.sampler.mipFilter, TextureFilter::Linear);
  EXPECT_EQ(b.texCoord, 0);
  EXPECT_TRUE(b.transform.identity());
  EXPECT_EQ(s.baseColorFactor, glm::vec4(0.5f, 1, 1, 1));
  // The lecture's fields from the factors alone.
  EXPECT_EQ(o.material.diffuse,
            glm::vec4(gltfDiffuse(0.5f, 0.0f), gltfDiffuse(1, 0), gltfDiffuse(1, 0), 1));
  EXPECT_EQ(o.mesh->texcoords0, std::vector<glm::vec2>({{0, 0}, {0, 1}, {1, 1}, {1, 0}}));
  EXPECT_TRUE(o.mesh->colors.empty());
  for (const std::string& w : model.warnings)
    EXPECT_EQ(w.find("not supported"), std::string::npos) << w;
}

TEST(Textures, SamplersMapEveryGltfValue) {
  struct MinFilter {
    int min;
    TextureFilter filter;
    bool mipmaps;
    TextureFilter mip;
  };
  const MinFilter cases[] = {{9728, TextureFilter::Nearest, false, TextureFilter::Linear},
                             {9729, TextureFilter::Linear, false, TextureFilter::Linear},
                             {9984, TextureFilter::Nearest, true, TextureFilter::Nearest},
                             {9985, TextureFilter::Linear, true, TextureFilter::Nearest},
                             {9986, TextureFilter::Nearest, true, TextureFilter::Linear},
                             {9987, TextureFilter::Linear, true, TextureFilter::Linear}};
  for (const MinFilter& c : cases) {
    Document d = texturedQuad();
    d.json["samplers"] = {
        {{"magFilter", 9728}, {"minFilter", c.min}, {"wrapS", 33071}, {"wrapT", 33648}}};
    d.json["textures"][0]["sampler"] = 0;
    const TextureSampler s =
        parseText(d.text()).scene.objects[0].material.surface->baseColor->sampler;
    EXPECT_EQ(s.magFilter, TextureFilter::Nearest);
    EXPECT_EQ(s.minFilter, c.filter) << c.min;
    EXPECT_EQ(s.mipmaps, c.mipmaps) << c.min;
    if (c.mipmaps) {
      EXPECT_EQ(s.mipFilter, c.mip) << c.min;
    }
    EXPECT_EQ(s.wrapU, TextureWrap::ClampToEdge);
    EXPECT_EQ(s.wrapV, TextureWrap::MirroredRepeat);
  }
  Document d = texturedQuad();
  d.json["samplers"] = {{{"wrapS", 7}}};
  d.json["textures"][0]["sampler"] = 0;
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            "t.gltf: samplers[0].wrapS = 7: expected 10497 (REPEAT), 33071 (CLAMP_TO_EDGE) or "
            "33648 (MIRRORED_REPEAT)");
  d.json["samplers"] = {{{"minFilter", 9990}}};
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            "t.gltf: samplers[0].minFilter = 9990: expected 9728, 9729 or 9984 to 9987 (NEAREST, "
            "LINEAR, *_MIPMAP_*)");
  d.json["textures"][0]["sampler"] = 3;
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            "t.gltf: textures[0].sampler = 3: no such sampler (the file has 1)");
}

TEST(Textures, EveryTextureInfoIsMappedWithItsScaleStrengthAndTransform) {
  Document d = texturedQuad();
  Json& attributes = d.primitive()["attributes"];
  attributes["TEXCOORD_1"] = d.accessor(floatBytes({0, 0, 0, 2, 2, 2, 2, 0}), 5126, 4, "VEC2");
  d.json["textures"].push_back({{"source", 0}});
  Json& m = d.material();
  m["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 1}, {"texCoord", 1}};
  m["normalTexture"] = {{"index", 0}, {"scale", 0.5}};
  m["occlusionTexture"] = {{"index", 1}, {"strength", 0.25}};
  m["emissiveTexture"] = {
      {"index", 0},
      {"extensions",
       {{"KHR_texture_transform",
         {{"offset", {0.5, 0}}, {"rotation", 0.25}, {"scale", {2, 3}}, {"texCoord", 1}}}}}};
  m["emissiveFactor"] = {0.8, 0.8, 0.8};
  m["extensions"] = {{"KHR_materials_emissive_strength", {{"emissiveStrength", 2}}}};
  const GltfModel model = parseText(d.text());
  const Object& o = model.scene.objects[0];
  const SurfaceMaterial& s = *o.material.surface;
  ASSERT_TRUE(s.baseColor && s.metallicRoughness && s.normal && s.occlusion && s.emissive);
  EXPECT_EQ(s.metallicRoughness->texCoord, 1);
  EXPECT_FLOAT_EQ(s.normalScale, 0.5f);
  EXPECT_FLOAT_EQ(s.occlusionStrength, 0.25f);
  EXPECT_EQ(s.emissive->texCoord, 1);  // the transform's texCoord overrides the textureInfo's
  EXPECT_EQ(s.emissive->transform.offset, glm::vec2(0.5f, 0));
  EXPECT_FLOAT_EQ(s.emissive->transform.rotation, 0.25f);
  EXPECT_EQ(s.emissive->transform.scale, glm::vec2(2, 3));
  // One image, decoded once, shared by every binding of it.
  EXPECT_EQ(s.baseColor->image, s.emissive->image);
  EXPECT_EQ(s.baseColor->image, s.occlusion->image);
  // Emission 0.8 x 2 is clamped to 1, with a warning, in both places.
  EXPECT_EQ(s.emissiveFactor, glm::vec3(1));
  EXPECT_EQ(o.material.emission, glm::vec4(1));
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: materials[0]: emission over 1 is clamped to 1 (the "
                         "lecture's colours are in [0, 1])"));
  EXPECT_EQ(o.mesh->texcoords1.size(), o.mesh->positions.size());
  // A normal map without TANGENT: tangents are generated.
  EXPECT_EQ(o.mesh->tangents.size(), o.mesh->positions.size());
}

TEST(Textures, ATextureWhoseSetIsMissingOrPastOneIsDroppedWithAWarning) {
  Document d = texturedQuad();
  d.material()["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 1;
  GltfModel model = parseText(d.text());
  EXPECT_FALSE(model.scene.objects[0].material.surface->baseColor);  // the texture is dropped
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: materials[0].pbrMetallicRoughness.baseColorTexture reads "
                         "TEXCOORD_1, which meshes[0].primitives[0] lacks: drawn without "
                         "this texture"))
      << warningsOf(model);
  d.material()["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 2;
  model = parseText(d.text());
  EXPECT_FALSE(model.scene.objects[0].material.surface->baseColor);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: materials[0].pbrMetallicRoughness.baseColorTexture."
                         "texCoord = 2: only TEXCOORD_0 and TEXCOORD_1 are read; drawn "
                         "without this texture"))
      << warningsOf(model);
  d.material()["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 5}};
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            "t.gltf: materials[0].pbrMetallicRoughness.baseColorTexture.index = 5: no such texture "
            "(the file has 1)");
  d.material()["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  d.json["textures"][0]["source"] = 4;
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            "t.gltf: textures[0].source = 4: no such image (the file has 1)");
}

TEST(Textures, ImagesComeFromDataUrisBufferViewsAndFiles) {
  Document d = texturedQuad();
  d.json["images"] = {{{"bufferView", d.view(pngTexture())}, {"mimeType", "image/png"}}};
  GltfModel model = parseText(d.text());
  EXPECT_EQ(model.scene.objects[0].material.surface->baseColor->image->width, 2);
  // A mimeType that disagrees with the bytes is only a warning.
  d.json["images"][0]["mimeType"] = "image/jpeg";
  model = parseText(d.text());
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: images[0].mimeType = \"image/jpeg\", but the bytes are "
                         "PNG: read as PNG"))
      << warningsOf(model);

  const fs::path dir = scratch("texture-files");
  fs::create_directories(dir / "model" / "textures");
  std::ofstream(dir / "model" / "textures" / "tex.png", std::ios::binary) << pngTexture();
  std::ofstream(dir / "outside.png", std::ios::binary) << pngTexture();
  fs::create_symlink(dir / "outside.png", dir / "model" / "link.png");
  const auto load = [&](const std::string& uri) {
    Document file = texturedQuad();
    file.json["images"] = {{{"uri", uri}, {"name", "wood"}}};
    std::ofstream(dir / "model" / "m.gltf") << file.text();
    return messageOf([&] {
      const GltfModel m = loadGltf(dir / "model" / "m.gltf");
      EXPECT_EQ(m.scene.objects[0].material.surface->baseColor->image->name,
                "images[0] (\"wood\")");
    });
  };
  const std::string prefix = (dir / "model" / "m.gltf").string() + ": images[0].uri = ";
  EXPECT_EQ(load("textures/tex.png"), "(no error)");
  EXPECT_EQ(load("textures%2Ftex.png"), "(no error)");
  EXPECT_EQ(load("../outside.png"),
            prefix +
                "\"../outside.png\": \"..\" is not allowed: files must lie inside the "
                "model's folder (or an allowed root)" +
                kUsedBy);
  EXPECT_EQ(load("/etc/passwd"), prefix +
                                     "\"/etc/passwd\": absolute paths are not allowed: a URI is "
                                     "relative to the glTF file's folder" +
                                     kUsedBy);
  EXPECT_EQ(load("link.png"), prefix +
                                  "\"link.png\": resolves outside the model's folder (symbolic "
                                  "links are followed before the check)" +
                                  kUsedBy);
  EXPECT_EQ(load("missing.png"), prefix + "\"missing.png\": not a readable file" + kUsedBy);
  // In memory, no file at all.
  Document memory = texturedQuad();
  memory.json["images"] = {{{"uri", "tex.png"}}};
  EXPECT_EQ(messageOf([&] { parseText(memory.text()); }),
            "t.gltf: images[0].uri = \"tex.png\": external files are not read for a glTF given in "
            "memory" +
                kUsedBy);
}

TEST(Textures, ImagesThatAreNotPngOrJpegAreRefusedNamingTheField) {
  const auto error = [](const Json& image, Document d = texturedQuad()) {
    d.json["images"] = {image};
    return messageOf([&] { parseText(d.text()); });
  };
  EXPECT_EQ(error({{"uri", "data:text/plain;base64," + base64("hello, world")}}),
            "t.gltf: images[0].uri = \"data:text/plain;base64,...\" (12 bytes): not an image: the "
            "bytes are neither PNG nor JPEG" +
                kUsedBy);
  EXPECT_EQ(error({{"uri", "data:image/ktx2;base64,q0tUWCAyMLsNChoK"}}),
            "t.gltf: images[0].uri = \"data:image/ktx2;base64,...\" (39 characters): KTX2 / Basis "
            "Universal textures (KHR_texture_basisu) are not supported: only PNG and JPEG images "
            "are read" +
                kUsedBy);
  Document d = texturedQuad();
  const int ktx = d.view(std::string("\xabKTX 20\xbb\r\n\x1a\n\0\0\0\0", 16));
  EXPECT_EQ(error({{"bufferView", ktx}, {"mimeType", "image/ktx2"}}, d),
            "t.gltf: images[0].bufferView = " + std::to_string(ktx) +
                ": KTX2 / Basis Universal textures (KHR_texture_basisu) are not supported: only "
                "PNG and JPEG images are read" +
                kUsedBy);
  const std::string png = pngTexture();
  EXPECT_EQ(error({{"uri", pngUri(png.substr(0, png.size() - 20))}}),
            "t.gltf: images[0].uri = \"data:image/png;base64,...\" (" +
                std::to_string(png.size() - 20) +
                " bytes): the PNG data is truncated: chunk 33 needs 41 bytes, 33 remain" + kUsedBy);
  // Whole chunks around broken compressed data: the decoder's own message.
  std::string corrupt = png;
  for (std::size_t i = 45; i < 60; ++i) corrupt[i] = '\x5a';
  const std::string broken = error({{"uri", pngUri(corrupt)}});
  EXPECT_EQ(broken.rfind("t.gltf: images[0].uri = \"data:image/png;base64,...\" (86 bytes): the "
                         "PNG ",
                         0),
            0u)
      << broken;
  EXPECT_NE(broken.find(kUsedBy), std::string::npos) << broken;
  EXPECT_EQ(error({{"uri", pngUri(test::pngBytes(1, 1, 4, 8, {0, 0, 0, 0}, 0, 5))}})
                .rfind("t.gltf: images[0].uri = \"data:image/png;base64,...\"", 0),
            0u);
  const std::string huge = test::pngBytes(1, 1, 4, 8, {0, 0, 0, 0}, 50000, 50000);
  EXPECT_EQ(error({{"uri", pngUri(huge)}}),
            "t.gltf: images[0].uri = \"data:image/png;base64,...\" (" +
                std::to_string(huge.size()) +
                " bytes): 50000 x 50000 texels: over the limit of 16384 a side" + kUsedBy);

  // KHR_texture_basisu: its PNG fallback is used; without one the texture is refused.
  d = texturedQuad();
  d.json["textures"][0]["extensions"] = {{"KHR_texture_basisu", {{"source", 0}}}};
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }), "(no error)");
  d.json["textures"][0].erase("source");
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            "t.gltf: textures[0].extensions.KHR_texture_basisu = {...}: KTX2 / Basis Universal "
            "textures (KHR_texture_basisu) are not supported: only PNG and JPEG images are read, "
            "and the texture has no PNG or JPEG \"source\" "
            "(materials[0].pbrMetallicRoughness.baseColorTexture)");
}

TEST(Textures, OnlyImagesOfDrawnMaterialsAreDecoded) {
  Document d = texturedQuad();
  // Image 1 is garbage, named by texture 1, which material 1 uses on a mesh no node draws.
  d.json["images"].push_back({{"uri", "data:text/plain;base64," + base64("not an image")}});
  d.json["textures"].push_back({{"source", 1}});
  d.json["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}});
  d.json["meshes"].push_back(d.json["meshes"][0]);
  d.json["meshes"][1]["primitives"][0]["material"] = 1;
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }), "(no error)");
  d.json["nodes"].push_back({{"mesh", 1}});
  d.json["scenes"][0]["nodes"] = {0, 1};
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }).rfind("t.gltf: images[1].uri = ", 0), 0u);
}

// ---- Materials with surface detail ------------------------------------------------------------

TEST(SurfaceMaterials, AlphaModesFollowTheRulesWithTextures) {
  Document d = texturedQuad();
  d.material()["alphaMode"] = "BLEND";
  d.material()["pbrMetallicRoughness"]["baseColorFactor"] = {0.8, 0.4, 0.2, 0.5};
  d.material()["pbrMetallicRoughness"]["metallicFactor"] = 0.25;
  Material m = parseText(d.text()).scene.objects[0].material;
  EXPECT_FLOAT_EQ(m.diffuse.r, gltfDiffuse(0.8f, 0.25f));
  EXPECT_FLOAT_EQ(m.diffuse.a, 0.5f);
  EXPECT_FLOAT_EQ(m.specular.r, 0.04f * 0.75f + 0.8f * 0.25f);
  EXPECT_EQ(m.surface->alphaMode, AlphaMode::Blend);
  EXPECT_TRUE(m.translucent());
  // MASK with a base-colour texture: alpha is per fragment, the primitive is drawn whatever the
  // factor says.
  d.material()["alphaMode"] = "MASK";
  d.material()["alphaCutoff"] = 0.7;
  const GltfModel masked = parseText(d.text());
  ASSERT_EQ(masked.scene.objects.size(), 1u);
  m = masked.scene.objects[0].material;
  EXPECT_EQ(m.surface->alphaMode, AlphaMode::Mask);
  EXPECT_FLOAT_EQ(m.surface->alphaCutoff, 0.7f);
  EXPECT_FLOAT_EQ(m.diffuse.a, 1.0f);
  EXPECT_FALSE(m.translucent());
  // MASK with textures that carry no alpha: one alpha per primitive, under the cut-off.
  d.material()["normalTexture"] = {{"index", 0}};
  d.material()["pbrMetallicRoughness"].erase("baseColorTexture");
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            "t.gltf: scenes[0] = (unnamed): the scene has no triangles to draw (no node with a "
            "triangle mesh)");
}

TEST(SurfaceMaterials, VertexColoursArePerVertexNotAveraged) {
  Document d = texturedQuad(false);
  d.material()["pbrMetallicRoughness"].erase("baseColorTexture");
  d.json.erase("textures");
  d.json.erase("images");
  // VEC3 normalised unsigned bytes: alpha 1.
  d.primitive()["attributes"]["COLOR_0"] =
      d.accessor(valueBytes<std::uint8_t>({255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255}), 5121,
                 4, "VEC3", true);
  GltfModel model = parseText(d.text());
  const Object& o = model.scene.objects[0];
  ASSERT_TRUE(o.material.surface);
  EXPECT_FALSE(o.material.surface->textured());
  EXPECT_EQ(o.mesh->colors,
            std::vector<glm::vec4>({{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}}));
  EXPECT_EQ(o.material.diffuse,  // the factor alone
            glm::vec4(gltfDiffuse(0.5f, 0.0f), gltfDiffuse(1, 0), gltfDiffuse(1, 0), 1));
  for (const std::string& w : model.warnings) EXPECT_EQ(w.find("mean colour"), std::string::npos);
  // MASK with COLOR_0: alpha per fragment, drawn.
  d.material()["alphaMode"] = "MASK";
  d.material()["pbrMetallicRoughness"]["baseColorFactor"] = {1, 1, 1, 0.1};
  EXPECT_EQ(parseText(d.text()).scene.objects.size(), 1u);
  // Without textures or colours it is still a surface material (every glTF material is: the
  // glTF mapping is evaluated per fragment), with nothing to sample.
  d.primitive()["attributes"].erase("COLOR_0");
  d.material()["alphaMode"] = "OPAQUE";
  const Material plain = parseText(d.text()).scene.objects[0].material;
  ASSERT_TRUE(plain.surface);
  EXPECT_FALSE(plain.surface->textured());
}

// ---- Attributes, sparse accessors, quantization -------------------------------------------------

TEST(Attributes, TexcoordsColoursAndTangentsAreReadOnePerPosition) {
  Document d = texturedQuad(false);
  d.primitive()["attributes"]["TEXCOORD_0"] =
      d.accessor(valueBytes<std::uint8_t>({0, 0, 0, 255, 255, 255, 255, 0}), 5121, 4, "VEC2", true);
  d.material()["normalTexture"] = {{"index", 0}};
  d.primitive()["attributes"]["TANGENT"] =
      d.accessor(floatBytes({2, 0, 0, 1, 2, 0, 0, -1, 0, 0, 0, 1, 1, 0, 0, 0.5f}), 5126, 4, "VEC4");
  const GltfModel model = parseText(d.text());
  const Mesh& mesh = *model.scene.objects[0].mesh;
  EXPECT_EQ(mesh.texcoords0, std::vector<glm::vec2>({{0, 0}, {0, 1}, {1, 1}, {1, 0}}));
  // The file's tangents: unit length, w its sign.
  EXPECT_EQ(mesh.tangents,
            std::vector<glm::vec4>({{1, 0, 0, 1}, {1, 0, 0, -1}, {0, 0, 0, 1}, {1, 0, 0, 1}}));
  // One per position.
  d.primitive()["attributes"]["TANGENT"] =
      d.accessor(floatBytes({1, 0, 0, 1, 1, 0, 0, 1}), 5126, 2, "VEC4");
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            "t.gltf: meshes[0].primitives[0].attributes.TANGENT = 2 tangents: needs one per "
            "position (4)");
  // Integer texture coordinates must be normalised, unless KHR_mesh_quantization is used.
  d = texturedQuad(false);
  const int raw = d.accessor(valueBytes<std::uint8_t>({0, 0, 0, 1, 1, 1, 1, 0}), 5121, 4, "VEC2");
  d.primitive()["attributes"]["TEXCOORD_0"] = raw;
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            "t.gltf: accessors[" + std::to_string(raw) +
                "].normalized = false: meshes[0].primitives[0].attributes.TEXCOORD_0 with integer "
                "components must be normalized (or the file must use KHR_mesh_quantization)");
  d.json["extensionsUsed"] = {"KHR_mesh_quantization"};
  EXPECT_EQ(parseText(d.text()).scene.objects[0].mesh->texcoords0[2], glm::vec2(1, 1));
}

TEST(Attributes, QuantizedPositionsAndNormalsNeedTheExtension) {
  Document d = texturedQuad(false, false);
  d.json.erase("materials");
  d.json.erase("textures");
  d.json.erase("images");
  d.primitive().erase("material");
  // Positions as integers (the node's scale dequantises them), normals as normalised bytes.
  const int positions =
      d.accessor(valueBytes<std::uint16_t>({0, 2, 0, 0, 0, 0, 2, 0, 0, 2, 2, 0}), 5123, 4, "VEC3");
  d.primitive()["attributes"]["POSITION"] = positions;
  d.primitive()["attributes"]["NORMAL"] =
      d.accessor(valueBytes<std::int8_t>({0, 0, 127, 0, 0, 127, 0, 0, 127, 0, 0, 127, 0, 0}), 5120,
                 4, "VEC3", true);
  d.json["nodes"][0]["scale"] = {0.5, 0.5, 0.5};
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            "t.gltf: accessors[" + std::to_string(positions) +
                "].componentType = 5123: allowed for meshes[0].primitives[0].attributes.POSITION "
                "only with KHR_mesh_quantization, which the file does not use (extensionsUsed)");
  d.json["extensionsUsed"] = {"KHR_mesh_quantization"};
  d.json["extensionsRequired"] = {"KHR_mesh_quantization"};
  const GltfModel model = parseText(d.text());
  const Object& o = model.scene.objects[0];
  EXPECT_EQ(o.mesh->positions[2], glm::vec3(2, 0, 0));
  EXPECT_EQ(o.mesh->normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(glm::vec3(o.model * glm::vec4(o.mesh->positions[2], 1)), glm::vec3(1, 0, 0));
}

TEST(Accessors, SparseAccessorsReplaceTheirElements) {
  Document d = texturedQuad(false);
  d.json.erase("textures");
  d.json.erase("images");
  d.material()["pbrMetallicRoughness"].erase("baseColorTexture");
  // Element 2 of the positions becomes (2, 0, 0).
  const int indices = d.view(valueBytes<std::uint8_t>({2}));
  const int values = d.view(floatBytes({2, 0, 0}));
  Json& position = d.json["accessors"][d.primitive()["attributes"]["POSITION"].get<int>()];
  position["sparse"] = {{"count", 1},
                        {"indices", {{"bufferView", indices}, {"componentType", 5121}}},
                        {"values", {{"bufferView", values}}}};
  EXPECT_EQ(parseText(d.text()).scene.objects[0].mesh->positions[2], glm::vec3(2, 0, 0));
  // Without a buffer view: zeros, but for the sparse elements.
  const int all = d.view(valueBytes<std::uint16_t>({0, 1, 2, 3}));
  const int four = d.view(floatBytes({0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0}));
  position.erase("bufferView");
  position["sparse"] = {{"count", 4},
                        {"indices", {{"bufferView", all}, {"componentType", 5123}}},
                        {"values", {{"bufferView", four}}}};
  EXPECT_EQ(parseText(d.text()).scene.objects[0].mesh->positions[3], glm::vec3(1, 1, 0));
  // Every index checked: in range, strictly increasing, inside its buffer view.
  const int position0 = d.primitive()["attributes"]["POSITION"].get<int>();
  const std::string field = "t.gltf: accessors[" + std::to_string(position0) + "].sparse";
  position["sparse"]["indices"]["bufferView"] = d.view(valueBytes<std::uint16_t>({0, 1, 9, 3}));
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            field + ".indices = element 2 = 9: out of range for the accessor's 4 elements");
  position["sparse"]["indices"]["bufferView"] = d.view(valueBytes<std::uint16_t>({0, 2, 1, 3}));
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            field + ".indices = element 2 = 1: sparse indices must be strictly increasing");
  position["sparse"]["indices"]["bufferView"] = d.view(valueBytes<std::uint16_t>({0, 1}));
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            field + ".indices = offset 0, 8 bytes: reads past the end of buffer view " +
                std::to_string(position["sparse"]["indices"]["bufferView"].get<int>()) +
                " (4 bytes)");
  position["sparse"]["count"] = 5;
  EXPECT_EQ(messageOf([&] { parseText(d.text()); }),
            field + ".count = 5: must be in [1, the accessor's count 4]");
}

// ---- New vertices: flat and smooth normals, mirroring, tangents ---------------------------------

TEST(Remeshing, FlatAndSmoothNormalsCarryTheCornersAttributes) {
  // Two triangles of the quad with its positions split along the diagonal (a UV seam): vertex
  // 4 is where 0 is and 5 where 2 is, with other texture coordinates.
  Document d = texturedQuad(false, false);
  d.material()["normalTexture"] = {{"index", 0}};
  d.primitive()["attributes"]["POSITION"] = d.accessor(
      floatBytes({0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, 0, 0}), 5126, 6, "VEC3");
  d.primitive()["attributes"]["TEXCOORD_0"] =
      d.accessor(floatBytes({0, 0, 0, 1, 1, 1, 1, 0, 0.5f, 0, 0.5f, 1}), 5126, 6, "VEC2");
  d.primitive()["indices"] =
      d.accessor(valueBytes<std::uint16_t>({0, 1, 2, 4, 5, 3}), 5123, 6, "SCALAR");
  const Mesh flat = *parseText(d.text()).scene.objects[0].mesh;
  ASSERT_EQ(flat.positions.size(), 6u);
  EXPECT_EQ(flat.texcoords0,
            std::vector<glm::vec2>({{0, 0}, {0, 1}, {1, 1}, {0.5f, 0}, {0.5f, 1}, {1, 0}}));
  EXPECT_EQ(flat.normals[4], glm::vec3(0, 0, 1));
  GltfOptions smooth;
  smooth.missingNormals = GltfNormals::Smooth;
  const Mesh welded = *parseText(d.text(), smooth).scene.objects[0].mesh;
  // The seam's corners keep their own coordinates: 6 vertices, not the 4 positions.
  ASSERT_EQ(welded.positions.size(), 6u);
  for (std::size_t k = 0; k < welded.indices.size(); ++k)
    EXPECT_EQ(welded.texcoords0[welded.indices[k]], flat.texcoords0[k]) << k;
  // A normal map on a mesh without normals: flat normals, then generated tangents.
  EXPECT_EQ(flat.tangents.size(), flat.positions.size());
}

// B = w cross(N, T) in world space, for the object's mesh vertex `v`.
glm::vec3 worldBitangent(const Object& o, std::size_t v) {
  const glm::mat3 m(o.model);
  const glm::vec3 n = m * o.mesh->normals[v];
  const glm::vec3 t = m * glm::vec3(o.mesh->tangents[v]);
  return o.mesh->tangents[v].w * glm::cross(n, t);
}

TEST(Remeshing, AMirroringNodeNegatesTangentXAndFlipsItsHandedness) {
  Document d = texturedQuad();
  d.material()["normalTexture"] = {{"index", 0}};
  const glm::vec4 tangent = glm::normalize(glm::vec4(1, 0.5f, 0, 0));
  d.primitive()["attributes"]["TANGENT"] =
      d.accessor(floatBytes({tangent.x, tangent.y, 0, 1, tangent.x, tangent.y, 0, 1, tangent.x,
                             tangent.y, 0, 1, tangent.x, tangent.y, 0, 1}),
                 5126, 4, "VEC4");
  d.json["nodes"][0]["scale"] = {-1, 1, 1};
  const Object o = parseText(d.text()).scene.objects[0];
  EXPECT_GT(glm::determinant(glm::mat3(o.model)), 0.0f);
  EXPECT_NEAR(glm::length(o.mesh->tangents[0] - glm::vec4(-tangent.x, tangent.y, 0, -1)), 0.0f,
              1e-6f);
  // What glTF puts in the world under W = diag(-1, 1, 1): the tangent W T, and the bitangent W B
  // of the object's own frame B = w cross(N, T) (a reflection maps the frame, it does not
  // recompute a cross product). Facet's mirrored mesh under its own model matrix gives the same.
  const glm::mat3 w(glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));
  const glm::vec3 expectedT = w * glm::vec3(tangent);
  const glm::vec3 expectedB = w * glm::cross(glm::vec3(0, 0, 1), glm::vec3(tangent));
  for (std::size_t v = 0; v < o.mesh->positions.size(); ++v) {
    const glm::vec3 t = glm::mat3(o.model) * glm::vec3(o.mesh->tangents[v]);
    EXPECT_NEAR(glm::length(t - expectedT), 0.0f, 1e-6f) << v;
    EXPECT_NEAR(glm::length(worldBitangent(o, v) - expectedB), 0.0f, 1e-6f) << v;
  }
}

Mesh quad(const std::vector<glm::vec2>& uv) {
  Mesh mesh;
  mesh.positions = {{0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  mesh.normals.assign(4, glm::vec3(0, 0, 1));
  mesh.texcoords0 = uv;
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

TEST(Tangents, AnUprightImageGivesPlusXAndPositiveHandedness) {
  Mesh mesh = quad({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  generateTangents(mesh);
  ASSERT_EQ(mesh.positions.size(), 4u);
  for (const glm::vec4& t : mesh.tangents) {
    EXPECT_NEAR(glm::length(glm::vec3(t) - glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
    EXPECT_EQ(t.w, 1.0f);  // B = cross(+Z, +X) = +Y: the image's top (v = 0)
  }
}

TEST(Tangents, MirroredCoordinatesGiveNegativeHandedness) {
  Mesh mesh = quad({{1, 0}, {1, 1}, {0, 1}, {0, 0}});  // u runs right to left
  generateTangents(mesh);
  for (const glm::vec4& t : mesh.tangents) {
    EXPECT_NEAR(glm::length(glm::vec3(t) - glm::vec3(-1, 0, 0)), 0.0f, 1e-6f);
    EXPECT_EQ(t.w, -1.0f);  // B = -cross(+Z, -X) = +Y still points to the image's top
  }
  // The second set, on request.
  Mesh second = quad({{0, 0}, {0, 0}, {0, 0}, {0, 0}});
  second.texcoords1 = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  generateTangents(second, 1);
  EXPECT_NEAR(second.tangents[0].x, 1.0f, 1e-6f);
}

TEST(Tangents, AVertexWhoseTrianglesDisagreeIsSplit) {
  // Two quads side by side; the right one mirrors the texture across their shared edge (x = 1).
  Mesh mesh;
  mesh.positions = {{0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  mesh.normals.assign(6, glm::vec3(0, 0, 1));
  mesh.texcoords0 = {{0, 0}, {0, 1}, {1, 1}, {1, 0}, {0, 1}, {0, 0}};
  mesh.colors.assign(6, glm::vec4(0.5f));
  mesh.indices = {0, 1, 2, 0, 2, 3, 3, 2, 4, 3, 4, 5};
  generateTangents(mesh);
  // Vertices 2 and 3 (on the edge) are used by both handednesses: each gets a copy.
  ASSERT_EQ(mesh.positions.size(), 8u);
  ASSERT_EQ(mesh.texcoords0.size(), 8u);
  ASSERT_EQ(mesh.colors.size(), 8u);
  ASSERT_EQ(mesh.tangents.size(), 8u);
  for (std::size_t k = 0; k < 6; ++k) {
    const glm::vec4 t = mesh.tangents[mesh.indices[k]];
    EXPECT_EQ(t.w, 1.0f) << k;
    EXPECT_NEAR(t.x, 1.0f, 1e-6f) << k;
  }
  for (std::size_t k = 6; k < 12; ++k) {
    const std::uint32_t v = mesh.indices[k];
    EXPECT_EQ(mesh.tangents[v].w, -1.0f) << k;
    EXPECT_NEAR(mesh.tangents[v].x, -1.0f, 1e-6f) << k;
  }
  EXPECT_EQ(mesh.positions[mesh.indices[6]], glm::vec3(1, 1, 0));
  EXPECT_NE(mesh.indices[6], 3u);
}

TEST(Tangents, DegenerateCoordinatesGiveAnyUnitVectorPerpendicularToTheNormal) {
  Mesh mesh = quad({{0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0.5f}});
  mesh.normals.assign(4, glm::normalize(glm::vec3(0, 1, 1)));
  generateTangents(mesh);
  for (const glm::vec4& t : mesh.tangents) {
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(glm::vec3(t), mesh.normals[0]), 0.0f, 1e-6f);
    EXPECT_EQ(t.w, 1.0f);
  }
}

// ---- Real models ------------------------------------------------------------------------------

const fs::path kSamples = fs::path(FACET_SOURCE_DIR) / "tests/data/gltf/sample-models";

TEST(SampleModels, DuckHasItsBaseColourTexture) {
  const GltfModel model = loadGltf(kSamples / "Duck/Duck.glb");
  ASSERT_EQ(model.scene.objects.size(), 1u);
  const Material& m = model.scene.objects[0].material;
  ASSERT_TRUE(m.surface && m.surface->baseColor);
  EXPECT_GT(m.surface->baseColor->image->width, 0);
  EXPECT_EQ(m.surface->baseColor->sampler.minFilter, TextureFilter::Nearest);  // 9986
  EXPECT_EQ(m.surface->baseColor->sampler.mipFilter, TextureFilter::Linear);
  EXPECT_EQ(model.scene.objects[0].mesh->texcoords0.size(),
            model.scene.objects[0].mesh->positions.size());
}

TEST(SampleModels, TwoSidedPlaneReadsItsPngFilesAndTangents) {
  const GltfModel model = loadGltf(kSamples / "TwoSidedPlane/TwoSidedPlane.gltf");
  const Object& o = model.scene.objects[0];
  ASSERT_TRUE(o.material.surface);
  EXPECT_TRUE(o.material.surface->baseColor && o.material.surface->metallicRoughness &&
              o.material.surface->normal);
  EXPECT_TRUE(o.twoSided);
  EXPECT_EQ(o.mesh->tangents.size(), o.mesh->positions.size());
  EXPECT_EQ(o.mesh->tangents[0], glm::vec4(0, 0, -1, 1));  // as the file gives them
}

TEST(SampleModels, VertexColoursReachTheMesh) {
  const GltfModel box = loadGltf(kSamples / "BoxVertexColors/BoxVertexColors.glb");
  bool coloured = false;
  for (const Object& o : box.scene.objects) coloured = coloured || !o.mesh->colors.empty();
  EXPECT_TRUE(coloured);
  const GltfModel test = loadGltf(kSamples / "VertexColorTest/VertexColorTest.glb");
  std::size_t colouredObjects = 0;
  for (const Object& o : test.scene.objects) colouredObjects += !o.mesh->colors.empty();
  EXPECT_GT(colouredObjects, 0u);
}

TEST(SampleModels, EveryCopiedModelLoads) {
  for (const char* name : {"Box/Box.glb", "OrientationTest/OrientationTest.glb",
                           "TextureCoordinateTest/TextureCoordinateTest.glb"}) {
    EXPECT_EQ(messageOf([&] { loadGltf(kSamples / name); }), "(no error)") << name;
  }
}

// The Khronos selection the project keeps beside the repository (../shared/assets), when it is
// there: every one must load (FACET_SAMPLE_MODELS names another folder).
TEST(SampleModels, TheSharedSelectionLoads) {
  const char* chosen = std::getenv("FACET_SAMPLE_MODELS");
  const fs::path dir = chosen && *chosen
                           ? fs::path(chosen)
                           : fs::path(FACET_SOURCE_DIR) / "../shared/assets/gltf/sample-models";
  if (!fs::is_directory(dir)) GTEST_SKIP() << dir << " is not here";
  std::size_t loaded = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!isGltfPath(entry.path())) continue;
    EXPECT_EQ(messageOf([&] {
                const GltfModel model = loadGltf(entry.path());
                EXPECT_FALSE(model.scene.objects.empty());
              }),
              "(no error)")
        << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 15u);
}

}  // namespace
}  // namespace facet
