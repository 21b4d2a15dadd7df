// Scene files: defaults for everything omitted, and a clear error naming the file, the field
// and the value for everything wrong.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "facet/errors.hpp"
#include "facet/scene_loader.hpp"
#include "facet/scene_writer.hpp"

namespace facet {
namespace {

TEST(SceneFile, MinimalSceneTakesTheDefaults) {
  const Scene scene = parseScene(R"({"objects": [{"shape": "sphere"}]})", "min.json");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.method, ShadingMethod::Phong);
  EXPECT_EQ(scene.camera.position, glm::vec3(0, 0, 3));
  EXPECT_EQ(scene.objects[0].material.diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
  ASSERT_NE(scene.objects[0].mesh, nullptr);
  EXPECT_GT(scene.objects[0].mesh->triangleCount(), 0u);
}

TEST(SceneFile, EveryFieldIsRead) {
  const Scene scene = parseScene(R"({
    "method": "gouraud", "background": [0.1, 0.2, 0.3], "ambient": [0.05, 0.05, 0.05, 1],
    "camera": {"position": [1, 2, 3], "target": [0, 1, 0], "fov_y": 30, "near": 0.5, "far": 20},
    "materials": {"red": {"diffuse": [1, 0, 0], "specular": [1, 1, 1], "shininess": 64, "alpha": 0.5}},
    "lights": [
      {"type": "spot", "position": [0, 4, 0], "spot_direction": [0, -1, 0], "spot_cutoff": 20,
       "spot_exponent": 8, "attenuation": [1, 0.1, 0.01], "attach": {"node": "ball"}},
      {"type": "directional", "direction": [0, 1, 0], "attach": "camera"}],
    "objects": [{"name": "ball", "shape": "sphere", "segments": 12, "rings": 6, "material": "red",
                 "method": "flat", "cull": "back", "two_sided": true, "translate": [1, 0, 0],
                 "scale": 2}]
  })",
                                 "full.json");
  EXPECT_EQ(scene.method, ShadingMethod::Gouraud);
  EXPECT_FLOAT_EQ(scene.camera.fovYDegrees, 30.0f);
  ASSERT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.lights[0].attachment, LightAttachment::Node);
  EXPECT_EQ(scene.lights[0].node, 0);
  EXPECT_FLOAT_EQ(scene.lights[0].spotCutoffDegrees, 20.0f);
  EXPECT_EQ(scene.lights[1].position.w, 0.0f);
  EXPECT_EQ(scene.lights[1].attachment, LightAttachment::Camera);
  const Object& ball = scene.objects[0];
  EXPECT_FLOAT_EQ(ball.material.diffuse.a, 0.5f);
  EXPECT_FLOAT_EQ(ball.material.shininess, 64.0f);
  EXPECT_EQ(ball.method, ShadingMethod::Flat);
  EXPECT_EQ(ball.cull, CullMode::Back);
  EXPECT_TRUE(ball.twoSided);
  EXPECT_FLOAT_EQ(ball.model[3][0], 1.0f);
  EXPECT_FLOAT_EQ(ball.model[0][0], 2.0f);
}

TEST(SceneFile, GouraudClampIsReadAndWritten) {
  EXPECT_EQ(parseScene(R"({})", "a.json").gouraudClamp, GouraudClamp::Fragment);
  EXPECT_EQ(parseScene(R"({"gouraud_clamp": "fragment"})", "a.json").gouraudClamp,
            GouraudClamp::Fragment);
  const Scene vertex = parseScene(R"({"gouraud_clamp": "vertex"})", "a.json");
  EXPECT_EQ(vertex.gouraudClamp, GouraudClamp::Vertex);
  EXPECT_EQ(parseScene(sceneToJson(vertex), "b.json").gouraudClamp, GouraudClamp::Vertex);
  EXPECT_EQ(parseScene(R"({})", "a.json").samples, 1);
  const Scene four = parseScene(R"({"samples": 4})", "a.json");
  EXPECT_EQ(four.samples, 4);
  EXPECT_EQ(parseScene(sceneToJson(four), "b.json").samples, 4);
}

