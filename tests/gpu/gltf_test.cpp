// glTF input (docs/GLTF.md), rendered: each test writes a glTF with tinygltf's writer, states
// the scene that file means in Facet's terms by hand (matrices composed here, materials and
// lights mapped by the documented rules written out again), and compares the device's image of
// the loaded file with the CPU reference's image of that hand-built scene.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <utility>

#include "facet/gltf.hpp"
#include "facet/scene_loader.hpp"
#include "gltf_writer.hpp"
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

fs::path scratchDir() {
  const fs::path dir = fs::temp_directory_path() / ("facet-gltf-" + currentTestName());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

glm::quat aboutAxis(float degrees, glm::vec3 axis) {
  return glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
}

// docs/GLTF.md, "Materials", written out again: the lecture's fields from the factors, and the
// glTF material itself (every glTF material is a surface material, evaluated per fragment).
Material mapped(const GltfPbr& p) {
  const glm::vec3 base(p.baseColor);
  const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), base, p.metallic);
  const glm::vec3 diffuse = base * (1.0f - p.metallic) * (glm::vec3(1.0f) - f0);
  Material m;
  m.diffuse = glm::vec4(diffuse, p.alphaMode == "BLEND" ? p.baseColor.a : 1.0f);
  m.ambient = glm::vec4(diffuse, 1.0f);
  m.specular = glm::vec4(f0, 1.0f);
  m.emission = glm::vec4(p.emissive, 1.0f);
  const double alpha = static_cast<double>(p.roughness) * static_cast<double>(p.roughness);
  m.shininess = static_cast<float>(std::min(2.0 / (alpha * alpha) - 2.0, 8192.0));
  auto surface = std::make_shared<SurfaceMaterial>();
  surface->baseColorFactor = p.baseColor;
  surface->metallicFactor = p.metallic;
  surface->roughnessFactor = p.roughness;
  surface->emissiveFactor = p.emissive;
  surface->alphaMode = p.alphaMode == "BLEND"  ? AlphaMode::Blend
                       : p.alphaMode == "MASK" ? AlphaMode::Mask
                                               : AlphaMode::Opaque;
  surface->alphaCutoff = p.alphaCutoff;
  m.surface = std::move(surface);
  return m;
}

Object intendedObject(const Mesh& mesh, const Material& material, const glm::mat4& model,
                      bool doubleSided = false) {
  Object o = meshObject(mesh, material, model);
  o.cull = doubleSided ? CullMode::None : CullMode::Back;
  o.twoSided = doubleSided;
  return o;
}

// docs/GLTF.md, "Lights": a spot light of a node, lecture mapping, in world space.
Light intendedSpot(const glm::mat4& world, glm::vec3 colour, double intensity, double inner,
                   double outer) {
  Light l;
  l.ambient = {0, 0, 0, 1};
  l.diffuse = l.specular = glm::vec4(colour, 1.0f);
  l.position = world * glm::vec4(0, 0, 0, 1);
  l.spotDirection = glm::normalize(glm::mat3(world) * glm::vec3(0, 0, -1));
  l.attenuation = {0.0f, 0.0f, static_cast<float>(1.0 / intensity)};
  l.spotCutoffDegrees = static_cast<float>(outer * 180.0 / kPi);
  const double cosHalf = std::cos(outer) + (std::cos(inner) - std::cos(outer)) / std::sqrt(2.0);
  l.spotExponent = static_cast<float>(std::log(0.5) / std::log(cosHalf));
  return l;
}

Light intendedSun(const glm::mat4& world, double intensity) {
  Light l;
  l.ambient = {0, 0, 0, 1};
  l.diffuse = l.specular = glm::vec4(glm::vec3(static_cast<float>(intensity)), 1.0f);
  l.position = glm::vec4(glm::normalize(glm::mat3(world) * glm::vec3(0, 0, 1)), 0.0f);
  return l;
}

