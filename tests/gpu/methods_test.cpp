// SHADING_MODEL.md, "The three methods": flat, Gouraud and Phong, each against the CPU reference,
// and the properties that tell them apart.
#include <algorithm>
#include <map>
#include <optional>

#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

class ThreeMethods : public GpuTestWithParam<ShadingMethod> {};

TEST_P(ThreeMethods, LectureSphereMatchesReference) {
  const Image image = renderAndCompare(lectureSphereScene(24), 128, 128, GetParam());
  // Lit: the centre is brighter than the ambient floor (0.1 -> 26/255).
  EXPECT_GT(pixel(image, 64, 64).r, 60);
}

TEST_P(ThreeMethods, CoarseTeapotMatchesReference) {
  Scene scene;
  scene.camera.position = {0.0f, 3.5f, 7.0f};
  scene.camera.target = {0.0f, 1.2f, 0.0f};
  scene.lights.push_back(pointLight({4.0f, 6.0f, 5.0f}));
  Material material = lectureMaterial();
  material.shininess = 30.0f;
  scene.objects.push_back(teapotObject(4, material));
  renderAndCompare(scene, 160, 120, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Methods, ThreeMethods, ::testing::ValuesIn(kAllMethods), methodName);

// Flat: "every pixel of a triangle gets the same colour".
TEST_F(GpuTest, FlatEveryTriangleIsOneColour) {
  const Scene scene = lectureSphereScene(16);
  const Image image = render(scene, 128, 128, ShadingMethod::Flat);
  const auto reference = oracle::renderReference(scene, 128, 128, ShadingMethod::Flat);
  std::map<std::int64_t, std::array<int, 4>> colourOf;
  long checked = 0;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * 128 + x;
      const std::int64_t id = reference.triangleId[i];
      if (id < 0 || reference.nearEdge[i]) continue;
      const Rgba8 p = pixel(image, x, y);
      const std::array<int, 4> colour = {p.r, p.g, p.b, p.a};
      auto [it, inserted] = colourOf.emplace(id, colour);
      if (!inserted) {
        EXPECT_EQ(it->second, colour) << "triangle " << id << " at " << x << "," << y;
      }
      ++checked;
    }
  }
  EXPECT_GT(colourOf.size(), 40u);
  EXPECT_GT(checked, 2000);
}

// Flat: N is the geometric normal from the eye-space vertices, P the centroid -- not the vertex
// normals: a mesh with deliberately wrong vertex normals shades the same.
TEST_F(GpuTest, FlatIgnoresVertexNormals) {
  Scene scene = lectureSphereScene(16);
  Mesh bent = *scene.objects[0].mesh;
  for (auto& n : bent.normals) n = glm::normalize(n + glm::vec3(0.7f, 0.0f, 0.0f));
  const Image reference = render(scene, 96, 96, ShadingMethod::Flat);
  scene.objects[0].mesh = std::make_shared<const Mesh>(bent);
  const Image withBentNormals = renderAndCompare(scene, 96, 96, ShadingMethod::Flat);
  EXPECT_EQ(reference.bytes, withBentNormals.bytes);
}

// The alternative flat path (a geometry stage) gives the same image as the default (vertex
// pulling); docs/BENCHMARKS.md compares their speed.
TEST_F(GpuTest, FlatGeometryStageMatchesVertexPulling) {
  const Scene scene = lectureSphereScene(16);
  RenderSettings settings;
  settings.width = settings.height = 96;
  settings.method = ShadingMethod::Flat;
  std::vector<Image> images;
  for (FlatStrategy strategy : {FlatStrategy::VertexPulling, FlatStrategy::GeometryStage}) {
    RendererOptions options;
    options.validation = true;
    options.flatStrategy = strategy;
    std::vector<std::string> messages;
    options.onValidationMessage = [&](const std::string& m) { messages.push_back(m); };
    std::optional<Renderer> created;
    try {
      created.emplace(options);
    } catch (const DeviceError& error) {
      GTEST_SKIP() << error.what();
    }
    EXPECT_EQ(created->flatStrategy(), strategy);
    images.push_back(created->render(scene, settings));
    EXPECT_TRUE(matchesReference(images.back(),
                                 oracle::renderReference(scene, 96, 96, ShadingMethod::Flat)));
    EXPECT_TRUE(messages.empty()) << messages.front();
  }
  EXPECT_EQ(images[0].bytes, images[1].bytes);
}

// The lecture: Gouraud "may show edges" and misses highlights that fall inside a triangle of a
// coarse, shiny surface; Phong shows them.
TEST_F(GpuTest, GouraudMissesHighlightThatPhongShows) {
  Scene scene;
  scene.camera.position = {0.0f, 0.0f, 3.0f};
  // Light placed so the highlight's peak lies inside a triangle, away from its vertices.
  scene.lights.push_back(pointLight({0.35f, 0.25f, 5.0f}, LightAttachment::Camera));
  scene.objects.push_back(sphereObject(10, 5));
  const Image phong = renderAndCompare(scene, 128, 128, ShadingMethod::Phong);
  const Image gouraud = renderAndCompare(scene, 128, 128, ShadingMethod::Gouraud);
  auto peak = [](const Image& image) {
    int best = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) best = std::max(best, pixel(image, x, y).b);
    return best;
  };
  // Blue is 0.2 * diffuse at most, so a blue near 255 can only be the specular highlight.
  EXPECT_GE(peak(phong), 250);
  EXPECT_LE(peak(gouraud), 180);
}

// Per-object methods: three spheres, one per method, in one frame.
TEST_F(GpuTest, MethodChosenPerObject) {
  Scene scene;
  scene.camera.position = {0.0f, 0.0f, 6.0f};
  scene.lights.push_back(pointLight({2.0f, 3.0f, 4.0f}));
  for (int i = 0; i < 3; ++i) {
    Object sphere = sphereObject(
        14, 7, lectureMaterial(),
        glm::translate(glm::mat4(1.0f), glm::vec3(2.2f * static_cast<float>(i - 1), 0, 0)));
    sphere.method = kAllMethods[i];
    scene.objects.push_back(sphere);
  }
  renderAndCompare(scene, 192, 96);
  EXPECT_GE(renderer().cachedPipelineCount(), 3);
}

}  // namespace
}  // namespace facet::test
