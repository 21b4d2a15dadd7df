// The glTF validation rules of docs/GLTF.md ("Validation rules"): one test per row, named after
// the Khronos glTF-Validator issue code (or the valid file Facet used to refuse), each on a
// small document built here as JSON. Every message is checked whole.
#include <cstdint>
#include <cstring>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "../support/gltf_writer.hpp"
#include "facet/errors.hpp"
#include "facet/gltf.hpp"

namespace facet {
namespace {

using Json = nlohmann::json;

std::string floats(const std::vector<float>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
}

// Positions of one triangle in z = 0: (0, 0, 0), (1, 0, 0), (0, 1, 0).
const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

// One triangle on node 0 of scene 0; its 36 bytes of positions are buffer 0, a base64 data URI.
Json triangle(const std::vector<float>& positions = kTriangle) {
  Json d = Json::parse(R"({
    "asset": {"version": "2.0"},
    "scenes": [{"nodes": [0]}],
    "nodes": [{"name": "tri", "mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}]})");
  d["buffers"] = {
      {{"byteLength", 36},
       {"uri", "data:application/octet-stream;base64," + test::base64(floats(positions))}}};
  return d;
}

// The triangle with a second accessor (3 x VEC3 float, buffer view 1 over buffer 1) for
// attributes and targets to point at.
Json triangleWithSpareAccessor(const std::string& type = "VEC3") {
  Json d = triangle();
  d["accessors"].push_back(
      {{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", type}});
  d["bufferViews"].push_back({{"buffer", 0}, {"byteLength", 36}});
  return d;
}

GltfModel parseText(const std::string& text) {
  return parseGltf(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), "t.gltf", {},
                   {});
}

GltfModel load(const Json& document) {
  return parseText(document.dump());
}

std::string errorOf(const Json& document) {
  try {
    load(document);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// The warnings, one a line, for a message on failure.
std::string warningsOf(const GltfModel& model) {
  std::string all;
  for (const std::string& w : model.warnings) all += w + "\n";
  return all;
}

bool hasWarning(const GltfModel& model, const std::string& text) {
  for (const std::string& w : model.warnings)
    if (w == text) return true;
  return false;
}

// A .glb of `document` with `bin` as its BIN chunk.
std::string glb(const Json& document, std::string bin) {
  std::string json = document.dump();
  json.resize((json.size() + 3) / 4 * 4, ' ');
  bin.resize((bin.size() + 3) / 4 * 4, '\0');
  std::string out;
  const auto u32 = [&](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>(v >> (8 * k)));
  };
  u32(0x46546C67);
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534A);
  out += json;
  u32(static_cast<std::uint32_t>(bin.size()));
  u32(0x004E4942);
  out += bin;
  return out;
}

// ---- Errors the validator reports --------------------------------------------------------

TEST(ValidationRules, EmptyEntityIsANoteAndDrawingGoesOn) {
  Json d = triangle();
  d["meshes"].push_back({{"primitives", Json::array()}});
  d["nodes"][0]["children"] = Json::array();
  d["nodes"][0]["extensions"] = Json::object();
  const GltfModel model = load(d);
  EXPECT_EQ(model.scene.objects.size(), 1u);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: empty (glTF requires members; ignored): meshes[1].primitives, "
                         "nodes[0].children, nodes[0].extensions"))
      << warningsOf(model);
}

TEST(ValidationRules, UnexpectedExtensionObjectIsANote) {
  Json d = triangle();
  d["extensionsUsed"] = {"KHR_texture_transform", "KHR_lights_punctual"};
  d["nodes"][0]["extensions"] = {{"KHR_texture_transform", {{"offset", {0, 0}}}}};
  d["meshes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
  const GltfModel model = load(d);
  EXPECT_EQ(model.scene.objects.size(), 1u);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: extensions where their specification defines none (ignored "
                         "there): meshes[0].extensions.KHR_lights_punctual, "
                         "nodes[0].extensions.KHR_texture_transform"))
      << warningsOf(model);
}

TEST(ValidationRules, UndeclaredExtensionIsANote) {
  Json d = triangle();
  d["nodes"][0]["extensions"] = {{"EXT_something_else", {{"flag", true}}}};
  const GltfModel model = load(d);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: extensions not declared in extensionsUsed: "
                         "nodes[0].extensions.EXT_something_else"))
      << warningsOf(model);
}

struct Reference {
  const char* name;
  std::function<void(Json&)> edit;
  const char* message;  // after "t.gltf: "
};

class UnresolvedReference : public ::testing::TestWithParam<Reference> {};

TEST_P(UnresolvedReference, IsRefusedNamingThePathAndTheValue) {
  Json d = triangleWithSpareAccessor();
  GetParam().edit(d);
  EXPECT_EQ(errorOf(d), std::string("t.gltf: ") + GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    AnywhereInTheDocument, UnresolvedReference,
    ::testing::Values(
        Reference{"NodeSkin", [](Json& d) { d["nodes"][0]["skin"] = 2; },
                  "nodes[0].skin = 2: no such entry in \"skins\" (the file has 0)"},
        Reference{"NodeCamera", [](Json& d) { d["nodes"][0]["camera"] = 0; },
                  "nodes[0].camera = 0: no such entry in \"cameras\" (the file has 0)"},
        Reference{"TextureSource",
                  [](Json& d) {
                    d["textures"] = {{{"source", 1}}};
                    d["images"] = {{{"uri", "a.png"}}};
                  },
                  "textures[0].source = 1: no such image (the file has 1)"},
        Reference{"TextureSampler",
                  [](Json& d) {
                    d["textures"] = {{{"sampler", 0}}};
                  },
                  "textures[0].sampler = 0: no such sampler (the file has 0)"},
        Reference{"UnusedMaterialsTexture",
                  [](Json& d) {
                    d["materials"] = {{{"occlusionTexture", {{"index", 3}}}}};
                  },
                  "materials[0].occlusionTexture.index = 3: no such texture (the file has 0)"},
        Reference{"SkinJoint",
                  [](Json& d) {
                    d["skins"] = {{{"joints", {0, 7}}}};
                  },
                  "skins[0].joints[1] = 7: no such entry in \"nodes\" (the file has 1)"},
        Reference{"SkinInverseBindMatrices",
                  [](Json& d) {
                    d["skins"] = {{{"joints", {0}}, {"inverseBindMatrices", 9}}};
                  },
                  "skins[0].inverseBindMatrices = 9: no such entry in \"accessors\" (the file "
                  "has 2)"},
        Reference{"AnimationChannelSampler",
                  [](Json& d) {
                    d["animations"] = {
                        {{"samplers", {{{"input", 1}, {"output", 1}}}},
                         {"channels",
                          {{{"sampler", 1}, {"target", {{"node", 0}, {"path", "scale"}}}}}}}};
                  },
                  "animations[0].channels[0].sampler = 1: no such entry in "
                  "\"animations[0].samplers\" (the file has 1)"},
        Reference{"AnimationTargetNode",
                  [](Json& d) {
                    d["animations"] = {
                        {{"samplers", {{{"input", 1}, {"output", 1}}}},
                         {"channels",
                          {{{"sampler", 0}, {"target", {{"node", 4}, {"path", "scale"}}}}}}}};
                  },
                  "animations[0].channels[0].target.node = 4: no such entry in \"nodes\" (the "
                  "file has 1)"},
        Reference{"AnimationSamplerOutput",
                  [](Json& d) {
                    d["animations"] = {
                        {{"samplers", {{{"input", 1}, {"output", 2}}}},
                         {"channels",
                          {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "scale"}}}}}}}};
                  },
                  "animations[0].samplers[0].output = 2: no such entry in \"accessors\" (the "
                  "file has 2)"},
        Reference{"MorphTarget",
                  [](Json& d) {
                    d["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", 5}}};
                  },
                  "meshes[0].primitives[0].targets[0].POSITION = 5: no such entry in "
                  "\"accessors\" (the file has 2)"},
        Reference{"SparseValues",
                  [](Json& d) {
                    d["accessors"][1]["sparse"] = {
                        {"count", 1},
                        {"indices", {{"bufferView", 1}, {"componentType", 5121}}},
                        {"values", {{"bufferView", 6}}}};
                  },
                  "accessors[1].sparse.values.bufferView = 6: no such entry in \"bufferViews\" "
                  "(the file has 2)"}),
    [](const ::testing::TestParamInfo<Reference>& param) { return std::string(param.param.name); });