Camera intendedCamera(const glm::mat4& world, double yfov, float znear, float zfar) {
  Camera c;
  c.position = glm::vec3(world[3]);
  c.target = c.position + glm::normalize(glm::mat3(world) * glm::vec3(0, 0, -1));
  c.up = glm::normalize(glm::mat3(world) * glm::vec3(0, 1, 0));
  c.fovYDegrees = static_cast<float>(yfov * 180.0 / kPi);
  c.nearPlane = znear;
  c.farPlane = zfar;
  return c;
}

// The file of the issue's "done when": a hierarchy (a rig carrying a squashed ball and a lamp),
// two materials, a spot light on a node, a directional light, and a camera on a node.
struct HierarchyFile {
  GltfPbr floor{"Floor", {0.7f, 0.7f, 0.7f, 1.0f}, 0.0f, 0.8f};
  GltfPbr red{"Red", {0.9f, 0.2f, 0.1f, 1.0f}, 0.1f, 0.45f};
  Mesh floorMesh = makePlane(6.0f, 12);
  Mesh ballMesh = makeUvSphere(32, 16, 0.8f);
  GltfTrs floorTrs{{0.0f, -1.0f, 0.0f}};
  GltfTrs rigTrs{{0.3f, 0.0f, 0.0f}, aboutAxis(30.0f, {0, 1, 0})};
  GltfTrs ballTrs{{0.0f, 0.0f, 0.2f}, aboutAxis(20.0f, {0, 0, 1}), {1.3f, 0.7f, 1.0f}};
  GltfTrs lampTrs{{0.0f, 3.0f, 0.5f}, aboutAxis(-80.0f, {1, 0, 0})};
  GltfTrs sunTrs{{0.0f, 0.0f, 0.0f}, aboutAxis(-50.0f, {1, 0.3f, 0})};
  GltfTrs eyeTrs{{0.0f, 1.5f, 5.0f}, aboutAxis(-15.0f, {1, 0, 0})};
  double yfov = 0.7, spotIntensity = 6.0, inner = 0.25, outer = 0.5, sunIntensity = 0.3;

  void write(const fs::path& path) const {
    GltfWriter w;
    const int floorMaterial = w.addMaterial(floor);
    const int redMaterial = w.addMaterial(red);
    w.addNode("floor", floorTrs, w.addMesh(floorMesh, floorMaterial));
    const int rig = w.addNode("rig", rigTrs);
    w.addNode("ball", ballTrs, w.addMesh(ballMesh, redMaterial), rig);
    const int lamp = w.addNode("lamp", lampTrs, -1, rig);
    w.addLight(lamp, "spot", {1.0f, 0.95f, 0.9f}, spotIntensity, 0.0, inner, outer);
    const int sun = w.addNode("sun", sunTrs);
    w.addLight(sun, "directional", {1, 1, 1}, sunIntensity);
    const int eye = w.addNode("eye", eyeTrs);
    w.addPerspectiveCamera(eye, yfov, 0.1, 50.0);
    w.write(path);
  }

  glm::mat4 ballWorld() const { return rigTrs.matrix() * ballTrs.matrix(); }

  Scene intended() const {
    Scene s;
    s.objects.push_back(intendedObject(floorMesh, mapped(floor), floorTrs.matrix()));
    s.objects.push_back(intendedObject(ballMesh, mapped(red), ballWorld()));
    s.lights.push_back(intendedSpot(rigTrs.matrix() * lampTrs.matrix(), {1.0f, 0.95f, 0.9f},
                                    spotIntensity, inner, outer));
    s.lights.push_back(intendedSun(sunTrs.matrix(), sunIntensity));
    s.camera = intendedCamera(eyeTrs.matrix(), yfov, 0.1f, 50.0f);
    return s;
  }
};

class Gltf : public GpuTestWithParam<ShadingMethod> {
 protected:
  void expectLike(const Image& image, const Scene& intended,
                  OutputFormat format = OutputFormat::Rgba8) {
    const oracle::ReferenceImage expected =
        oracle::renderReference(intended, image.width, image.height, GetParam(), format);
    EXPECT_MATCHES_REFERENCE(image, expected);
  }
};

