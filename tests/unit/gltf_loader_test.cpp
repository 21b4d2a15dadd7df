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

#include "facet/errors.hpp"
#include "facet/gltf.hpp"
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

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto byte = [&](std::size_t k) {
      return k < bytes.size() ? static_cast<unsigned char>(bytes[k]) : 0u;
    };
    const unsigned n = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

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
            "extension that Facet does not implement");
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

TEST(Primitives, PointsAndLinesAreRefused) {
  EXPECT_EQ(errorOf(triangleDocument(embedded(), 1)),
            "t.gltf: meshes[0].primitives[0].mode = 1 (LINES): points and lines are not drawn: "
            "Facet renders triangles only");
  EXPECT_EQ(errorOf(triangleDocument(embedded(), 0)),
            "t.gltf: meshes[0].primitives[0].mode = 0 (POINTS): points and lines are not drawn: "
            "Facet renders triangles only");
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

TEST(Mapping, MaterialsFollowTheDocumentedRules) {
  Json document = triangleDocument(embedded());
  document["materials"] = Json::parse(R"([{"alphaMode": "BLEND", "emissiveFactor": [0.1, 0.2, 0.3],
    "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.4, 0.2, 0.5], "metallicFactor": 0.25,
                             "roughnessFactor": 0.5}}])");
  document["meshes"][0]["primitives"][0]["material"] = 0;
  const Material m = parseText(document.dump()).scene.objects[0].material;
  EXPECT_FLOAT_EQ(m.diffuse.r, 0.8f * 0.75f);
  EXPECT_FLOAT_EQ(m.diffuse.a, 0.5f);
  EXPECT_FLOAT_EQ(m.ambient.g, 0.4f * 0.75f);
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

}  // namespace
}  // namespace facet