TEST(ValidationRules, AccessorElementOutOfMaxOrMinBoundIsANote) {
  Json d = triangle();
  d["accessors"][0]["min"] = {0, 0, 0};
  d["accessors"][0]["max"] = {0.5, 1, 0};
  d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 0;
  GltfModel model = load(d);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: accessors[0].max = [0.5, 1, 0]: elements lie above it (the "
                         "elements' maximum [1, 1, 0]) (meshes[0].primitives[0].attributes."
                         "POSITION): Facet's bounds and framing use the vertices"))
      << warningsOf(model);
  d["accessors"][0]["min"] = {0, 0.25, 0};
  d["accessors"][0]["max"] = {1, 1, 0};
  model = load(d);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: accessors[0].min = [0, 0.25, 0]: elements lie below it (the "
                         "elements' minimum [0, 0, 0]) (meshes[0].primitives[0].attributes."
                         "POSITION): Facet's bounds and framing use the vertices"))
      << warningsOf(model);
}

TEST(ValidationRules, AccessorMaxOrMinMismatchIsANoteAndCorrectBoundsAreSilent) {
  Json d = triangle();
  d["accessors"][0]["min"] = {-1, 0, 0};
  d["accessors"][0]["max"] = {1, 2, 0};
  GltfModel model = load(d);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: accessors[0].min = [-1, 0, 0]: not the elements' minimum "
                         "[0, 0, 0] (meshes[0].primitives[0].attributes.POSITION): Facet's "
                         "bounds and framing use the vertices"))
      << warningsOf(model);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: accessors[0].max = [1, 2, 0]: not the elements' maximum "
                         "[1, 1, 0] (meshes[0].primitives[0].attributes.POSITION): Facet's "
                         "bounds and framing use the vertices"))
      << warningsOf(model);
  d["accessors"][0]["min"] = {0, 0, 0};
  d["accessors"][0]["max"] = {1, 1, 0};
  model = load(d);
  for (const std::string& w : model.warnings) EXPECT_EQ(w.find("accessors[0]"), std::string::npos);
}

// Appends `bytes` as a buffer of its own (a base64 data URI), a buffer view over it and an
// accessor of `count` elements reading it; returns the accessor's index.
int addAccessor(Json& d, const std::string& bytes, int componentType, std::size_t count,
                const std::string& type, bool normalized = false) {
  d["buffers"].push_back({{"byteLength", bytes.size()},
                          {"uri", "data:application/octet-stream;base64," + test::base64(bytes)}});
  d["bufferViews"].push_back({{"buffer", d["buffers"].size() - 1}, {"byteLength", bytes.size()}});
  Json accessor = {{"bufferView", d["bufferViews"].size() - 1},
                   {"componentType", componentType},
                   {"count", count},
                   {"type", type}};
  if (normalized) accessor["normalized"] = true;
  d["accessors"].push_back(accessor);
  return static_cast<int>(d["accessors"].size() - 1);
}

// Material 0 on the triangle, with a one-texel PNG as `slot` ("baseColorTexture" under
// pbrMetallicRoughness, or "normalTexture"), which reads TEXCOORD_0.
void addTexturedMaterial(Json& d, const std::string& slot) {
  const std::string png = test::pngBytes(1, 1, 4, 8, {128, 128, 255, 255});
  d["images"] = {{{"uri", "data:image/png;base64," + test::base64(png)}}};
  d["textures"] = {{{"source", 0}}};
  if (slot == "normalTexture")
    d["materials"] = {{{"normalTexture", {{"index", 0}}}}};
  else
    d["materials"] = {{{"pbrMetallicRoughness", {{slot, {{"index", 0}}}}}}};
  d["meshes"][0]["primitives"][0]["material"] = 0;
}