TEST_P(Gltf, HierarchyTwoMaterialsSpotOnANodeAndCameraMatchTheReference) {
  const fs::path dir = scratchDir();
  const HierarchyFile file;
  for (const char* name : {"model.gltf", "model.glb"}) {
    file.write(dir / name);
    const GltfModel model = loadGltf(dir / name);
    EXPECT_TRUE(model.cameraFromFile);
    ASSERT_EQ(model.scene.objects.size(), 2u);
    ASSERT_EQ(model.scene.lights.size(), 2u);
    const Image image = render(model.scene, 128, 128, GetParam());
    expectLike(image, file.intended());
  }
}

// The same file through the command-line tool, and placed by a scene file beside a procedural
// sphere, with a material override and a light attached to the model's ball.
TEST_P(Gltf, RendersFromTheCommandLine) {
  const fs::path dir = scratchDir();
  const HierarchyFile file;
  file.write(dir / "model.glb");
  // A model given directly is written sRGB-encoded by default (its colours are linear);
  // -f rgba8 writes the shading value itself.
  for (const auto& [flag, format] :
       {std::pair<std::string, OutputFormat>{"", OutputFormat::Rgba8Srgb},
        {" -f rgba8", OutputFormat::Rgba8}}) {
    const fs::path out = dir / "out.png";
    const std::string command = std::string(FACET_CLI) + " -q --validation -s 96x96 -m " +
                                toString(GetParam()) + flag + " -o " + out.string() + " " +
                                (dir / "model.glb").string();
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    expectLike(readImage(out), file.intended(), format);
  }
}

TEST_P(Gltf, RendersFromASceneFileWithOverridesAndANodeLight) {
  const fs::path dir = scratchDir();
  const HierarchyFile file;
  fs::create_directories(dir / "models");
  file.write(dir / "models" / "model.glb");
  std::ofstream(dir / "scene.json") << R"({
    "camera": {"position": [0, 2, 7], "target": [0, 0, 0]},
    "materials": {"green": {"diffuse": [0.2, 0.6, 0.2], "ambient": [0.2, 0.6, 0.2]}},
    "objects": [{"shape": "sphere", "radius": 0.5, "translate": [-2, 0, 0]}],
    "models": [{"name": "m", "file": "models/model.glb", "translate": [0.5, 0, -1],
                "override_materials": {"Floor": "green"}}],
    "lights": [{"type": "point", "position": [0, 1.2, 0], "attach": {"node": "m/ball"},
                "diffuse": [0.5, 0.5, 0.5]}]
  })";
  const Scene scene = loadSceneFile(dir / "scene.json");
  const Image image = render(scene, 96, 96, GetParam());

  Scene intended = file.intended();
  const glm::mat4 place = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0.0f, -1.0f));
  for (Object& o : intended.objects) o.model = place * o.model;
  intended.objects[0].material = Material{};
  intended.objects[0].material.diffuse =
      intended.objects[0].material.ambient = {0.2f, 0.6f, 0.2f, 1.0f};
  Object sphere = sphereObject(32, 16, Material{});
  sphere.shape.radius = 0.5f;
  sphere.mesh = buildMesh(sphere.shape);
  sphere.model = glm::translate(glm::mat4(1.0f), glm::vec3(-2.0f, 0.0f, 0.0f));
  intended.objects.insert(intended.objects.begin(), sphere);
  for (Light& l : intended.lights) {
    l.position = place * l.position;
    l.spotDirection = glm::mat3(place) * l.spotDirection;
  }
  Light onBall = pointLight({0.0f, 1.2f, 0.0f}, LightAttachment::Node);
  onBall.ambient = {0, 0, 0, 1};
  onBall.diffuse = {0.5f, 0.5f, 0.5f, 1.0f};
  onBall.node = 2;  // the sphere, the floor, the ball
  intended.lights.push_back(onBall);
  intended.camera = Camera{};
  intended.camera.position = {0.0f, 2.0f, 7.0f};
  expectLike(image, intended);
}