struct BadScene {
  const char* json;
  const char* field;  // must appear in the message
  const char* value;  // must appear in the message
};

void PrintTo(const BadScene& bad, std::ostream* out) {
  *out << bad.json;
}

class BadSceneFile : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneFile, IsRejectedNamingFileFieldAndValue) {
  try {
    parseScene(GetParam().json, "bad.json");
    FAIL() << "accepted: " << GetParam().json;
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("bad.json"), std::string::npos) << message;
    EXPECT_NE(message.find(GetParam().field), std::string::npos) << message;
    EXPECT_NE(message.find(GetParam().value), std::string::npos) << message;
  }
}

const BadScene kBadScenes[] = {
    {R"({"objects": [{"shape": "sphere"}], )", "", ""},  // truncated JSON
    {R"({"objcts": []})", "objcts", ""},
    {R"({"method": "wireframe"})", "method", "wireframe"},
    {R"({"gouraud_clamp": "pixel"})", "gouraud_clamp", "pixel"},
    {R"({"samples": 2})", "samples", "2"},
    {R"({"samples": "four"})", "samples", "four"},
    {R"({"lights": [{"type": "point", "attenuation": [0, 0, 0]}]})", "lights[0].attenuation", "0"},
    {R"({"lights": [{"type": "spot", "spot_cutoff": 120}]})", "lights[0].spot_cutoff", "120"},
    {R"({"lights": [{"type": "spot", "spot_cutoff": 30, "spot_exponent": -1}]})",
     "lights[0].spot_exponent", "-1"},
    {R"({"lights": [{"type": "laser"}]})", "lights[0].type", "laser"},
    {R"({"lights": [{"attach": {"node": "nobody"}}]})", "lights[0].attach", "nobody"},
    {R"({"objects": [{"shape": "sphere", "segments": 2}]})", "objects[0].segments", "2"},
    {R"({"objects": [{"shape": "blob"}]})", "objects[0].shape", "blob"},
    {R"({"objects": [{"material": {"diffuse": [1.5, 0, 0]}}]})", "diffuse", "1.5"},
    {R"({"objects": [{"material": {"shininess": -3}}]})", "shininess", "-3"},
    {R"({"objects": [{"material": "missing"}]})", "objects[0].material", "missing"},
    {R"({"camera": {"fov_y": 0}})", "camera.fov_y", "0"},
    {R"({"camera": {"near": 2, "far": 1}})", "camera", ""},
    {R"({"background": [0, 0]})", "background", ""},
    {R"({"objects": [{"scale": "big"}]})", "objects[0].scale", "big"},
};

INSTANTIATE_TEST_SUITE_P(Errors, BadSceneFile, ::testing::ValuesIn(kBadScenes));

TEST(SceneFile, HostileNestingIsRejectedNotRecursed) {
  const std::string deep =
      "{\"objects\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  try {
    parseScene(deep, "deep.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("nested deeper than"), std::string::npos)
        << error.what();
  }
}

TEST(SceneFile, ProjectiveMatrixIsRejected) {
  EXPECT_THROW(
      parseScene(R"({"objects": [{"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0.5, 0,0,0,1]}]})", "m.json"),
      InputError);
}

TEST(SceneFile, MissingFileNamesTheFile) {
  try {
    loadSceneFile("/nonexistent/scene.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/scene.json"), std::string::npos);
  }
}

TEST(SceneFile, DefaultSceneShowsTheThreeMethods) {
  const Scene scene = defaultScene();
  bool seen[3] = {false, false, false};
  for (const Object& object : scene.objects)
    seen[static_cast<int>(scene.methodFor(object, std::nullopt))] = true;
  EXPECT_TRUE(seen[0] && seen[1] && seen[2]);
  EXPECT_GE(scene.lights.size(), 2u);
  EXPECT_NO_THROW(validateScene(scene, "<default scene>"));
}

TEST(SceneFile, ShippedExampleScenesLoad) {
  const std::filesystem::path dir = std::filesystem::path(FACET_SOURCE_DIR) / "scenes";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(loadSceneFile(entry.path())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 3);
}

}  // namespace
}  // namespace facet