// The rows for the other accessors Facet reads: their min and max are compared as POSITION's
// are, and a disagreement is a note (Facet reads neither); what is drawn comes from the elements.
TEST(ValidationRules, AccessorBoundsOfNormalAreANote) {
  Json d = triangle();
  const int normals = addAccessor(d, floats({0, 0, 1, 0, 0, 1, 0, 0, 1}), 5126, 3, "VEC3");
  d["accessors"][normals]["min"] = {0, 0, 1};
  d["accessors"][normals]["max"] = {0, 0, 0.5};
  d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = normals;
  const GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].mesh->normals[0], glm::vec3(0, 0, 1));
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: accessors[1].max = [0, 0, 0.5]: elements lie above it (the "
                         "elements' maximum [0, 0, 1]) (meshes[0].primitives[0].attributes."
                         "NORMAL): Facet uses the elements, not min and max"))
      << warningsOf(model);
}

TEST(ValidationRules, AccessorBoundsOfTangentAreANoteWhereTheTangentsAreRead) {
  Json d = triangle();
  addTexturedMaterial(d, "normalTexture");
  d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] =
      addAccessor(d, floats({0, 0, 1, 0, 0, 1, 0, 0, 1}), 5126, 3, "VEC3");
  d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] =
      addAccessor(d, floats({0, 0, 1, 0, 0, 1}), 5126, 3, "VEC2");
  const int tangents =
      addAccessor(d, floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}), 5126, 3, "VEC4");
  d["accessors"][tangents]["min"] = {0, 0, 0, 1};
  d["accessors"][tangents]["max"] = {1, 0, 0, 1};
  d["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = tangents;
  const GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].mesh->tangents[0], glm::vec4(1, 0, 0, 1));
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: accessors[3].min = [0, 0, 0, 1]: not the elements' minimum "
                         "[1, 0, 0, 1] (meshes[0].primitives[0].attributes.TANGENT): Facet uses "
                         "the elements, not min and max"))
      << warningsOf(model);
}

TEST(ValidationRules, AccessorBoundsOfTexcoordAreANoteWhereTheCoordinatesAreRead) {
  Json d = triangle();
  addTexturedMaterial(d, "baseColorTexture");
  const int uv = addAccessor(d, floats({0, 0, 1, 0, 0, 1}), 5126, 3, "VEC2");
  d["accessors"][uv]["min"] = {0.25, 0};
  d["accessors"][uv]["max"] = {1, 1};
  d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv;
  const GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].mesh->texcoords0[0], glm::vec2(0, 0));
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: accessors[1].min = [0.25, 0]: elements lie below it (the "
                         "elements' minimum [0, 0]) (meshes[0].primitives[0].attributes."
                         "TEXCOORD_0): Facet uses the elements, not min and max"))
      << warningsOf(model);
}

TEST(ValidationRules, AccessorBoundsOfColorAreANoteInTheStoredValues) {
  Json d = triangle();
  // Normalised unsigned bytes: min and max are in the stored integers (255), not in [0, 1].
  const std::string bytes = {'\xff', '\0',   '\0', '\xff', '\0',   '\xff',
                             '\0',   '\xff', '\0', '\0',   '\xff', '\xff'};
  const int colours = addAccessor(d, bytes, 5121, 3, "VEC4", true);
  d["accessors"][colours]["min"] = {0, 0, 0, 255};
  d["accessors"][colours]["max"] = {255, 255, 255, 255};
  d["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = colours;
  GltfModel model = load(d);
  for (const std::string& w : model.warnings) EXPECT_EQ(w.find("accessors[1]"), std::string::npos);
  d["accessors"][colours]["max"] = {1, 1, 1, 1};
  model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].mesh->colors[0], glm::vec4(1, 0, 0, 1));
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: accessors[1].max = [1, 1, 1, 1]: elements lie above it (the "
                         "elements' maximum [255, 255, 255, 255]) (meshes[0].primitives[0]."
                         "attributes.COLOR_0): Facet uses the elements, not min and max"))
      << warningsOf(model);
}

TEST(ValidationRules, AccessorBoundsOfIndicesAreANote) {
  Json d = triangle();
  const std::string bytes = {'\0', '\0', '\1', '\0', '\2', '\0'};  // 0, 1, 2 as unsigned shorts
  const int indices = addAccessor(d, bytes, 5123, 3, "SCALAR");
  d["accessors"][indices]["min"] = {0};
  d["accessors"][indices]["max"] = {1};
  d["meshes"][0]["primitives"][0]["indices"] = indices;
  const GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].mesh->triangleCount(), 1u);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: accessors[1].max = [1]: elements lie above it (the elements' "
                         "maximum [2]) (meshes[0].primitives[0].indices): Facet uses the "
                         "elements, not min and max"))
      << warningsOf(model);
}