// A light on a node that draws a mesh moves with it: moving the node's object moves the light.
TEST_P(Gltf, LightOnANodeMovesWithTheNode) {
  const fs::path dir = scratchDir();
  GltfWriter w;
  const GltfPbr floor{"Floor", {0.8f, 0.8f, 0.8f, 1.0f}, 0.0f, 1.0f};
  const GltfPbr glow{"Glow", {0.0f, 0.0f, 0.0f, 1.0f}, 0.0f, 1.0f, {1.0f, 1.0f, 0.5f}};
  const Mesh floorMesh = makePlane(4.0f, 16), lampMesh = makeCube(0.1f);
  w.addNode("floor", {}, w.addMesh(floorMesh, w.addMaterial(floor)));
  const GltfTrs lampTrs{{-1.0f, 0.6f, 0.0f}};
  const int lamp = w.addNode("lamp", lampTrs, w.addMesh(lampMesh, w.addMaterial(glow)));
  w.addLight(lamp, "point", {1, 1, 1}, 0.5);
  const int eye = w.addNode("eye", {{0.0f, 5.0f, 0.0f}, aboutAxis(-90.0f, {1, 0, 0})});
  w.addPerspectiveCamera(eye, 0.9, 0.1, 20.0);
  w.write(dir / "lamp.gltf");
  GltfModel model = loadGltf(dir / "lamp.gltf");
  ASSERT_EQ(model.scene.lights.size(), 1u);
  EXPECT_EQ(model.scene.lights[0].attachment, LightAttachment::Node);
  const Image before = render(model.scene, 96, 96, GetParam());

  const glm::mat4 moved = glm::translate(glm::mat4(1.0f), glm::vec3(1.0f, 0.6f, 0.5f));
  model.scene.objects[1].model = moved;
  const Image after = render(model.scene, 96, 96, GetParam());

  for (const glm::mat4& where : {lampTrs.matrix(), moved}) {
    Scene intended;
    intended.objects.push_back(intendedObject(floorMesh, mapped(floor), glm::mat4(1.0f)));
    intended.objects.push_back(intendedObject(lampMesh, mapped(glow), where));
    Light l = pointLight(glm::vec3(where[3]));
    l.ambient = {0, 0, 0, 1};
    l.attenuation = {0.0f, 0.0f, 2.0f};
    intended.lights.push_back(l);
    intended.camera = intendedCamera(glm::translate(glm::mat4(1.0f), glm::vec3(0, 5, 0)) *
                                         glm::mat4_cast(aboutAxis(-90.0f, {1, 0, 0})),
                                     0.9, 0.1f, 20.0f);
    expectLike(where == moved ? after : before, intended);
  }
  // The bright spot followed the lamp from the left to the right.
  EXPECT_GT(pixel(before, 28, 48).r, pixel(before, 68, 58).r + 30);
  EXPECT_GT(pixel(after, 68, 58).r, pixel(after, 28, 48).r + 30);
}

