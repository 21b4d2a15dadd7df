// SPDX-License-Identifier: MIT
// `--method auto` on meshes, without a device: a mesh has no truer surface than itself, so the
// truth is Phong on that mesh, and the estimate (engine/src/auto/error_estimate.cpp) scores flat
// and Gouraud against it on the mesh's own triangles, with glTF materials shaded by their own
// rule (docs/SHADING_MODEL.md, "Textured surfaces"). The estimate is checked here against the
// oracle's CPU reference of the same images; tests/gpu/auto_mesh_test.cpp checks the choice on
// the device.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "auto/auto_candidates.hpp"
#include "auto/auto_features.hpp"
#include "facet/auto_method.hpp"
#include "facet/gltf.hpp"
#include "facet/mesh.hpp"
#include "facet/scene.hpp"
#include "facet/texture.hpp"
#include "facet_oracle/reference_renderer.hpp"

namespace {

// A shape tessellated once and given as a plain mesh (ShapeKind::Mesh): only the method is chosen.
facet::Scene meshScene(const facet::Shape& shape, const facet::Material& material) {
  facet::Scene scene;
  scene.camera.position = {0.0f, 0.8f, 3.2f};
  facet::Light light;
  light.position = {2.0f, 2.5f, 2.0f, 1.0f};
  scene.lights.push_back(light);
  facet::Object object;
  object.name = std::string(facet::toString(shape.kind)) + " mesh";
  object.mesh = facet::buildMesh(shape);
  object.shape.kind = facet::ShapeKind::Mesh;
  object.material = material;
  scene.objects.push_back(object);
  return scene;
}

facet::Shape torus(int minor) {
  facet::Shape shape;
  shape.kind = facet::ShapeKind::Torus;
  shape.majorRadius = 1.0f;
  shape.minorRadius = 0.4f;
  shape.minorSegments = minor;
  shape.majorSegments = 2 * minor;
  return shape;
}

facet::Material shiny(float shininess) {
  facet::Material m;
  m.ambient = {0.1f, 0.1f, 0.1f, 1.0f};
  m.diffuse = {0.7f, 0.35f, 0.2f, 1.0f};
  m.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  m.shininess = shininess;
  return m;
}

// A glTF metallic-roughness material without textures, with the lecture fields the loader gives
// it (the factors' values), so that only its surface rule tells it apart.
facet::Material gltfMaterial(glm::vec3 base, float metallic, float roughness) {
  auto surface = std::make_shared<facet::SurfaceMaterial>();
  surface->baseColorFactor = glm::vec4(base, 1.0f);
  surface->metallicFactor = metallic;
  surface->roughnessFactor = roughness;
  facet::Material m;
  m.surface = surface;
  m.diffuse = m.ambient = glm::vec4(base * (1.0f - metallic), 1.0f);
  m.specular = glm::vec4(glm::mix(glm::vec3(0.04f), base, metallic), 1.0f);
  m.shininess = facet::shininessFromRoughness(roughness);
  return m;
}

// The oracle's p99, over the object's pixels 2 or more pixels from its outline, of the largest
// per-channel 8-bit difference between `method` and Phong on the same mesh (CPU reference).
double referenceP99(const facet::Scene& scene, facet::ShadingMethod method, int size) {
  const auto truth = facet::oracle::renderReference(scene, size, size, facet::ShadingMethod::Phong);
  const auto image = facet::oracle::renderReference(scene, size, size, method);
  std::vector<double> errors;
  for (int y = 2; y + 2 < size; ++y) {
    for (int x = 2; x + 2 < size; ++x) {
      const std::size_t p = truth.index(x, y);
      if (truth.objectId[p] != 0 || truth.nearDepthTie[p]) continue;
      bool inside = true;
      for (int dy = -2; dy <= 2 && inside; ++dy)
        for (int dx = -2; dx <= 2 && inside; ++dx)
          inside = truth.objectId[truth.index(x + dx, y + dy)] == 0;
      if (!inside) continue;
      int worst = 0;
      for (int c = 0; c < 3; ++c)
        worst =
            std::max(worst, std::abs(int(image.rgba8[4 * p + c]) - int(truth.rgba8[4 * p + c])));
      errors.push_back(worst);
    }
  }
  if (errors.empty()) return 0.0;
  std::sort(errors.begin(), errors.end());
  return errors[static_cast<std::size_t>(std::ceil(0.99 * double(errors.size())) - 1.0)];
}

facet::AutoFeatures estimate(const facet::Scene& scene, int size) {
  return facet::measureFeatures(scene, scene.objects[0], *scene.objects[0].mesh, size, size);
}

struct Case {
  std::string name;
  facet::Scene scene;
};

std::vector<Case> cases() {
  return {
      {"torus 12, lecture material", meshScene(torus(12), shiny(40.0f))},
      {"torus 24, lecture material", meshScene(torus(24), shiny(120.0f))},
      {"torus 16, glTF dielectric",
       meshScene(torus(16), gltfMaterial({0.8f, 0.3f, 0.1f}, 0.0f, 0.35f))},
      {"torus 24, glTF metal", meshScene(torus(24), gltfMaterial({0.9f, 0.7f, 0.3f}, 1.0f, 0.5f))}};
}

}  // namespace