TEST(ValidationRules, AccessorBoundsOfUnreadAttributesAreNotCompared) {
  Json d = triangle();
  // JOINTS_0 and WEIGHTS_0 (skinning is not drawn) and a TEXCOORD_0 no texture reads.
  const std::string joints(12, '\0');
  const int j = addAccessor(d, joints, 5121, 3, "VEC4");
  const int w = addAccessor(d, floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}), 5126, 3, "VEC4");
  const int uv = addAccessor(d, floats({0, 0, 1, 0, 0, 1}), 5126, 3, "VEC2");
  for (int a : {j, w, uv}) {
    d["accessors"][a]["min"] = Json::array();
    d["accessors"][a]["max"] = Json::array();
    for (int c = 0; c < (a == uv ? 2 : 4); ++c) {
      d["accessors"][a]["min"].push_back(7);
      d["accessors"][a]["max"].push_back(7);
    }
  }
  d["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = j;
  d["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = w;
  d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv;
  const GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  for (const std::string& text : model.warnings)
    EXPECT_TRUE(text.find(".min =") == std::string::npos &&
                text.find(".max =") == std::string::npos)
        << text;
}

TEST(ValidationRules, ValueNotInRangeIsRefusedForWhatFacetReads) {
  Json d = triangle();
  d["meshes"][0]["primitives"][0]["material"] = 0;
  d["materials"] = {{{"pbrMetallicRoughness", {{"metallicFactor", 1.5}}}}};
  EXPECT_EQ(errorOf(d),
            "t.gltf: materials[0].pbrMetallicRoughness.metallicFactor = 1.5: must be in [0, 1]");
  d = triangle();
  d["bufferViews"][0]["byteStride"] = 2;
  EXPECT_EQ(errorOf(d),
            "t.gltf: bufferViews[0].byteStride = 2: must be a multiple of 4 in [4, 252]");
  d = triangle();
  d["accessors"][0]["componentType"] = 5124;
  EXPECT_EQ(errorOf(d), "t.gltf: accessors[0].componentType = 5124: not a glTF component type");
  d = triangle();
  d["meshes"][0]["primitives"][0]["mode"] = 7;
  EXPECT_EQ(errorOf(d),
            "t.gltf: meshes[0].primitives[0].mode = 7: not a glTF primitive mode (0 to 6)");
  d = triangle();
  d["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0}}}}};
  d["nodes"][0]["camera"] = 0;
  EXPECT_EQ(errorOf(d), "t.gltf: cameras[0].perspective.znear = 0: must be > 0");
}

TEST(ValidationRules, UnsatisfiedDependencyIsRefused) {
  Json d = triangle();
  d["accessors"].push_back(
      {{"byteOffset", 4}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  EXPECT_EQ(errorOf(d),
            "t.gltf: accessors[1].byteOffset = 4: given without a bufferView to offset into");
  d = triangle();
  d["cameras"] = {{{"type", "orthographic"}}};
  EXPECT_EQ(errorOf(d),
            "t.gltf: cameras[0].orthographic = (missing): required by type \"orthographic\"");
}

TEST(ValidationRules, UnsatisfiedDependencyOfAnImageMimeTypeIsANote) {
  Json d = triangle();
  d["images"] = {{{"bufferView", 0}}};
  const GltfModel model = load(d);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: images[0].mimeType is missing (glTF requires it with a "
                         "bufferView): the image's bytes decide its type"))
      << warningsOf(model);
}

TEST(ValidationRules, UndefinedPropertyIsRefusedWhereFacetReadsIt) {
  Json d = triangle();
  d["accessors"][0]["sparse"] = {{"count", 1},
                                 {"indices", {{"bufferView", 0}, {"componentType", 5121}}}};
  EXPECT_EQ(errorOf(d), "t.gltf: accessors[0].sparse.values = (missing): required");
  d = triangle();
  d["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"texCoord", 0}}}}}}};
  EXPECT_EQ(errorOf(d),
            "t.gltf: materials[0].pbrMetallicRoughness.baseColorTexture.index = (missing): "
            "required");
  d = triangle();
  d["cameras"] = {{{"type", "perspective"}, {"perspective", {{"znear", 0.1}}}}};
  EXPECT_EQ(errorOf(d), "t.gltf: cameras[0].perspective.yfov = (missing): required");
}

TEST(ValidationRules, UndefinedPropertyInAnimationsAndSkinsIsRefusedToo) {
  Json d = triangle();
  d["skins"] = {Json::object({{"name", "bare"}})};
  EXPECT_EQ(errorOf(d), "t.gltf: skins[0].joints = (missing): required");
  d = triangle();
  d["animations"] = {{{"samplers", {{{"input", 0}, {"output", 0}}}},
                      {"channels", {{{"target", {{"node", 0}, {"path", "scale"}}}}}}}};
  EXPECT_EQ(errorOf(d), "t.gltf: animations[0].channels[0].sampler = (missing): required");
}

TEST(ValidationRules, MeshPrimitiveInvalidAttributeIsANoteWhenNotRead) {
  Json d = triangleWithSpareAccessor();
  d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD"] = 1;
  d["meshes"][0]["primitives"][0]["attributes"]["COLOR_01"] = 1;
  d["meshes"][0]["primitives"][0]["attributes"]["_TEMPERATURE"] = 1;
  // TANGENT is read only for a normal texture: a VEC3 one is not read.
  d["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = 1;
  const GltfModel model = load(d);
  EXPECT_EQ(model.scene.objects.size(), 1u);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: attributes glTF does not define (not read; custom ones start "
                         "with '_'): meshes[0].primitives[0].attributes.COLOR_01, "
                         "meshes[0].primitives[0].attributes.TEXCOORD"))
      << warningsOf(model);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: attributes of a type glTF does not allow for them (not read): "
                         "meshes[0].primitives[0].attributes.TANGENT (VEC3, 5126)"))
      << warningsOf(model);
}

TEST(ValidationRules, MeshPrimitiveInvalidAttributeIsRefusedWhenRead) {
  Json d = triangleWithSpareAccessor("VEC2");
  d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 1;
  EXPECT_EQ(errorOf(d),
            "t.gltf: accessors[1].type = VEC2: used as meshes[0].primitives[0].attributes.NORMAL, "
            "which must be VEC3");
}

TEST(ValidationRules, ImageMimeTypeInvalidIsANoteAndTheBytesDecide) {
  Json d = triangle();
  const std::string png = test::pngBytes(1, 1, 4, 8, {255, 0, 0, 255});  // one red texel
  // In a buffer view: tinygltf replaces the mimeType of a data URI with the URI's own.
  d["buffers"].push_back({{"byteLength", png.size()},
                          {"uri", "data:application/octet-stream;base64," + test::base64(png)}});
  d["bufferViews"].push_back({{"buffer", 1}, {"byteLength", png.size()}});
  d["images"] = {{{"bufferView", 1}, {"mimeType", "image/jpeg"}}};
  d["textures"] = {{{"source", 0}}};
  d["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  d["meshes"][0]["primitives"][0]["material"] = 0;
  d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 1;
  d["accessors"].push_back(
      {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
  d["bufferViews"].push_back({{"buffer", 0}, {"byteLength", 24}});
  const GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  ASSERT_TRUE(model.scene.objects[0].material.surface);
  EXPECT_TRUE(model.scene.objects[0].material.surface->baseColor.has_value());
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: images[0].mimeType = \"image/jpeg\", but the bytes are PNG: "
                         "read as PNG"))
      << warningsOf(model);
}

TEST(ValidationRules, InvalidUriIsRefusedNamingIt) {
  Json d = triangle();
  d["buffers"][0]["uri"] = "tri%zz.bin";
  EXPECT_EQ(errorOf(d),
            "t.gltf: buffers[0].uri = \"tri%zz.bin\": not a valid URI: '%' at character 3 must "
            "be followed by two hexadecimal digits");
  d = triangle();
  d["images"] = {{{"uri", "wood%4.png"}}};
  EXPECT_EQ(errorOf(d),
            "t.gltf: images[0].uri = \"wood%4.png\": not a valid URI: '%' at character 4 must "
            "be followed by two hexadecimal digits");
}

TEST(ValidationRules, MorphTargetWithoutBaseAccessorIsANote) {
  Json d = triangleWithSpareAccessor();
  d["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", 1}, {"NORMAL", 1}}};
  const GltfModel model = load(d);
  EXPECT_EQ(model.scene.objects.size(), 1u);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: morph target attributes without a base attribute in their "
                         "primitive (morph targets are ignored): "
                         "meshes[0].primitives[0].targets[0].NORMAL"))
      << warningsOf(model);
}