// glTF's own falloff (an option): full intensity inside the inner cone, the smooth t^2 out to
// the outer one, and the range window; against the reference with LightFalloff::Gltf.
TEST_P(Gltf, GltfFalloffMatchesTheReference) {
  const fs::path dir = scratchDir();
  GltfWriter w;
  const GltfPbr floor{"Floor", {1.0f, 1.0f, 1.0f, 1.0f}, 0.0f, 1.0f};
  const Mesh floorMesh = makePlane(6.0f, 32);
  w.addNode("floor", {}, w.addMesh(floorMesh, w.addMaterial(floor)));
  const GltfTrs lampTrs{{0.0f, 1.0f, 0.0f}, aboutAxis(-90.0f, {1, 0, 0})};
  const int lamp = w.addNode("lamp", lampTrs);
  const double inner = 0.3, outer = 0.7, range = 2.2, intensity = 1.5;
  w.addLight(lamp, "spot", {1, 1, 1}, intensity, range, inner, outer);
  const int eye = w.addNode("eye", {{0.0f, 5.0f, 0.0f}, aboutAxis(-90.0f, {1, 0, 0})});
  w.addPerspectiveCamera(eye, 0.9, 0.1, 20.0);
  w.write(dir / "spot.gltf");

  GltfOptions options;
  options.lightFalloff = LightFalloff::Gltf;
  const GltfModel model = loadGltf(dir / "spot.gltf", options);
  const Image image = render(model.scene, 128, 128, GetParam());

  Scene intended;
  intended.objects.push_back(intendedObject(floorMesh, mapped(floor), glm::mat4(1.0f)));
  Light l = intendedSpot(lampTrs.matrix(), {1, 1, 1}, intensity, inner, outer);
  l.falloff = LightFalloff::Gltf;
  l.spotExponent = 0.0f;
  l.spotInnerDegrees = static_cast<float>(inner * 180.0 / kPi);
  l.range = static_cast<float>(range);
  intended.lights.push_back(l);
  intended.camera = intendedCamera(glm::translate(glm::mat4(1.0f), glm::vec3(0, 5, 0)) *
                                       glm::mat4_cast(aboutAxis(-90.0f, {1, 0, 0})),
                                   0.9, 0.1f, 20.0f);
  expectLike(image, intended);

  // The lecture's mapping of the same file differs: its cone is cos^e, with no range window.
  const Image lecture = render(loadGltf(dir / "spot.gltf").scene, 128, 128, GetParam());
  intended.lights[0] = intendedSpot(lampTrs.matrix(), {1, 1, 1}, intensity, inner, outer);
  expectLike(lecture, intended);
  if (GetParam() != ShadingMethod::Flat) {
    // Under the light (d = 1, inside the inner cone): glTF gives I / d^2 = 1.5, clamped to 1.
    EXPECT_EQ(pixel(image, 64, 64).r, 255);
  }
}

// Materials: BLEND is translucent, MASK below the cut-off is not drawn, doubleSided lights back
// faces, emission adds, COLOR_0 multiplies the base colour.
TEST_P(Gltf, MaterialModesMatchTheReference) {
  const fs::path dir = scratchDir();
  GltfWriter w;
  const GltfPbr floor{"Floor", {0.6f, 0.6f, 0.6f, 1.0f}, 0.0f, 0.7f};
  GltfPbr glass{"Glass", {0.2f, 0.4f, 1.0f, 0.5f}, 0.0f, 0.3f};
  glass.alphaMode = "BLEND";
  GltfPbr masked{"Masked", {1.0f, 0.0f, 0.0f, 0.3f}, 0.0f, 1.0f};
  masked.alphaMode = "MASK";
  GltfPbr sheet{"Sheet", {1.0f, 1.0f, 1.0f, 1.0f}, 0.0f, 1.0f, {0.1f, 0.0f, 0.0f}};
  sheet.doubleSided = true;
  const Mesh floorMesh = makePlane(5.0f, 8), ball = makeUvSphere(24, 12, 0.6f),
             sheetMesh = makePlane(1.2f, 1);
  w.addNode("floor", {{0, -0.7f, 0}}, w.addMesh(floorMesh, w.addMaterial(floor)));
  w.addNode("glass", {{0.8f, 0, 0}}, w.addMesh(ball, w.addMaterial(glass)));
  w.addNode("masked", {{-0.8f, 0, 0}}, w.addMesh(ball, w.addMaterial(masked)));
  const glm::vec4 colour0(0.5f, 1.0f, 0.25f, 1.0f);
  const GltfTrs sheetTrs{{0, 0.3f, -1.0f}, aboutAxis(110.0f, {1, 0, 0})};
  w.addNode("sheet", sheetTrs, w.addMesh(sheetMesh, w.addMaterial(sheet), true, colour0));
  const int lamp = w.addNode("lamp", {{1.0f, 2.0f, 2.0f}});
  w.addLight(lamp, "point", {1, 1, 1}, 8.0);
  const int eye = w.addNode("eye", {{0.0f, 1.0f, 4.0f}, aboutAxis(-14.0f, {1, 0, 0})});
  w.addPerspectiveCamera(eye, 0.8, 0.1, 20.0);
  w.write(dir / "materials.glb");
  const GltfModel model = loadGltf(dir / "materials.glb");
  EXPECT_EQ(model.scene.objects.size(), 3u);  // the masked ball is not drawn
  const Image image = render(model.scene, 128, 128, GetParam());

  Scene intended;
  intended.objects.push_back(
      intendedObject(floorMesh, mapped(floor), glm::translate(glm::mat4(1.0f), {0, -0.7f, 0})));
  intended.objects.push_back(
      intendedObject(ball, mapped(glass), glm::translate(glm::mat4(1.0f), {0.8f, 0, 0})));
  GltfPbr tinted = sheet;
  tinted.baseColor *= colour0;
  intended.objects.push_back(intendedObject(sheetMesh, mapped(tinted), sheetTrs.matrix(), true));
  Light l = pointLight({1.0f, 2.0f, 2.0f});
  l.ambient = {0, 0, 0, 1};
  l.attenuation = {0.0f, 0.0f, 1.0f / 8.0f};
  intended.lights.push_back(l);
  intended.camera = intendedCamera(glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 4)) *
                                       glm::mat4_cast(aboutAxis(-14.0f, {1, 0, 0})),
                                   0.8, 0.1f, 20.0f);
  expectLike(image, intended);
}

