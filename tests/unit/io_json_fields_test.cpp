// SPDX-License-Identifier: MIT
// The field readers that scene files and job files share (engine/src/io/json_fields.hpp): the
// parts of each error, a camera read from members written in several places, and lights that
// attach to an existing scene's objects.
#include <string>

#include <gtest/gtest.h>

#include "facet/errors.hpp"
#include "io/json_fields.hpp"

namespace facet::io {
namespace {

struct Caught {
  std::string field, value, why;
};

template <class F>
Caught caught(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return {e.field(), e.value(), e.why()};
  }
  return {"(no error)", "", ""};
}

TEST(IoJsonFields, ErrorsCarryTheFieldTheValueAsWrittenAndWhy) {
  const JsonFields fields("f.json");
  const Json five = Json::parse("5.0");
  const Caught notInteger = caught([&] { fields.integerIn(five, "a.b", 1, 4); });
  EXPECT_EQ(notInteger.field, "a.b");
  EXPECT_EQ(notInteger.value, "5.0");
  EXPECT_EQ(notInteger.why, "expected an integer");
  const Json big = Json::parse("9");
  EXPECT_EQ(caught([&] { fields.integerIn(big, "n", 1, 4); }).why, "must be in [1, 4]");
  EXPECT_EQ(caught([&] { fields.integer(Json::parse("4294967296"), "n"); }).why, "out of range");
  EXPECT_EQ(fields.integerIn(Json::parse("4"), "n", 1, 4), 4);
  EXPECT_EQ(caught([&] { fields.color(Json::parse("[1, 2, 0]"), "c"); }).why,
            "every component must be in [0, 1] (colours are not clamped)");
  EXPECT_EQ(caught([&] { fields.method(Json::parse("\"phong2\""), "m"); }).why,
            "expected one of: flat, gouraud, phong");
  EXPECT_EQ(caught([&] { fields.floatNumber(Json::parse("1e39"), "x"); }).why,
            "out of range for a 32-bit float");
}

TEST(IoJsonFields, ACameraFromMembersKeepsTheStartAndNamesEachFieldWhereWritten) {
  const JsonFields fields("jobs.json");
  const Json defaults = Json::parse(R"({"fov_y": 30, "far": 0.05})");
  const Json job = Json::parse(R"({"near": 0.5})");
  Members members = membersOf(defaults, "defaults.camera");
  Camera start;
  start.position = {0, 0, 9};
  Camera c = readCamera(fields, membersOf(Json::parse(R"({"fov_y": 30})"), "x"), "x", start);
  EXPECT_EQ(c.position, glm::vec3(0, 0, 9));
  EXPECT_FLOAT_EQ(c.fovYDegrees, 30.0f);
  for (auto& [key, member] : membersOf(job, "jobs[2].camera")) members[key] = member;
  const Caught far = caught([&] { readCamera(fields, members, "jobs[2].camera", start); });
  EXPECT_EQ(far.field, "defaults.camera.far");  // far < near: far was written in the defaults
  // A rule on a field no layer gave names it as a field of the camera.
  Camera bad = start;
  bad.target = bad.position;
  const Caught target =
      caught([&] { readCamera(fields, membersOf(job, "jobs[2].camera"), "jobs[2].camera", bad); });
  EXPECT_EQ(target.field, "jobs[2].camera.target");
}

TEST(IoJsonFields, LightsAttachToTheScenesObjectsByNameAndRefuseAnAmbiguousName) {
  Scene scene;
  scene.objects.resize(3);
  scene.objects[0].name = "pot";
  scene.objects[1].name = "twin";
  scene.objects[2].name = "twin";
  const std::vector<Light> lights = readLights(
      "jobs.json", Json::parse(R"([{"position": [0, 1, 0], "attach": {"node": "pot"}}])"),
      "jobs[0].lights", scene);
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_EQ(lights[0].attachment, LightAttachment::Node);
  EXPECT_EQ(lights[0].node, 0);
  const Caught twin = caught([&] {
    readLights("jobs.json", Json::parse(R"([{"attach": {"node": "twin"}}])"), "jobs[0].lights",
               scene);
  });
  EXPECT_EQ(twin.field, "jobs[0].lights[0].attach.node");
  EXPECT_EQ(twin.why, "more than one object has this name; attach by index instead");
  EXPECT_EQ(scene.lights.size(), 0u);  // the scene itself is not changed
}

}  // namespace
}  // namespace facet::io
