// The viewer's controls and script parser, without a window: what each action does to the scene.
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "controls.hpp"
#include "facet/errors.hpp"
#include "facet/scene_loader.hpp"
#include "script.hpp"

namespace facet::view {
namespace {

glm::dvec3 eyePosition(const Scene& scene, std::size_t light) {
  return glm::dvec3(toEyeSpace(scene, scene.lights.at(light)).position);
}

double distance(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::length(a - b);
}

TEST(Controls, ChangingTheAttachmentLeavesTheLightWhereItIs) {
  Controls controls(defaultScene());
  const glm::dvec3 start = eyePosition(controls.drawnScene(), 0);
  const LightAttachment expected[] = {LightAttachment::Camera, LightAttachment::Node,
                                      LightAttachment::World};
  for (LightAttachment attachment : expected) {
    controls.apply(Action::CycleAttachment);
    const Scene scene = controls.drawnScene();
    EXPECT_EQ(scene.lights[0].attachment, attachment);
    EXPECT_LT(distance(eyePosition(scene, 0), start), 1e-4);
    const EyeSpaceLight eye = toEyeSpace(scene, scene.lights[0]);
    const EyeSpaceLight first = toEyeSpace(defaultScene(), defaultScene().lights[0]);
    EXPECT_LT(glm::length(eye.spotDirection - first.spotDirection), 1e-5);
  }
  EXPECT_EQ(controls.drawnScene().lights[0].node, -1);
}

TEST(Controls, NodeAttachmentIsTheSelectedObject) {
  Controls controls(defaultScene());
  controls.apply(Action::NextObject);  // from the first sphere to the teapot
  EXPECT_EQ(controls.selectedObject(), 2);
  controls.apply(Action::CycleAttachment);
  controls.apply(Action::CycleAttachment);
  EXPECT_EQ(controls.drawnScene().lights[0].node, 2);
}

TEST(Controls, CameraOrbitKeepsItsDistanceAndStopsShortOfThePole) {
  Controls controls(defaultScene());
  const Camera before = controls.drawnScene().camera;
  const float radius = glm::length(before.position - before.target);
  controls.drag(100.0, 30.0);
  Camera after = controls.drawnScene().camera;
  EXPECT_NEAR(glm::length(after.position - after.target), radius, 1e-4);
  EXPECT_NE(after.position, before.position);
  EXPECT_EQ(after.target, before.target);
  for (int i = 0; i < 50; ++i) controls.drag(0.0, 100.0);  // far past the top
  after = controls.drawnScene().camera;
  const float cosine = glm::dot(glm::normalize(after.position - after.target), after.up);
  EXPECT_LT(std::abs(cosine), 0.999f);
  EXPECT_NO_THROW(validateScene(controls.drawnScene(), "<controls>"));
}

TEST(Controls, LightSwingKeepsItsDistanceFromTheTarget) {
  Controls controls(defaultScene());
  controls.apply(Action::CycleMoveTarget);
  EXPECT_EQ(controls.moveTarget(), MoveTarget::Light);
  const Scene before = controls.drawnScene();
  controls.drag(-70.0, 25.0);
  const Scene after = controls.drawnScene();
  const glm::dvec3 target(before.camera.target);
  const glm::dvec3 p0(before.lights[0].position), p1(after.lights[0].position);
  EXPECT_NEAR(distance(p1, target), distance(p0, target), 1e-4);
  EXPECT_GT(distance(p0, p1), 0.5);
  EXPECT_EQ(after.camera.position, before.camera.position);
  EXPECT_EQ(after.lights[1].position, before.lights[1].position);
}

TEST(Controls, ObjectTurnsAboutItsOriginAndMovesInTheViewPlane) {
  Controls controls(defaultScene());
  controls.apply(Action::CycleMoveTarget);
  controls.apply(Action::CycleMoveTarget);
  EXPECT_EQ(controls.moveTarget(), MoveTarget::Object);
  const glm::mat4 before = controls.drawnScene().objects[1].model;
  controls.drag(90.0, 0.0);
  glm::mat4 after = controls.drawnScene().objects[1].model;
  EXPECT_LT(glm::length(glm::vec3(after[3]) - glm::vec3(before[3])), 1e-5f);
  EXPECT_NE(after, before);
  controls.pan(50.0, 0.0, 100);
  after = controls.drawnScene().objects[1].model;
  const glm::vec3 moved = glm::vec3(after[3]) - glm::vec3(before[3]);
  EXPECT_GT(moved.x, 0.1f);  // the camera looks down -Z with +Y up: screen right is +X
  EXPECT_NEAR(moved.y, 0.0f, 1e-4f);
  EXPECT_EQ(controls.drawnScene().objects[0].model, defaultScene().objects[0].model);
}

TEST(Controls, SwitchesApplyToTheDrawnSceneAndResetUndoesThem) {
  Controls controls(defaultScene());
  controls.apply(Action::MethodGouraud);
  controls.apply(Action::ToggleCulling);
  controls.apply(Action::ToggleTwoSided);
  controls.apply(Action::ToggleTranslucent);
  controls.apply(Action::ShininessDown);
  Scene scene = controls.drawnScene();
  for (const Object& object : scene.objects) {
    EXPECT_EQ(object.method, ShadingMethod::Gouraud);
    EXPECT_EQ(object.cull, CullMode::Back);
    EXPECT_TRUE(object.twoSided);
  }
  EXPECT_EQ(scene.objects[1].material.diffuse.a, 0.5f);
  EXPECT_EQ(scene.objects[3].material.diffuse.a, 1.0f);
  EXPECT_EQ(scene.objects[1].material.shininess, 40.0f);
  EXPECT_NO_THROW(validateScene(scene, "<controls>"));
  controls.apply(Action::ToggleCulling);
  EXPECT_EQ(controls.drawnScene().objects[1].cull, defaultScene().objects[1].cull);
  controls.apply(Action::Reset);
  scene = controls.drawnScene();
  const Scene initial = defaultScene();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    EXPECT_EQ(scene.objects[i].method, initial.objects[i].method);
    EXPECT_EQ(scene.objects[i].twoSided, initial.objects[i].twoSided);
    EXPECT_EQ(scene.objects[i].material.shininess, initial.objects[i].material.shininess);
  }
}

TEST(Controls, TessellationDoublesAndHalvesWithinTheShapesLimits) {
  Controls controls(defaultScene());
  const std::uint64_t base = controls.triangleCount();
  controls.apply(Action::TessellationUp);
  EXPECT_EQ(controls.tessellationLevel(), 1);
  EXPECT_EQ(controls.drawnScene().objects[1].shape.segments, 64);
  EXPECT_GT(controls.triangleCount(), 3 * base);
  // Identical shapes still share one mesh.
  EXPECT_EQ(controls.drawnScene().objects[1].mesh, controls.drawnScene().objects[3].mesh);
  for (int i = 0; i < 10; ++i) controls.apply(Action::TessellationDown);
  EXPECT_EQ(controls.tessellationLevel(), Controls::kMinTessellation);
  EXPECT_EQ(controls.drawnScene().objects[1].shape.segments, 3);   // 32 / 16 = 2, clamped
  EXPECT_EQ(controls.drawnScene().objects[0].shape.divisions, 1);  // the floor cannot go lower

  Shape sphere;
  sphere.segments = 3000;
  sphere.rings = 1500;
  EXPECT_EQ(tessellated(sphere, 4).segments, 4096);
  EXPECT_EQ(tessellated(sphere, 4).rings, 2048);
  Shape cube;
  cube.kind = ShapeKind::Cube;
  EXPECT_EQ(tessellated(cube, 3).size, cube.size);
}

TEST(Controls, ASceneWithoutLightsOrObjectsTakesEveryAction) {
  Controls controls(Scene{});
  for (int a = 0; a <= static_cast<int>(Action::Reset); ++a) {
    controls.apply(static_cast<Action>(a));
    controls.drag(10.0, 10.0);
    controls.pan(10.0, 10.0, 0);
    controls.scroll(2.0);
  }
  EXPECT_NO_THROW(validateScene(controls.drawnScene(), "<controls>"));
  EXPECT_FALSE(controls.status().empty());
}

bool anyKey(const std::string& name) {
  return name == "f" || name == "tab";
}

TEST(Script, EveryEventParses) {
  const auto events = parseScript(
      "# a comment\n\nkey f\nkey tab  # trailing comment\ndrag 10 -2.5\npan -3 4\nscroll -1.5\n"
      "wait 3\nresize 320 200\nminimise\nminimize\nrestore\nscreenshot a-1.png\n",
      "s.txt", anyKey);
  ASSERT_EQ(events.size(), 11u);
  EXPECT_EQ(events[0].kind, ScriptEvent::Kind::Key);
  EXPECT_EQ(events[1].name, "tab");
  EXPECT_EQ(events[2].kind, ScriptEvent::Kind::Drag);
  EXPECT_EQ(events[2].y, -2.5);
  EXPECT_EQ(events[3].kind, ScriptEvent::Kind::Pan);
  EXPECT_EQ(events[4].x, -1.5);
  EXPECT_EQ(events[5].x, 3.0);
  EXPECT_EQ(events[6].kind, ScriptEvent::Kind::Resize);
  EXPECT_EQ(events[6].y, 200.0);
  EXPECT_EQ(events[8].kind, ScriptEvent::Kind::Minimise);
  EXPECT_EQ(events[9].kind, ScriptEvent::Kind::Restore);
  EXPECT_EQ(events[10].name, "a-1.png");
  EXPECT_EQ(events[10].line, 13);
}

void expectError(const std::string& text, const std::string& field, const std::string& why) {
  try {
    (void)parseScript(text, "s.txt", anyKey);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "s.txt");
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
}

TEST(Script, BadLinesAreNamedWithTheirNumber) {
  expectError("wait 1\nkey f13\n", "line 2", "no key is named \"f13\"");
  expectError("jump\n", "line 1", "unknown command \"jump\"");
  expectError("wait 0\n", "line 1", "not an integer in [1, 100000]");
  expectError("wait 1.5\n", "line 1", "not an integer");
  expectError("drag 1\n", "line 1", "expected drag DX DY");
  expectError("drag 1 nan\n", "line 1", "not a number");
  expectError("drag 1 1e300\n", "line 1", "not a number");
  expectError("resize 0 10\n", "line 1", "not an integer in [1, 16384]");
  expectError("resize 100 20000\n", "line 1", "not an integer in [1, 16384]");
  expectError("screenshot ../x\n", "line 1", "a screenshot name is");
  expectError("screenshot .hidden\n", "line 1", "a screenshot name is");
  expectError("screenshot a b\n", "line 1", "expected screenshot NAME");
  expectError("minimise now\n", "line 1", "expected minimise");
}

TEST(Script, MissingFileIsNamed) {
  try {
    (void)loadScript("/nonexistent/script.txt", anyKey);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/script.txt");
  }
}

}  // namespace
}  // namespace facet::view