// Without NORMAL a primitive gets flat normals (glTF's rule); with the smooth option and a
// crease angle under 90 degrees a cube keeps its edges.
TEST_P(Gltf, MissingNormalsAreFlatOrSmoothWithACrease) {
  const fs::path dir = scratchDir();
  GltfWriter w;
  const GltfPbr grey{"Grey", {0.8f, 0.8f, 0.8f, 1.0f}, 0.0f, 0.5f};
  const int material = w.addMaterial(grey);
  Mesh cube = makeCube(1.0f);
  const GltfTrs cubeTrs{{-0.8f, 0, 0}, aboutAxis(35.0f, {1, 1, 0})};
  w.addNode("cube", cubeTrs, w.addMesh(cube, material, false));
  Mesh sphere = makeUvSphere(12, 6, 0.6f);
  const GltfTrs sphereTrs{{0.8f, 0, 0}};
  w.addNode("sphere", sphereTrs, w.addMesh(sphere, material, false));
  const int lamp = w.addNode("lamp", {{1.0f, 2.0f, 3.0f}});
  w.addLight(lamp, "point", {1, 1, 1}, 12.0);
  w.write(dir / "normals.gltf");

  auto intendedWith = [&](const Mesh& cubeMesh, const Mesh& sphereMesh, const Scene& loaded) {
    Scene s;
    s.objects.push_back(intendedObject(cubeMesh, mapped(grey), cubeTrs.matrix()));
    s.objects.push_back(intendedObject(sphereMesh, mapped(grey), sphereTrs.matrix()));
    Light l = pointLight({1.0f, 2.0f, 3.0f});
    l.ambient = {0, 0, 0, 1};
    l.attenuation = {0.0f, 0.0f, 1.0f / 12.0f};
    s.lights.push_back(l);
    s.camera = loaded.camera;  // the framing camera: checked in the unit tests
    return s;
  };
  // Flat: every corner of a triangle carries the triangle's normal.
  auto flatten = [](const Mesh& m) {
    Mesh flat;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                      c = m.positions[m.indices[t + 2]];
      const glm::vec3 n = glm::cross(b - a, c - a);
      const float length = glm::length(n);
      for (const glm::vec3& p : {a, b, c}) {
        flat.indices.push_back(static_cast<std::uint32_t>(flat.positions.size()));
        flat.positions.push_back(p);
        flat.normals.push_back(length > 0.0f ? n / length : glm::vec3(0.0f));
      }
    }
    return flat;
  };
  const GltfModel flat = loadGltf(dir / "normals.gltf");
  expectLike(render(flat.scene, 96, 96, GetParam()),
             intendedWith(flatten(cube), flatten(sphere), flat.scene));

  GltfOptions options;
  options.missingNormals = GltfNormals::Smooth;
  options.creaseAngleDegrees = 60.0f;
  const GltfModel smooth = loadGltf(dir / "normals.gltf", options);
  // A cube's faces meet at 90 degrees, over the crease: its normals are its face normals.
  const Mesh& smoothCube = *smooth.scene.objects[0].mesh;
  for (std::size_t t = 0; t < smoothCube.indices.size(); t += 3) {
    const glm::vec3 a = smoothCube.positions[smoothCube.indices[t]];
    const glm::vec3 face =
        glm::normalize(glm::cross(smoothCube.positions[smoothCube.indices[t + 1]] - a,
                                  smoothCube.positions[smoothCube.indices[t + 2]] - a));
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(
          glm::dot(smoothCube.normals[smoothCube.indices[t + static_cast<std::size_t>(k)]], face),
          1.0f, 1e-5f);
  }
  // The sphere's faces meet at 30 degrees or less, under the crease: its normals are the
  // lecture's average over all faces at each position, seams and poles welded.
  Mesh welded;
  std::vector<std::uint32_t> weldOf;
  for (const glm::vec3& p : sphere.positions) {
    std::uint32_t found = static_cast<std::uint32_t>(welded.positions.size());
    for (std::uint32_t i = 0; i < welded.positions.size(); ++i)
      if (welded.positions[i] == p) found = i;
    if (found == welded.positions.size()) welded.positions.push_back(p);
    weldOf.push_back(found);
  }
  for (std::uint32_t index : sphere.indices) welded.indices.push_back(weldOf[index]);
  computeVertexNormals(welded);
  const Image smoothImage = render(smooth.scene, 96, 96, GetParam());
  expectLike(smoothImage, intendedWith(cube, welded, smooth.scene));
  if (GetParam() == ShadingMethod::Phong) {
    const Image flatImage = render(flat.scene, 96, 96, GetParam());
    double difference = 0.0;
    for (std::size_t i = 0; i < flatImage.bytes.size(); ++i)
      difference += std::abs(flatImage.bytes[i] - smoothImage.bytes[i]);
    EXPECT_GT(difference / static_cast<double>(flatImage.bytes.size()), 0.5);
  }
}

