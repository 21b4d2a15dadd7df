// sceneToJson: what it writes reads back as the same scene, field by field and bit for bit.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/errors.hpp"
#include "facet/scene_loader.hpp"
#include "facet/scene_writer.hpp"

namespace facet {
namespace {

void expectSameMaterial(const Material& a, const Material& b, const std::string& where) {
  EXPECT_EQ(a.ambient, b.ambient) << where;
  EXPECT_EQ(a.diffuse, b.diffuse) << where;
  EXPECT_EQ(a.specular, b.specular) << where;
  EXPECT_EQ(a.emission, b.emission) << where;
  EXPECT_EQ(a.shininess, b.shininess) << where;
}

void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.background, b.background);
  EXPECT_EQ(a.globalAmbient, b.globalAmbient);
  EXPECT_EQ(a.camera.position, b.camera.position);
  EXPECT_EQ(a.camera.target, b.camera.target);
  EXPECT_EQ(a.camera.up, b.camera.up);
  EXPECT_EQ(a.camera.projection, b.camera.projection);
  EXPECT_EQ(a.camera.fovYDegrees, b.camera.fovYDegrees);
  EXPECT_EQ(a.camera.orthoHeight, b.camera.orthoHeight);
  EXPECT_EQ(a.camera.nearPlane, b.camera.nearPlane);
  EXPECT_EQ(a.camera.farPlane, b.camera.farPlane);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const Object& x = a.objects[i];
    const Object& y = b.objects[i];
    const std::string where = "objects[" + std::to_string(i) + "]";
    EXPECT_EQ(x.name, y.name) << where;
    EXPECT_EQ(x.shape.kind, y.shape.kind) << where;
    EXPECT_EQ(x.model, y.model) << where;
    EXPECT_EQ(x.method, y.method) << where;
    EXPECT_EQ(x.cull, y.cull) << where;
    EXPECT_EQ(x.twoSided, y.twoSided) << where;
    expectSameMaterial(x.material, y.material, where);
    ASSERT_EQ(x.backMaterial.has_value(), y.backMaterial.has_value()) << where;
    if (x.backMaterial) expectSameMaterial(*x.backMaterial, *y.backMaterial, where + " back");
    ASSERT_TRUE(x.mesh && y.mesh) << where;
    EXPECT_EQ(x.mesh->positions, y.mesh->positions) << where;
    EXPECT_EQ(x.mesh->indices, y.mesh->indices) << where;
  }
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (std::size_t i = 0; i < a.lights.size(); ++i) {
    const Light& x = a.lights[i];
    const Light& y = b.lights[i];
    const std::string where = "lights[" + std::to_string(i) + "]";
    EXPECT_EQ(x.position, y.position) << where;
    EXPECT_EQ(x.ambient, y.ambient) << where;
    EXPECT_EQ(x.diffuse, y.diffuse) << where;
    EXPECT_EQ(x.specular, y.specular) << where;
    EXPECT_EQ(x.attachment, y.attachment) << where;
    EXPECT_EQ(x.node, y.node) << where;
    EXPECT_EQ(x.spotCutoffDegrees, y.spotCutoffDegrees) << where;
    if (x.spot()) {
      EXPECT_EQ(x.spotDirection, y.spotDirection) << where;
      EXPECT_EQ(x.spotExponent, y.spotExponent) << where;
    }
    if (!x.directional()) {
      EXPECT_EQ(x.attenuation, y.attenuation) << where;
    }
  }
}

TEST(SceneWriter, DefaultSceneReadsBackUnchanged) {
  const Scene scene = defaultScene();
  const std::string text = sceneToJson(scene);
  const Scene back = parseScene(text, "<written>");
  expectSameScene(scene, back);
  EXPECT_EQ(sceneToJson(back), text);
}

TEST(SceneWriter, EveryShippedSceneReadsBackUnchanged) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FACET_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene scene = loadSceneFile(entry.path());
    expectSameScene(scene, parseScene(sceneToJson(scene), "<written>"));
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(SceneWriter, ArbitraryFloatsAndATransformSurviveExactly) {
  Scene scene = parseScene(R"({"objects": [{"name": "a", "shape": "torus"}],
      "lights": [{"type": "spot", "position": [1, 2, 3], "spot_cutoff": 30,
                  "attach": {"node": "a"}}]})",
                           "<test>");
  glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, -1.0f / 3.0f, 7.77f));
  model = glm::rotate(model, 0.123456789f, glm::normalize(glm::vec3(1.0f, 2.0f, 3.0f)));
  model = glm::scale(model, glm::vec3(1.5f, 0.3f, 2.0f / 3.0f));
  scene.objects[0].model = model;
  scene.objects[0].material.diffuse = {0.1f, 0.2f, 1.0f / 3.0f, 0.7f};
  scene.objects[0].material.shininess = 12345.678f;
  scene.objects[0].twoSided = true;
  scene.objects[0].backMaterial = Material{};
  scene.objects[0].backMaterial->diffuse.a = 0.25f;
  scene.objects[0].method = ShadingMethod::Gouraud;
  scene.lights[0].spotDirection = glm::normalize(glm::vec3(0.3f, -1.0f, 0.1f));
  scene.lights[0].spotExponent = 3.3f;
  scene.lights[0].attenuation = {1.0f, 0.01f, 1e-4f};
  scene.camera.fovYDegrees = 33.3f;
  scene.camera.position = {0.1f, 0.2f, 5.0f};
  const Scene back = parseScene(sceneToJson(scene), "<written>");
  expectSameScene(scene, back);
}

TEST(SceneWriter, MeshFromAFileIsRefusedNamingTheObject) {
  Scene scene;
  Object object;
  object.shape.kind = ShapeKind::Mesh;
  object.mesh = std::make_shared<const Mesh>(makeCube());
  scene.objects.push_back(object);
  try {
    (void)sceneToJson(scene);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "objects[0].shape");
  }
}

TEST(SceneWriter, FileIsWrittenWholeAndReadsBack) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("facet-scene-writer-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / "scene.json";
  writeSceneFile(path, defaultScene());
  expectSameScene(defaultScene(), loadSceneFile(path));
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  std::filesystem::remove_all(dir);
}

TEST(SceneWriter, UnwritablePathIsAnInputError) {
  EXPECT_THROW(writeSceneFile("/nonexistent-dir/x.json", defaultScene()), InputError);
}

}  // namespace
}  // namespace facet
