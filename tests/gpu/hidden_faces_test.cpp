// The automatic culling of hidden back faces (RenderSettings::cullHiddenFaces): where it applies
// the image is byte-identical to the unculled one; where a back face could show, it does not
// apply.
#include <filesystem>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/gltf.hpp"
#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

namespace fs = std::filesystem;

class HiddenFaces : public GpuTestWithParam<ShadingMethod> {
 protected:
  // Renders with and without the automatic culling; returns how many objects it culled.
  int renderBoth(const Scene& scene, Image& culled, Image& unculled, int size = 160) {
    RenderSettings settings;
    settings.width = settings.height = size;
    settings.method = GetParam();
    settings.cullHiddenFaces = true;
    culled = renderer().render(scene, settings);
    const int count = renderer().lastFrameStats().hiddenFacesCulled;
    settings.cullHiddenFaces = false;
    unculled = renderer().render(scene, settings);
    EXPECT_EQ(renderer().lastFrameStats().hiddenFacesCulled, 0);
    return count;
  }

  void expectIdentical(const Scene& scene, int expectedCulled) {
    Image culled, unculled;
    EXPECT_EQ(renderBoth(scene, culled, unculled), expectedCulled);
    ASSERT_EQ(culled.bytes.size(), unculled.bytes.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < culled.bytes.size(); ++i)
      differing += culled.bytes[i] != unculled.bytes[i] ? 1 : 0;
    EXPECT_EQ(differing, 0u) << "bytes that differ between the culled and the unculled image";
    std::size_t covered = 0;
    for (std::size_t i = 0; i < unculled.bytes.size(); i += 4)
      covered += (unculled.bytes[i] | unculled.bytes[i + 1] | unculled.bytes[i + 2]) != 0 ? 1 : 0;
    EXPECT_GT(covered, 500u) << "the object must be in view";
  }
};

Scene sceneWith(Object object, glm::vec3 camera = {0.0f, 0.4f, 3.0f}) {
  Scene scene;
  scene.camera.position = camera;
  scene.lights.push_back(pointLight({2.0f, 2.0f, 1.0f}, LightAttachment::Camera));
  object.cull = CullMode::None;
  scene.objects.push_back(std::move(object));
  return scene;
}

TEST_P(HiddenFaces, TheLectureSphereIsCulledAndUnchanged) {
  expectIdentical(lectureSphereScene(64), 1);
  expectIdentical(sceneWith(sphereObject(12, 6)), 1);  // coarse: long silhouette edges
}

TEST_P(HiddenFaces, TheTorusIsCulledAndUnchanged) {
  const glm::mat4 tilt = glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(1.0f, 0.0f, 0.0f));
  expectIdentical(sceneWith(torusObject(0.8f, 0.3f, 32, 16, lectureMaterial(), tilt)), 1);
}

TEST_P(HiddenFaces, TheTeapotIsUnchanged) {
  // The tessellated patch set is not closed (the lid sits in the body's rim), so it is drawn as
  // it always was; the image must be the same either way.
  const Object teapot =
      teapotObject(6, lectureMaterial(), glm::scale(glm::mat4(1.0f), glm::vec3(0.5f)));
  expectIdentical(sceneWith(teapot, {0.0f, 1.5f, 3.0f}), isClosedOutward(*teapot.mesh) ? 1 : 0);
}

TEST_P(HiddenFaces, AGltfBoxIsCulledAndUnchanged) {
  const fs::path box = fs::path(FACET_SOURCE_DIR) / "tests/data/gltf/tinygltf-cases/box01.glb";
  Scene scene = loadGltf(box).scene;
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_TRUE(isClosedOutward(*scene.objects[0].mesh));
  scene.objects[0].cull = CullMode::None;
  expectIdentical(scene, 1);
}

TEST_P(HiddenFaces, AClosedMeshWoundInsideOutIsNotCulled) {
  // Closed, but its front faces point inwards: from outside, the back faces are what shows.
  // (Mirroring model matrices are refused by the scene rules, so a mesh is the way to get one.)
  Mesh inverted = makeUvSphere(32, 16);
  for (std::size_t t = 0; t < inverted.indices.size(); t += 3)
    std::swap(inverted.indices[t + 1], inverted.indices[t + 2]);
  EXPECT_FALSE(isClosedOutward(inverted));
  Object object = meshObject(std::move(inverted), lectureMaterial());
  object.twoSided = true;
  expectIdentical(sceneWith(std::move(object)), 0);
}

TEST_P(HiddenFaces, AnOpenMeshIsNotCulled) {
  // A hemisphere: its inside is visible from above, through the opening.
  Mesh half = makeUvSphere(32, 16);
  half.indices.resize(half.indices.size() / 2);
  Object bowl = meshObject(std::move(half), lectureMaterial(),
                           glm::rotate(glm::mat4(1.0f), 3.1f, glm::vec3(1.0f, 0.0f, 0.0f)));
  bowl.twoSided = true;
  expectIdentical(sceneWith(std::move(bowl), {0.0f, 2.5f, 1.5f}), 0);
}

TEST_P(HiddenFaces, ACameraInsideOrTooCloseIsNotCulled) {
  Image culled, unculled;
  // Inside the sphere: only its back faces can be seen.
  Object inside =
      sphereObject(32, 16, lectureMaterial(), glm::scale(glm::mat4(1.0f), glm::vec3(4.0f)));
  EXPECT_EQ(renderBoth(sceneWith(inside), culled, unculled), 0);
  // Outside, but the near plane cuts the sphere open.
  Scene near = sceneWith(sphereObject(32, 16), {0.0f, 0.0f, 1.05f});
  near.camera.nearPlane = 0.1f;
  EXPECT_EQ(renderBoth(near, culled, unculled), 0);
}

TEST_P(HiddenFaces, TranslucentAndExplicitlyCulledObjectsAreLeftAlone) {
  Image culled, unculled;
  Object glass = sphereObject(32, 16);
  glass.material.diffuse.a = 0.5f;
  EXPECT_EQ(renderBoth(sceneWith(glass), culled, unculled), 0);
  Scene front = sceneWith(sphereObject(32, 16));
  front.objects[0].cull = CullMode::Front;  // the user asked for the inside
  EXPECT_EQ(renderBoth(front, culled, unculled), 0);
  EXPECT_EQ(culled.bytes, unculled.bytes);
}

INSTANTIATE_TEST_SUITE_P(Methods, HiddenFaces, ::testing::ValuesIn(kAllMethods), methodName);

}  // namespace
}  // namespace facet::test
