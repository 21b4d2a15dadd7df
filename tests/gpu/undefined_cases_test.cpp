// SHADING_MODEL.md, "Where the algebra is undefined, the result is still defined": each case
// renders finite and as the reference says; out-of-range inputs are rejected at load.
#include <cmath>
#include <limits>

#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

class UndefinedCases : public GpuTestWithParam<ShadingMethod> {
 protected:
  // Float output: a NaN or Inf survives to the image instead of being quantised away.
  Image renderFinite(const Scene& scene, int size) {
    const Image image = renderAndCompare(scene, size, size, GetParam(), OutputFormat::Rgba32F);
    long bad = 0;
    for (float v : image.floats) bad += std::isfinite(v) ? 0 : 1;
    EXPECT_EQ(bad, 0) << "non-finite channels";
    return image;
  }
};

TEST_P(UndefinedCases, PowZeroZeroIsOne) {
  // Shininess 0: the specular term is k_s * I_s wherever dot(L, N) > 0, even where N.H = 0.
  Scene scene = lectureSphereScene(16);
  Material& m = scene.objects[0].material;
  m.shininess = 0.0f;
  m.ambient = m.diffuse = {0, 0, 0, 1};
  m.specular = {0.5f, 0.5f, 0.5f, 1.0f};
  const Image image = renderFinite(scene, 64);
  EXPECT_NEAR(image.floats[(32 * 64 + 32) * 4], 0.5f, 1e-3f);
  // Also far from the highlight, where N.H is well below 1: still k_s * I_s.
  EXPECT_NEAR(image.floats[(20 * 64 + 48) * 4], 0.5f, 1e-3f);
}

TEST_P(UndefinedCases, SpotExponentZeroIsOneInsideTheCone) {
  Scene scene = lectureSphereScene(16);
  scene.lights[0].spotDirection = {-2.0f, -2.0f, -1.0f};
  scene.lights[0].spotCutoffDegrees = 90.0f;  // dot(-L, s) = 0 at the edge: 0^0 = 1 there
  scene.lights[0].spotExponent = 0.0f;
  renderFinite(scene, 64);
}

TEST_P(UndefinedCases, ZeroLengthNormalGivesAmbientAndEmissionOnly) {
  Scene scene = lectureSphereScene(16);
  Mesh mesh = *scene.objects[0].mesh;
  std::fill(mesh.normals.begin(), mesh.normals.end(), glm::vec3(0.0f));
  scene.objects[0] = meshObject(mesh, lectureMaterial());
  scene.objects[0].material.emission = {0.0f, 0.2f, 0.0f, 1.0f};
  const Image image = renderFinite(scene, 64);
  if (GetParam() != ShadingMethod::Flat) {  // flat uses the geometric normal, not these
    const float* p = &image.floats[(32 * 64 + 32) * 4];
    EXPECT_NEAR(p[0], 0.1f, 1e-3f);  // k_a * I_a
    EXPECT_NEAR(p[1], 0.3f, 1e-3f);  // + emission
  }
}

TEST_P(UndefinedCases, DegenerateTriangleGivesAmbientAndEmissionOnly) {
  Mesh mesh;
  mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  mesh.indices = {0, 1, 2, 3, 4, 5};
  Scene scene = lectureSphereScene(8);
  scene.objects[0] = meshObject(mesh, lectureMaterial());
  const Image image = renderFinite(scene, 64);
  // The real triangle is drawn; the degenerate one covers nothing and leaves the background.
  EXPECT_GT(image.floats[(40 * 64 + 40) * 4], 0.0f);
  EXPECT_EQ(image.floats[(32 * 64 + 10) * 4], 0.0f);
}

TEST_P(UndefinedCases, LightAtTheShadedPointGivesItsAmbientOnly) {
  // A light exactly at a vertex of a plane: Gouraud shades that vertex with the light at d = 0.
  Scene scene;
  scene.camera.position = {0.0f, 3.0f, 0.001f};
  scene.camera.up = {0.0f, 0.0f, -1.0f};
  Light light = pointLight({0.0f, 0.0f, 0.0f});
  light.attenuation = {0.0f, 1.0f, 0.0f};  // 1/d: infinite at the light
  light.ambient = {0.25f, 0.25f, 0.25f, 1.0f};
  scene.lights.push_back(light);
  Material m = lectureMaterial();
  m.ambient = {1, 1, 1, 1};
  scene.objects.push_back(planeObject(2.0f, 2, m));  // has a vertex at the origin
  renderFinite(scene, 64);
}