// The valid box of tinygltf's own test data, framed by the default camera and lit by the
// headlight that a file without lights gets.
TEST_P(Gltf, TinygltfBoxRendersLikeTheReference) {
  const fs::path box = fs::path(FACET_SOURCE_DIR) / "tests/data/gltf/tinygltf-cases/box01.glb";
  const GltfModel model = loadGltf(box);
  ASSERT_EQ(model.scene.objects.size(), 1u);
  EXPECT_EQ(model.scene.objects[0].mesh->triangleCount(), 12u);
  ASSERT_EQ(model.scene.lights.size(), 1u);
  EXPECT_EQ(model.scene.lights[0].attachment, LightAttachment::Camera);
  const Image image = render(model.scene, 96, 96, GetParam());
  Scene intended = model.scene;  // geometry as read; the material by the documented rule
  intended.objects[0].material = mapped({"", {0.5f, 0.5f, 0.5f, 1.0f}, 0.0f, 0.33000001311302185f});
  expectLike(image, intended);
  EXPECT_GT(pixel(image, 48, 48).r, 40);  // the box fills the middle of the frame
  EXPECT_EQ(pixel(image, 1, 1).r, 0);
}

INSTANTIATE_TEST_SUITE_P(Methods, Gltf, ::testing::ValuesIn(kAllMethods), methodName);

}  // namespace
}  // namespace facet::test
