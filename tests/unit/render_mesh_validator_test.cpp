// SPDX-License-Identifier: MIT
// Per-frame validation (engine/src/render/mesh_validator.hpp), without a
// device: a mesh's vertex data is read once, every other rule of the scene is
// checked every frame, and every error is validateScene's own.
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "facet/errors.hpp"
#include "facet/scene.hpp"
#include "render/mesh_validator.hpp"

namespace facet {
namespace {

std::shared_ptr<Mesh> sphereMesh() {
  Shape shape;
  return std::make_shared<Mesh>(*buildMesh(shape));
}

Scene sceneWith(std::vector<std::shared_ptr<Mesh>> meshes) {
  Scene scene;
  scene.lights.push_back(Light{});
  for (const std::shared_ptr<Mesh>& mesh : meshes) {
    Object object;
    object.mesh = mesh;
    scene.objects.push_back(object);
  }
  return scene;
}

template <typename Check>
std::string errorOf(Check check) {
  try {
    check();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RenderMeshValidator, BadMeshGivesValidateScenesError) {
  std::shared_ptr<Mesh> good = sphereMesh();
  std::shared_ptr<Mesh> bad = sphereMesh();
  bad->normals[7].y = std::numeric_limits<float>::quiet_NaN();
  const Scene scene = sceneWith({good, bad});
  const std::string expected = errorOf([&] { validateScene(scene, "s.json"); });
  ASSERT_NE(expected.find("objects[1].mesh"), std::string::npos) << expected;

  render::MeshValidator validator;
  EXPECT_EQ(errorOf([&] { validator.validate(scene, "s.json"); }), expected);
  // Also once the good mesh is known and stood in for.
  validator.validate(sceneWith({good}), "s.json");
  ASSERT_TRUE(validator.validated(good.get()));
  EXPECT_EQ(errorOf([&] { validator.validate(scene, "s.json"); }), expected);
  EXPECT_FALSE(validator.validated(bad.get()));  // a mesh that failed is never remembered
}

TEST(RenderMeshValidator, EveryMeshRuleStillFails) {
  std::shared_ptr<Mesh> known = sphereMesh();
  render::MeshValidator validator;
  validator.validate(sceneWith({known}), "s.json");
  std::shared_ptr<Mesh> fewNormals = sphereMesh();
  fewNormals->normals.pop_back();
  std::shared_ptr<Mesh> outOfRange = sphereMesh();
  outOfRange->indices[4] = static_cast<std::uint32_t>(outOfRange->positions.size());
  std::shared_ptr<Mesh> partTriangle = sphereMesh();
  partTriangle->indices.pop_back();
  std::shared_ptr<Mesh> huge = sphereMesh();
  huge->positions[0].x = 1e30f;
  for (const std::shared_ptr<Mesh>& bad : {fewNormals, outOfRange, partTriangle, huge}) {
    const Scene scene = sceneWith({known, bad});
    const std::string expected = errorOf([&] { validateScene(scene, "s.json"); });
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(errorOf([&] { validator.validate(scene, "s.json"); }), expected);
  }
}

TEST(RenderMeshValidator, KnownMeshIsNotReadAgain) {
  std::shared_ptr<Mesh> mesh = sphereMesh();
  const Scene scene = sceneWith({mesh, mesh});
  render::MeshValidator validator;
  validator.validate(scene, "s.json");
  EXPECT_EQ(validator.meshChecks(),
            2u);  // both objects' meshes were read in the first frame
  for (int frame = 0; frame < 3; ++frame) validator.validate(scene, "s.json");
  EXPECT_EQ(validator.meshChecks(), 2u);
  // Proof that the data is not read: a change behind the validator's back goes
  // unnoticed (meshes are immutable once drawn; the renderer's GPU copy is not
  // remade either).
  mesh->normals[0].x = std::numeric_limits<float>::infinity();
  EXPECT_NO_THROW(validator.validate(scene, "s.json"));
  EXPECT_NE(errorOf([&] { validateScene(scene, "s.json"); }), "");
  // A new mesh beside the known one is read, once.
  std::shared_ptr<Mesh> other = sphereMesh();
  const Scene both = sceneWith({mesh, other});
  validator.validate(both, "s.json");
  validator.validate(both, "s.json");
  EXPECT_EQ(validator.meshChecks(), 3u);
}

TEST(RenderMeshValidator, OtherRulesAreCheckedEveryFrame) {
  std::shared_ptr<Mesh> mesh = sphereMesh();
  Scene scene = sceneWith({mesh});
  render::MeshValidator validator;
  validator.validate(scene, "s.json");
  scene.objects[0].material.diffuse.r = 2.0f;
  const std::string expected = errorOf([&] { validateScene(scene, "s.json"); });
  ASSERT_NE(expected.find("objects[0].material.diffuse"), std::string::npos) << expected;
  EXPECT_EQ(errorOf([&] { validator.validate(scene, "s.json"); }), expected);
  scene.objects[0].material.diffuse.r = 1.0f;
  scene.objects[0].mesh = nullptr;
  EXPECT_EQ(errorOf([&] { validator.validate(scene, "s.json"); }),
            errorOf([&] { validateScene(scene, "s.json"); }));
}

TEST(RenderMeshValidator, FreedMeshesAreForgotten) {
  render::MeshValidator validator;
  std::shared_ptr<Mesh> mesh = sphereMesh();
  const Mesh* address = mesh.get();
  validator.validate(sceneWith({mesh}), "s.json");
  EXPECT_TRUE(validator.validated(address));
  mesh.reset();
  EXPECT_FALSE(validator.validated(address));  // a new mesh at this address is read again
  validator.sweep();
  EXPECT_FALSE(validator.validated(address));
}

}  // namespace
}  // namespace facet