TEST(ValidationRules, InvalidUriWithAColonOutsideASchemeIsRefusedNamingIt) {
  Json d = triangle();
  d["images"] = {{{"uri", ":"}}};
  EXPECT_EQ(errorOf(d),
            "t.gltf: images[0].uri = \":\": not a valid URI: the ':' at character 0 would end a "
            "scheme, but \"\" is not one (a letter, then letters, digits, '+', '-' or '.')");
  d = triangle();
  d["buffers"].push_back({{"byteLength", 4}, {"uri", "a b:c.bin"}});
  EXPECT_EQ(errorOf(d),
            "t.gltf: buffers[1].uri = \"a b:c.bin\": not a valid URI: the ':' at character 3 "
            "would end a scheme, but \"a b\" is not one (a letter, then letters, digits, '+', "
            "'-' or '.')");
  // A scheme is a URI, but Facet follows none, for images as for buffers, read or not.
  d = triangle();
  d["images"] = {{{"uri", "foo:bar.png"}}};
  EXPECT_EQ(errorOf(d),
            "t.gltf: images[0].uri = \"foo:bar.png\": URI schemes (foo:) are not followed: only "
            "relative file paths and base64 data URIs are read");
  // A colon after the first '/' is part of a path.
  d = triangle();
  d["images"] = {{{"uri", "maps/a:b.png"}}};
  EXPECT_EQ(errorOf(d), "(no error)");
}

TEST(ValidationRules, InvalidDataUriIsRefusedNamingIt) {
  Json d = triangle();
  d["images"] = {{{"uri", "data:image/png;base64,`"}}};
  EXPECT_EQ(errorOf(d),
            "t.gltf: images[0].uri = \"data:image/png;base64,`\": not a valid data URI: '`' at "
            "character 22 is not base64 (A-Z, a-z, 0-9, '+', '/', '=' at the end)");
  d["images"][0]["uri"] = "data:image/png,abc";
  EXPECT_EQ(errorOf(d),
            "t.gltf: images[0].uri = \"data:image/png,abc\": not a data URI Facet reads: image "
            "data URIs must be data:<type>;base64,<data>");
  d["images"][0]["uri"] = "data:image/png;base64,AAAAA";
  EXPECT_EQ(errorOf(d),
            "t.gltf: images[0].uri = \"data:image/png;base64,AAAAA\": not a valid data URI: 5 "
            "base64 characters cannot encode whole bytes");
  // tinygltf would keep the bytes before the break and read the buffer short.
  d = triangle();
  const std::string written = d["buffers"][0]["uri"];
  const std::string uri = written.substr(0, 40) + "*" + written.substr(40);
  d["buffers"][0]["uri"] = uri;
  EXPECT_EQ(errorOf(d),
            "t.gltf: buffers[0].uri = \"" + uri.substr(0, 56) +
                "...: not a valid data URI: '*' at character 40 is not base64 (A-Z, a-z, 0-9, "
                "'+', '/', '=' at the end)");
}

TEST(ValidationRules, OneOfMismatchAnImageWithoutUriOrBufferViewIsRefused) {
  Json d = triangle();
  d["images"] = {Json::object()};
  EXPECT_EQ(errorOf(d), "t.gltf: images[0] = {}: an image needs a uri or a bufferView");
}

TEST(ValidationRules, InvalidJsonAByteOrderMarkIsANote) {
  const GltfModel model = parseText("\xEF\xBB\xBF" + triangle().dump());
  EXPECT_EQ(model.scene.objects.size(), 1u);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: the JSON starts with a UTF-8 byte order mark, which glTF "
                         "forbids: read without it"))
      << warningsOf(model);
  EXPECT_EQ(load(triangle()).warnings.size(), 1u);  // the headlight alone
}

TEST(ValidationRules, ValueNotInRangeANumberTooLargeForADoubleNamesItsField) {
  std::string text = triangle().dump();
  const std::string node = "{\"mesh\":0,\"name\":\"tri\"}";
  ASSERT_NE(text.find(node), std::string::npos);
  text.replace(text.find(node), node.size(),
               "{\"mesh\":0,\"name\":\"tri\",\"translation\":[0,\n-1e309,0]}");
  try {
    parseText(text);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.gltf: nodes[0].translation[1] = -1e309: a number too large for a double (JSON "
              "line 2)");
  }
}

