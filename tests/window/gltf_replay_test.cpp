// The scene file a screenshot of a glTF model records (apps/facet_view/gltf_replay.hpp), without
// a window: the viewer's changes to a model given directly, written as a scene file that places
// the model, must load back as the scene the viewer drew; what a "models" entry cannot say must
// be refused, not written wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "controls.hpp"
#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "facet/scene_loader.hpp"
#include "facet/scene_writer.hpp"
#include "gltf_replay.hpp"
#include "tiny_model.hpp"

namespace facet::view {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  const fs::path dir = fs::current_path() / "gltf-replay" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readText(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

double distance(const glm::dvec4& a, const glm::dvec4& b) {
  return glm::length(a - b);
}

ShadingMethod methodOf(const Scene& scene, const Object& object) {
  return scene.methodFor(object, std::nullopt);
}

// The replayed scene draws what the viewer drew: the same camera, objects in the same places
// with the same materials and methods, the same lights in eye space.
void expectSameFrame(const Scene& replayed, const Scene& drawn, double tolerance) {
  EXPECT_EQ(replayed.camera.position, drawn.camera.position);
  EXPECT_EQ(replayed.camera.target, drawn.camera.target);
  EXPECT_EQ(replayed.camera.up, drawn.camera.up);
  EXPECT_EQ(replayed.camera.fovYDegrees, drawn.camera.fovYDegrees);
  EXPECT_EQ(replayed.camera.nearPlane, drawn.camera.nearPlane);
  EXPECT_EQ(replayed.camera.farPlane, drawn.camera.farPlane);
  EXPECT_EQ(replayed.globalAmbient, drawn.globalAmbient);
  EXPECT_EQ(replayed.background, drawn.background);
  EXPECT_EQ(replayed.method, drawn.method);
  ASSERT_EQ(replayed.objects.size(), drawn.objects.size());
  for (std::size_t i = 0; i < drawn.objects.size(); ++i) {
    const Object& a = replayed.objects[i];
    const Object& b = drawn.objects[i];
    SCOPED_TRACE("object " + std::to_string(i));
    for (int c = 0; c < 4; ++c)
      EXPECT_LE(distance(glm::dvec4(a.model[c]), glm::dvec4(b.model[c])), tolerance);
    EXPECT_EQ(methodOf(replayed, a), methodOf(drawn, b));
    EXPECT_EQ(a.material.diffuse, b.material.diffuse);
    EXPECT_EQ(a.material.specular, b.material.specular);
    EXPECT_EQ(a.material.shininess, b.material.shininess);
    EXPECT_EQ(a.cull, b.cull);
    EXPECT_EQ(a.twoSided, b.twoSided);
    EXPECT_EQ(a.mesh->triangleCount(), b.mesh->triangleCount());
  }
  ASSERT_EQ(replayed.lights.size(), drawn.lights.size());
  for (std::size_t l = 0; l < drawn.lights.size(); ++l) {
    SCOPED_TRACE("light " + std::to_string(l));
    const EyeSpaceLight a = toEyeSpace(replayed, replayed.lights[l]);
    const EyeSpaceLight b = toEyeSpace(drawn, drawn.lights[l]);
    EXPECT_LE(distance(a.position, b.position), tolerance);
    EXPECT_EQ(replayed.lights[l].diffuse, drawn.lights[l].diffuse);
    EXPECT_EQ(replayed.lights[l].ambient, drawn.lights[l].ambient);
  }
}

struct Viewed {
  GltfModel loaded;
  fs::path file;
};

Viewed loadTiny(const fs::path& folder, bool withBox = false) {
  Viewed v;
  v.file = folder / "tiny.glb";
  test::writeTinyModel(v.file, withBox);
  v.loaded = loadGltf(v.file);
  return v;
}

// Describes the frame, writes it to `outputDir`, and loads it back as `facet` would.
Scene replay(const Viewed& v, const Scene& drawn, const fs::path& outputDir,
             GltfOptions options = {}) {
  const GltfReplay description = describeGltfFrame(v.loaded, v.file, drawn, outputDir);
  EXPECT_TRUE(description.problems.empty()) << description.problems.front();
  writeSceneFile(outputDir / "shot.json", description.scene, description.models);
  return loadSceneFile(outputDir / "shot.json", options);
}

TEST(GltfReplay, AnUntouchedModelReplaysAsTheViewerLoadedIt) {
  const fs::path dir = freshFolder("out");
  const Viewed v = loadTiny(dir);
  const Controls controls(v.loaded.scene);
  const GltfReplay description = describeGltfFrame(v.loaded, v.file, controls.drawnScene(), dir);
  EXPECT_TRUE(description.problems.empty());
  EXPECT_FALSE(description.allowRoot);
  ASSERT_EQ(description.models.models.size(), 1u);
  EXPECT_EQ(description.models.models[0].file, "tiny.glb");
  EXPECT_FALSE(description.models.models[0].lights) << "the lights are written as drawn";
  // The headlight the loader added is one of the frame's lights, on the camera.
  ASSERT_EQ(controls.drawnScene().lights.size(), 1u);
  EXPECT_EQ(controls.drawnScene().lights[0].attachment, LightAttachment::Camera);
  expectSameFrame(replay(v, controls.drawnScene(), dir), controls.drawnScene(), 0.0);
}

TEST(GltfReplay, MethodCameraLightAndTheWholeModelMovedReplay) {
  const fs::path dir = freshFolder("out");
  const Viewed v = loadTiny(dir);
  Controls controls(v.loaded.scene);
  controls.apply(Action::MethodGouraud);
  controls.drag(-30.0, 12.0);               // the camera orbits
  controls.apply(Action::CycleMoveTarget);  // the light ...
  controls.drag(40.0, -20.0);               // ... swings round the target
  controls.apply(Action::CycleAttachment);  // camera -> the ball
  controls.apply(Action::CycleMoveTarget);  // the object ...
  controls.drag(25.0, 0.0);                 // ... turns, carrying the light
  controls.pan(6.0, -4.0, 200);             // ... and moves
  controls.apply(Action::ToggleCulling);    // already culled: glTF's single-sided material
  const Scene drawn = controls.drawnScene();
  ASSERT_EQ(drawn.lights[0].attachment, LightAttachment::Node);

  const GltfReplay description = describeGltfFrame(v.loaded, v.file, drawn, dir);
  ASSERT_TRUE(description.problems.empty()) << description.problems.front();
  const SceneModel& model = description.models.models.at(0);
  EXPECT_EQ(model.method, ShadingMethod::Gouraud);
  EXPECT_NE(model.matrix, glm::mat4(1.0f));
  EXPECT_TRUE(model.overrideMaterials.empty());
  EXPECT_EQ(description.models.lightNodes.at(0), "tiny/ball");

  const Scene replayed = replay(v, drawn, dir);
  expectSameFrame(replayed, drawn, 1e-5);
  EXPECT_EQ(replayed.lights[0].attachment, LightAttachment::Node);
  EXPECT_NE(readText(dir / "shot.json").find("\"node\": \"tiny/ball\""), std::string::npos);
}

TEST(GltfReplay, AModelOutsideTheOutputFolderNeedsItsFolderAsAnAllowedRoot) {
  const fs::path models = freshFolder("models");
  const fs::path out = freshFolder("out");
  const Viewed v = loadTiny(models);
  const Controls controls(v.loaded.scene);
  const GltfReplay description = describeGltfFrame(v.loaded, v.file, controls.drawnScene(), out);
  ASSERT_TRUE(description.problems.empty());
  EXPECT_EQ(description.models.models.at(0).file, "../models/tiny.glb");
  ASSERT_TRUE(description.allowRoot);
  EXPECT_EQ(*description.allowRoot, fs::weakly_canonical(models));
  writeSceneFile(out / "shot.json", description.scene, description.models);
  EXPECT_THROW(loadSceneFile(out / "shot.json"), InputError);
  GltfOptions allowed;
  allowed.allowedRoots.push_back(*description.allowRoot);
  expectSameFrame(loadSceneFile(out / "shot.json", allowed), controls.drawnScene(), 0.0);
}

TEST(GltfReplay, WhatAModelsEntryCannotSayIsRefusedNotWrittenWrong) {
  const fs::path dir = freshFolder("out");
  const Viewed v = loadTiny(dir, true);
  const auto problems = [&](const Controls& controls) {
    return describeGltfFrame(v.loaded, v.file, controls.drawnScene(), dir).problems;
  };
  {
    Controls controls(v.loaded.scene);
    controls.apply(Action::CycleMoveTarget);
    controls.apply(Action::CycleMoveTarget);
    controls.drag(30.0, 0.0);  // the ball turns, the box does not
    const auto found = problems(controls);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].find("moved on its own"), std::string::npos) << found[0];
  }
  {
    Controls controls(v.loaded.scene);
    controls.apply(Action::ToggleTwoSided);
    const auto found = problems(controls);
    ASSERT_EQ(found.size(), 2u);  // both objects
    EXPECT_NE(found[0].find("two-sided lighting"), std::string::npos) << found[0];
  }
  {
    Controls controls(v.loaded.scene);  // the headlight rides on the box, by its node's name
    controls.apply(Action::NextObject);
    controls.apply(Action::CycleAttachment);
    const Scene drawn = controls.drawnScene();
    const GltfReplay description = describeGltfFrame(v.loaded, v.file, drawn, dir);
    ASSERT_TRUE(description.problems.empty()) << description.problems.front();
    EXPECT_EQ(description.models.lightNodes.at(0), "tiny/box");
    expectSameFrame(replay(v, drawn, dir), drawn, 1e-5);
  }
  {
    // A glTF material's shininess or translucency (its roughness, its blended alpha) is nothing
    // a scene file's material can say: no scene file, and the note says why.
    Controls controls(v.loaded.scene);
    controls.apply(Action::NextObject);
    controls.apply(Action::ToggleTranslucent);
    auto found = problems(controls);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].find("glTF material"), std::string::npos) << found[0];
    EXPECT_TRUE(controls.drawnScene().objects[1].translucent());
    Controls shinier(v.loaded.scene);
    shinier.apply(Action::ShininessUp);
    found = problems(shinier);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].find("glTF material"), std::string::npos) << found[0];
  }
}

}  // namespace
}  // namespace facet::view