TEST_P(UndefinedCases, HalfVectorZeroGivesNoSpecular) {
  // A directional light from straight behind the point seen on the view axis: L = -V, L + V = 0.
  // The plane faces away from the camera and is seen from the back (no culling), so
  // dot(L, N) > 0 and the specular term is reached.
  Scene scene;
  scene.camera.position = {0.0f, 0.0f, 3.0f};
  Light light = directionalLight({0.0f, 0.0f, -1.0f});
  light.ambient = {0, 0, 0, 1};
  light.attachment = LightAttachment::Camera;
  scene.lights.push_back(light);
  Material m = lectureMaterial();
  m.shininess = 0.0f;  // would give k_s everywhere if H were taken as defined
  scene.objects.push_back(planeObject(
      2.0f, 2, m, glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0))));
  renderFinite(scene, 64);
}

TEST_P(UndefinedCases, ExtremeButValidValuesStayFinite) {
  Scene scene = lectureSphereScene(16);
  scene.lights[0].attenuation = {0.0f, 0.0f, 1e-30f};  // att up to 1e30
  Light spot = pointLight({0.0f, 0.0f, 1.0f});
  spot.spotDirection = {0.0f, 0.0f, -1.0f};
  spot.spotCutoffDegrees = 0.0f;  // a cone of zero width
  spot.spotExponent = 128.0f;
  scene.lights.push_back(spot);
  scene.lights.push_back(pointLight({0.0f, 2.0f, 1.0f}));
  scene.lights.back().attenuation = {1e-20f, 0.0f, 0.0f};
  scene.objects[0].material.shininess = 1e4f;
  renderFinite(scene, 64);
}

INSTANTIATE_TEST_SUITE_P(Methods, UndefinedCases, ::testing::ValuesIn(kAllMethods), methodName);

// "Denominator of att, spot cutoff, exponents, colours out of range: rejected when the scene is
// loaded, with a message that names the field; never clamped silently."
struct Rejection {
  const char* field;
  void (*breakIt)(Scene&);
};

void PrintTo(const Rejection& rejection, std::ostream* out) {
  *out << rejection.field;
}

class OutOfRangeInput : public ::testing::TestWithParam<Rejection> {};

TEST_P(OutOfRangeInput, IsRejectedNamingTheField) {
  Scene scene = lectureSphereScene(8);
  GetParam().breakIt(scene);
  try {
    validateScene(scene, "scene.json");
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(GetParam().field), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("scene.json"), std::string::npos) << error.what();
  }
}

const Rejection kRejections[] = {
    {"attenuation",
     [](Scene& s) {
       s.lights[0].attenuation = {0, 0, 0};
     }},
    {"attenuation",
     [](Scene& s) {
       s.lights[0].attenuation = {1, -0.5f, 0};
     }},
    {"spot_cutoff", [](Scene& s) { s.lights[0].spotCutoffDegrees = 95.0f; }},
    {"spot_cutoff", [](Scene& s) { s.lights[0].spotCutoffDegrees = -1.0f; }},
    {"spot_exponent", [](Scene& s) { s.lights[0].spotExponent = -2.0f; }},
    {"shininess", [](Scene& s) { s.objects[0].material.shininess = -1.0f; }},
    {"diffuse", [](Scene& s) { s.objects[0].material.diffuse.r = 1.5f; }},
    {"specular", [](Scene& s) { s.lights[0].specular.g = -0.1f; }},
    {"ambient",
     [](Scene& s) { s.objects[0].material.ambient.b = std::numeric_limits<float>::quiet_NaN(); }},
    {"spot_direction", [](Scene& s) {
       s.lights[0].spotCutoffDegrees = 30.0f;
       s.lights[0].spotDirection = {0, 0, 0};
     }}};

INSTANTIATE_TEST_SUITE_P(Model, OutOfRangeInput, ::testing::ValuesIn(kRejections));

}  // namespace
}  // namespace facet::test