TEST(ValidationRules, NodeMatrixTrsIsANoteAndTheMatrixIsUsed) {
  Json d = triangle();
  d["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1};
  d["nodes"][0]["translation"] = {5, 0, 0};
  d["nodes"][0]["scale"] = {3, 3, 3};
  const GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].model[3][0], 2.0f);
  EXPECT_EQ(model.scene.objects[0].model[0][0], 1.0f);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: nodes with both a matrix and translation, rotation or scale "
                         "(glTF allows one or the other; the matrix is used): nodes[0] "
                         "(translation/scale)"))
      << warningsOf(model);
}

TEST(ValidationRules, NodeMatrixNonTrsIsANoteAndDrawingGoesOn) {
  // A shear: columns (1, 0, 0) and (1, 1, 0) are not orthogonal.
  Json d = triangle();
  d["nodes"][0]["matrix"] = {1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].model[1][0], 1.0f);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: node matrices that are not a translation, rotation and scale "
                         "(glTF requires one; drawn as the matrix gives it): "
                         "nodes[0].matrix = [1,0,0,0,1,1,0,0,0,0,1,0,0,0,0,1]"))
      << warningsOf(model);
  // A rotation about z by 90 degrees times a scale (2, 3, 1), translated: decomposable, silent.
  d["nodes"][0]["matrix"] = {0, 2, 0, 0, -3, 0, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1};
  model = load(d);
  EXPECT_EQ(model.warnings.size(), 1u) << warningsOf(model);  // the headlight alone
  // Outside the drawn scene too.
  d = triangle();
  d["nodes"].push_back({{"matrix", {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}}});
  model = load(d);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: node matrices that are not a translation, rotation and scale "
                         "(glTF requires one; drawn as the matrix gives it): "
                         "nodes[1].matrix = [1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1]"))
      << warningsOf(model);
}

TEST(ValidationRules, RotationNonUnitIsANoteAndTheQuaternionNormalised) {
  Json d = triangle();
  d["nodes"][0]["rotation"] = {0, 0, 2, 0};  // 180 degrees about z, length 2
  GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_NEAR(model.scene.objects[0].model[0][0], -1.0f, 1e-6f);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: node rotations that are not unit quaternions (glTF requires "
                         "one; normalised): nodes[0].rotation = [0,0,2,0] (length 2)"))
      << warningsOf(model);
  // A unit quaternion as float data stores it (to about 1e-7) is silent.
  d["nodes"][0]["rotation"] = {0, 0, 0.70710677, 0.70710677};
  model = load(d);
  EXPECT_EQ(model.warnings.size(), 1u) << warningsOf(model);  // the headlight alone
}

TEST(ValidationRules, NodeLoopIsRefusedWhereverItIs) {
  // Nodes 1 -> 2 -> 3 -> 1, which no scene draws.
  Json d = triangle();
  d["nodes"].push_back({{"children", {2}}});
  d["nodes"].push_back({{"children", {3}}});
  d["nodes"].push_back({{"children", {1}}});
  EXPECT_EQ(errorOf(d),
            "t.gltf: nodes[1] = (its own ancestor): the children form a cycle (nodes[1] -> "
            "nodes[2] -> nodes[3] -> nodes[1]): glTF's nodes form trees");
  d["nodes"][3]["children"] = {3};
  d["nodes"][2].erase("children");
  EXPECT_EQ(errorOf(d),
            "t.gltf: nodes[3] = (its own ancestor): the children form a cycle (nodes[3] -> "
            "nodes[3]): glTF's nodes form trees");
}

TEST(ValidationRules, NodeParentOverrideIsRefusedWhereverItIs) {
  Json d = triangle();
  d["nodes"].push_back({{"children", {3}}});
  d["nodes"].push_back({{"children", {3}}});
  d["nodes"].push_back(Json::object({{"name", "shared"}}));
  EXPECT_EQ(errorOf(d),
            "t.gltf: nodes[2].children[0] = 3: nodes[3] already has a parent (nodes[1]): a node "
            "may have one parent (glTF's nodes form trees)");
}

TEST(ValidationRules, SceneNonRootNodeIsRefused) {
  Json d = triangle();
  d["nodes"].push_back({{"children", {0}}});
  EXPECT_EQ(errorOf(d),
            "t.gltf: scenes[0].nodes[0] = 0: nodes[0] is a child of nodes[1]: a scene lists root "
            "nodes only (its parent's transform would be lost)");
  // In a scene that is not drawn too.
  d = triangle();
  d["nodes"].push_back({{"children", {2}}});
  d["nodes"].push_back(Json::object({{"name", "child"}}));
  d["scenes"].push_back({{"nodes", {2}}});
  EXPECT_EQ(errorOf(d),
            "t.gltf: scenes[1].nodes[0] = 2: nodes[2] is a child of nodes[1]: a scene lists root "
            "nodes only (its parent's transform would be lost)");
}