// Phong on a mesh is its own truth: its estimate is 0, and flat's is the largest.
TEST(AutoMesh, PhongIsTheTruthOfAMesh) {
  for (const Case& c : cases()) {
    const facet::AutoFeatures f = estimate(c.scene, 128);
    EXPECT_EQ(f.estimatedP99[2], 0.0) << c.name;
    EXPECT_GT(f.estimatedP99[0], f.estimatedP99[2]) << c.name;
    EXPECT_GT(f.estimatedInterior, 1000) << c.name;
  }
}

// The estimate of flat's and Gouraud's p99 against Phong on the mesh follows the oracle's CPU
// reference of the same three images (an independent rasterizer and shading code) to within 2
// units or a quarter, whichever is larger, for lecture and glTF materials alike.
TEST(AutoMesh, TheEstimateFollowsTheReferenceOnTheMeshItself) {
  for (const Case& c : cases()) {
    for (int size : {96, 192}) {
      const facet::AutoFeatures f = estimate(c.scene, size);
      for (facet::ShadingMethod method :
           {facet::ShadingMethod::Flat, facet::ShadingMethod::Gouraud}) {
        const double reference = referenceP99(c.scene, method, size);
        const double estimated = f.estimatedP99[static_cast<std::size_t>(method)];
        EXPECT_NEAR(estimated, reference, std::max(2.0, 0.25 * reference))
            << c.name << " at " << size << ", " << facet::toString(method);
      }
    }
  }
}

// A glTF material is estimated by its own rule: the same mesh with the same lecture fields but
// no SurfaceMaterial has a different Gouraud estimate (the glTF rule normalises the specular
// lobe by (beta + 2) / 8 and reflects ambient light by it).
TEST(AutoMesh, AGltfMaterialIsEstimatedByItsOwnRule) {
  facet::Scene gltf = meshScene(torus(16), gltfMaterial({0.8f, 0.3f, 0.1f}, 0.0f, 0.35f));
  facet::Scene lecture = gltf;
  lecture.objects[0].material.surface.reset();
  EXPECT_NE(estimate(gltf, 128).estimatedP99[1], estimate(lecture, 128).estimatedP99[1]);
}

// The choice on a mesh: its own mesh, one method, printed as for shapes; a looser tolerance
// never takes a costlier method, and Phong, the truth, meets any tolerance.
TEST(AutoMesh, TheChoiceKeepsTheMeshAndLoosensWithTheTolerance) {
  for (const Case& c : cases()) {
    double lastMs = 1e300;
    for (double e : {2.0, 4.0, 8.0, 16.0, 64.0}) {
      const auto choices = facet::chooseAutomatically(c.scene, 192, 192, e);
      ASSERT_EQ(choices.size(), 1u);
      const facet::AutoChoice& choice = choices[0];
      EXPECT_EQ(choice.mesh, c.scene.objects[0].mesh) << c.name;
      EXPECT_TRUE(choice.meetsTolerance) << c.name << " E " << e;
      EXPECT_LE(choice.predictedError, e) << c.name;
      EXPECT_LE(choice.predictedMs, lastMs) << c.name << " E " << e;
      lastMs = choice.predictedMs;
      const std::string line = facet::describeChoice(c.scene, choice, e);
      EXPECT_NE(line.find("its own mesh"), std::string::npos) << line;
    }
  }
  // A coarse, shiny mesh at a tight tolerance needs Phong.
  const facet::Scene coarse = meshScene(torus(12), shiny(120.0f));
  EXPECT_EQ(facet::chooseAutomatically(coarse, 256, 256, 2.0)[0].method,
            facet::ShadingMethod::Phong);
}