TEST(ValidationRules, UnsatisfiedDependencyOfANodeLightWithoutTheLightsIsRefused) {
  Json d = triangle();
  d["extensionsUsed"] = {"KHR_lights_punctual"};
  d["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
  EXPECT_EQ(errorOf(d),
            "t.gltf: nodes[0].extensions.KHR_lights_punctual.light = 0: no such light: the file "
            "has no lights (extensions.KHR_lights_punctual.lights at its top level is missing or "
            "empty)");
  d["extensions"] = {{"KHR_lights_punctual", {{"lights", Json::array()}}}};
  EXPECT_EQ(errorOf(d),
            "t.gltf: nodes[0].extensions.KHR_lights_punctual.light = 0: no such light: the file "
            "has no lights (extensions.KHR_lights_punctual.lights at its top level is missing or "
            "empty)");
}

TEST(ValidationRules, UndefinedPropertyASpotLightWithoutSpotOrTheLightsArrayIsRefused) {
  Json d = triangle();
  d["extensionsUsed"] = {"KHR_lights_punctual"};
  d["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "spot"}}}}}}};
  EXPECT_EQ(errorOf(d),
            "t.gltf: extensions.KHR_lights_punctual.lights[0].spot = (missing): required by type "
            "\"spot\"");
  // The extension's object at the root without its lights, used by a node or not.
  d["extensions"]["KHR_lights_punctual"] = Json::object();
  EXPECT_EQ(errorOf(d), "t.gltf: extensions.KHR_lights_punctual.lights = (missing): required");
}

TEST(ValidationRules, ExtensionsInTheirPlacesAreNotNotedAsMisplaced) {
  // KHR_materials_variants at the root and in a primitive; KHR_texture_transform in a
  // textureInfo of a material extension.
  Json d = triangle();
  d["extensionsUsed"] = {"KHR_materials_variants", "KHR_materials_sheen", "KHR_texture_transform"};
  d["extensions"] = {{"KHR_materials_variants", {{"variants", {{{"name", "plain"}}}}}}};
  d["meshes"][0]["primitives"][0]["extensions"] = {
      {"KHR_materials_variants", {{"mappings", {{{"material", 0}, {"variants", {0}}}}}}}};
  d["meshes"][0]["primitives"][0]["material"] = 0;
  d["materials"] = {
      {{"extensions",
        {{"KHR_materials_sheen",
          {{"sheenColorTexture",
            {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {2, 2}}}}}}}}}}}}}};
  d["textures"] = {Json::object({{"name", "unused"}})};
  GltfModel model = load(d);
  for (const std::string& w : model.warnings)
    EXPECT_EQ(w.find("specification defines none"), std::string::npos) << w;
  // On the mesh (not its primitive) variants are misplaced.
  d["meshes"][0]["extensions"] = {
      {"KHR_materials_variants", {{"mappings", {{{"material", 0}, {"variants", {0}}}}}}}};
  model = load(d);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: extensions where their specification defines none (ignored "
                         "there): meshes[0].extensions.KHR_materials_variants"))
      << warningsOf(model);
}

// ---- Valid files that Facet used to refuse -------------------------------------------------

TEST(ValidFiles, AnUnusedBufferWithoutUriInAGltfIsANote) {
  Json d = triangle();
  d["buffers"].push_back({{"byteLength", 1024}});
  const GltfModel model = load(d);
  EXPECT_EQ(model.scene.objects.size(), 1u);
  EXPECT_TRUE(hasWarning(
      model, "t.gltf: buffers without a uri that no buffer view uses (ignored): buffers[1]"))
      << warningsOf(model);
  // One that a buffer view uses is still refused.
  d["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 4}});
  EXPECT_EQ(errorOf(d),
            "t.gltf: buffers[1].uri = (missing): a buffer needs a uri (only the first buffer of "
            "a .glb is its BIN chunk)");
}

TEST(ValidFiles, IntegersWrittenAsWholeNumbersAreRead) {
  Json d = triangle();
  d["scene"] = 0.0;
  d["scenes"][0]["nodes"][0] = 0.0;
  d["nodes"][0]["mesh"] = 0.0;
  d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 0.0;
  d["meshes"][0]["primitives"][0]["mode"] = 4.0;
  d["accessors"][0]["componentType"] = 5126.0;
  d["accessors"][0]["count"] = 3.0;
  d["bufferViews"][0]["byteLength"] = 36.0;
  d["buffers"][0]["byteLength"] = 36.0;
  const GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].mesh->triangleCount(), 1u);
  // The same inside a .glb, whose JSON chunk is then rewritten around the BIN chunk.
  Json b = triangle();
  b["buffers"][0].erase("uri");
  b["nodes"][0]["mesh"] = 0.0;
  const std::string file = glb(b, floats(kTriangle));
  const GltfModel binary =
      parseGltf(reinterpret_cast<const std::uint8_t*>(file.data()), file.size(), "t.glb", {}, {});
  ASSERT_EQ(binary.scene.objects.size(), 1u);
  EXPECT_EQ(binary.scene.objects[0].mesh->positions[1].x, 1.0f);
}

TEST(ValidFiles, AFractionWhereTheSchemaWantsAnIntegerIsRefusedNamingTheField) {
  Json d = triangle();
  d["nodes"][0]["mesh"] = 1.5;
  EXPECT_EQ(errorOf(d), "t.gltf: nodes[0].mesh = 1.5: expected an integer");
  d = triangle();
  d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 0.25;
  EXPECT_EQ(errorOf(d),
            "t.gltf: meshes[0].primitives[0].attributes.POSITION = 0.25: expected an integer");
  // Numbers in extras and in extensions Facet does not know are not its business.
  d = triangle();
  d["nodes"][0]["extras"] = {{"mesh", 0.5}};
  d["nodes"][0]["extensions"] = {{"EXT_unknown", {{"count", 0.5}}}};
  d["extensionsUsed"] = {"EXT_unknown"};
  EXPECT_EQ(errorOf(d), "(no error)");
}

TEST(ValidFiles, AssetMinVersion20IsReadAndALaterOneRefused) {
  Json d = triangle();
  d["asset"]["minVersion"] = "2.0";
  EXPECT_EQ(errorOf(d), "(no error)");
  d["asset"]["version"] = "2.1";
  d["asset"]["minVersion"] = "2.1";
  EXPECT_EQ(errorOf(d),
            "t.gltf: asset.minVersion = \"2.1\": this reader implements glTF 2.0 (a file that "
            "needs a later version is refused)");
}

TEST(ValidFiles, APerspectiveYfovBelowPiIsReadAndPiOrMoreRefused) {
  Json d = triangle();
  d["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 5}}});
  d["scenes"][0]["nodes"].push_back(1);
  d["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 3.0}, {"znear", 0.1}}}}};
  const GltfModel model = load(d);
  EXPECT_NEAR(model.scene.camera.fovYDegrees, 3.0 * 180.0 / std::numbers::pi, 1e-4);
  d["cameras"][0]["perspective"]["yfov"] = 4.0;
  EXPECT_EQ(errorOf(d), "t.gltf: cameras[0].perspective.yfov = 4: must be in (0, pi) radians");
  d["cameras"][0]["perspective"]["yfov"] = std::numbers::pi;
  EXPECT_EQ(errorOf(d),
            "t.gltf: cameras[0].perspective.yfov = 3.141592653589793: must be in (0, pi) "
            "radians");
}

TEST(ValidFiles, AnAccessorOfAnUnknownTypeThatNothingReadsIsANote) {
  Json d = triangleWithSpareAccessor("VEC5");
  const GltfModel model = load(d);
  EXPECT_EQ(model.scene.objects.size(), 1u);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: accessors without a glTF type that no primitive reads "
                         "(ignored): accessors[1].type = \"VEC5\""))
      << warningsOf(model);
  d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 1;
  EXPECT_EQ(errorOf(d),
            "t.gltf: accessors[1].type = \"VEC5\": not a glTF accessor type (SCALAR, VEC2, VEC3, "
            "VEC4, MAT2, MAT3, MAT4), and meshes[0].primitives[0].attributes.NORMAL reads it");
}

TEST(ValidFiles, ABufferDataUriWithoutBase64IsDecodedAsRfc2397Says) {
  // Every byte percent-encoded.
  std::string encoded;
  for (unsigned char c : floats(kTriangle)) {
    static const char* hex = "0123456789ABCDEF";
    encoded += '%';
    encoded += hex[c >> 4];
    encoded += hex[c & 15];
  }
  Json d = triangle();
  d["buffers"][0]["uri"] = "data:application/gltf-buffer," + encoded;
  GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].mesh->positions[2].y, 1.0f);
  // Plain characters stand for themselves: 36 'A's (0x41) are nine floats of 0x41414141.
  d["buffers"][0]["uri"] = "data:application/gltf-buffer," + std::string(36, 'A');
  model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u) << warningsOf(model);
  float a = 0.0f;
  std::memcpy(&a, "AAAA", 4);
  EXPECT_EQ(model.scene.objects[0].mesh->positions[0].x, a);
  // A length that disagrees, and a broken escape, are refused naming the buffer.
  d = triangle();
  d["buffers"][0]["uri"] = "data:application/gltf-buffer,AAAA";
  EXPECT_EQ(errorOf(d),
            "t.gltf: buffers[0].uri = \"data:application/gltf-buffer,AAAA\": holds 4 bytes, but "
            "byteLength is 36");
  d["buffers"][0]["uri"] = "data:application/gltf-buffer,%4";
  EXPECT_EQ(errorOf(d),
            "t.gltf: buffers[0].uri = \"data:application/gltf-buffer,%4\": not a valid data URI: "
            "'%' at character 29 must be followed by two hexadecimal digits");
}

TEST(ValidFiles, ATriangleListOfFourVerticesDrawsItsWholeTriangleWithANote) {
  std::vector<float> positions = kTriangle;
  positions.insert(positions.end(), {1, 1, 0});
  Json d = triangle(positions);
  d["accessors"][0]["count"] = 4;
  d["bufferViews"][0]["byteLength"] = 48;
  d["buffers"][0]["byteLength"] = 48;
  const GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].mesh->triangleCount(), 1u);
  EXPECT_TRUE(hasWarning(model,
                         "t.gltf: meshes[0].primitives[0]: 4 vertices in a triangle list, not a "
                         "multiple of 3: the last 1 ignored"))
      << warningsOf(model);
}

TEST(ValidFiles, APrimitiveWithoutPositionIsSkippedWithANote) {
  Json d = triangleWithSpareAccessor();
  d["meshes"][0]["primitives"].push_back({{"attributes", {{"NORMAL", 1}}}});
  const GltfModel model = load(d);
  EXPECT_EQ(model.scene.objects.size(), 1u);
  EXPECT_TRUE(
      hasWarning(model,
                 "t.gltf: meshes[0].primitives[1].attributes.POSITION = (missing): skipped: no "
                 "vertices to draw"))
      << warningsOf(model);
}

TEST(ValidFiles, IndicesWithoutABufferViewAreZerosButForTheirSparseElements) {
  Json d = triangle();
  d["accessors"].push_back({{"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}});
  d["meshes"][0]["primitives"][0]["indices"] = 1;
  GltfModel model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u) << warningsOf(model);
  const Mesh& zeros = *model.scene.objects[0].mesh;
  EXPECT_EQ(zeros.triangleCount(), 1u);
  for (std::uint32_t i : zeros.indices) EXPECT_EQ(zeros.positions[i], glm::vec3(0.0f));
  // Sparse elements 1 and 2 (unsigned byte indices 1, 2 in bytes 0-1; unsigned short values
  // 1, 2 in bytes 4-7 of buffer 1) make the triangle 0, 1, 2.
  const std::string sparse("\x01\x02\x00\x00\x01\x00\x02\x00", 8);
  d["buffers"].push_back(
      {{"byteLength", 8}, {"uri", "data:application/octet-stream;base64," + test::base64(sparse)}});
  d["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 2}});
  d["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 4}, {"byteLength", 4}});
  d["accessors"][1]["sparse"] = {{"count", 2},
                                 {"indices", {{"bufferView", 1}, {"componentType", 5121}}},
                                 {"values", {{"bufferView", 2}}}};
  model = load(d);
  ASSERT_EQ(model.scene.objects.size(), 1u) << warningsOf(model);
  const Mesh& mesh = *model.scene.objects[0].mesh;
  ASSERT_EQ(mesh.triangleCount(), 1u);
  EXPECT_EQ(mesh.positions[mesh.indices[0]], glm::vec3(0, 0, 0));
  EXPECT_EQ(mesh.positions[mesh.indices[1]], glm::vec3(1, 0, 0));
  EXPECT_EQ(mesh.positions[mesh.indices[2]], glm::vec3(0, 1, 0));
  // The buffer view and buffer tinygltf was given are not in the model.
  EXPECT_EQ(model.warnings.size(), 1u) << warningsOf(model);
}

}  // namespace
}  // namespace facet
