// SPDX-License-Identifier: MIT
// Textured surfaces (docs/SHADING_MODEL.md, "Textured surfaces"): every texture of a glTF
// material, vertex colours and alpha modes, on the device against the CPU reference, which
// samples textures with its own code. The scenes are built by hand so that each test reads like
// the rule it checks; the glTF files that carry the same data are tests/gpu/gltf_test.cpp's.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/gltf.hpp"
#include "facet/mesh.hpp"
#include "facet/scene.hpp"
#include "facet/texture.hpp"
#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

// A w x h texture from a function of the texel.
template <typename F>
std::shared_ptr<const TextureImage> makeTexture(int w, int h, F texel) {
  auto image = std::make_shared<TextureImage>();
  image->name = "test texture";
  image->width = w;
  image->height = h;
  image->rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::u8vec4 c = texel(x, y);
      for (int k = 0; k < 4; ++k) image->rgba[(static_cast<std::size_t>(y) * w + x) * 4 + k] = c[k];
    }
  return image;
}

std::shared_ptr<const TextureImage> checker(int w, int h, int cell) {
  return makeTexture(w, h, [cell](int x, int y) {
    const bool odd = ((x / cell) + (y / cell)) % 2 != 0;
    return odd ? glm::u8vec4(230, 180, 40, 255) : glm::u8vec4(30, 60, 200, 255);
  });
}

// A smooth gradient: bilinear filtering and mip levels change it little, so a difference in
// which level two implementations pick stays small.
std::shared_ptr<const TextureImage> gradient(int w, int h) {
  return makeTexture(w, h, [w, h](int x, int y) {
    return glm::u8vec4(static_cast<std::uint8_t>(255 * x / (w - 1)),
                       static_cast<std::uint8_t>(255 * y / (h - 1)), 128, 255);
  });
}

// The plane y = 0 of size 2 (makePlane), with texture coordinates u = (x + 1) / 2,
// v = (z + 1) / 2 (so v grows towards the viewer), colours and tangents as asked.
std::shared_ptr<Mesh> texturedPlane(int divisions, bool colors = false) {
  auto mesh = std::make_shared<Mesh>(makePlane(2.0f, divisions));
  for (const glm::vec3& p : mesh->positions) {
    mesh->texcoords0.emplace_back((p.x + 1.0f) / 2.0f, (p.z + 1.0f) / 2.0f);
    mesh->tangents.emplace_back(1.0f, 0.0f, 0.0f, 1.0f);
    if (colors) mesh->colors.emplace_back((p.x + 1.0f) / 2.0f, 1.0f, (p.z + 1.0f) / 2.0f, 1.0f);
  }
  return mesh;
}

// The glTF mapping's values for the factors alone (docs/GLTF.md), which the lighting of Gouraud
// and Flat uses.
Material factorMaterial(const SurfaceMaterial& s) {
  Material m;
  const glm::vec3 base(s.baseColorFactor);
  const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), base, s.metallicFactor);
  const glm::vec3 diffuse = base * (1.0f - s.metallicFactor) * (glm::vec3(1.0f) - f0);
  m.diffuse = glm::vec4(diffuse, s.alphaMode == AlphaMode::Blend ? s.baseColorFactor.a : 1.0f);
  m.ambient = glm::vec4(diffuse, 1.0f);
  m.specular = glm::vec4(f0, 1.0f);
  m.emission = glm::vec4(s.emissiveFactor, 1.0f);
  m.shininess = shininessFromRoughness(s.roughnessFactor);
  return m;
}

// The plane seen from above and in front, lit by a point light and a little ambient.
Scene planeScene(std::shared_ptr<const Mesh> mesh, const std::shared_ptr<SurfaceMaterial>& s,
                 glm::vec3 eye = {0.0f, 2.2f, 1.6f}) {
  Scene scene;
  scene.camera.position = eye;
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  scene.camera.fovYDegrees = 50.0f;
  scene.globalAmbient = {0.15f, 0.15f, 0.15f, 1.0f};
  scene.lights.push_back(pointLight({0.6f, 1.5f, 0.8f}));
  scene.lights.back().ambient = {0.2f, 0.2f, 0.2f, 1.0f};  // the surface, not the clamp, shows
  Object object;
  object.name = "plane";
  object.shape.kind = ShapeKind::Mesh;
  object.mesh = std::move(mesh);
  object.material = factorMaterial(*s);
  object.material.surface = s;
  scene.objects.push_back(object);
  return scene;
}

TextureBinding bind(std::shared_ptr<const TextureImage> image, TextureFilter filter,
                    bool mipmaps = true) {
  TextureBinding b;
  b.image = std::move(image);
  b.sampler.magFilter = filter;
  b.sampler.minFilter = filter;
  b.sampler.mipmaps = mipmaps;
  return b;
}

std::shared_ptr<SurfaceMaterial> dielectric() {
  auto s = std::make_shared<SurfaceMaterial>();
  s->metallicFactor = 0.0f;
  s->roughnessFactor = 0.5f;
  return s;
}

class SurfaceTest : public GpuTestWithParam<ShadingMethod> {};

// Magnified: each texel covers many pixels, so only the filter's rule matters.
TEST_P(SurfaceTest, BaseColorTextureMagnifiedNearest) {
  auto s = dielectric();
  s->baseColor = bind(checker(8, 8, 1), TextureFilter::Nearest);
  renderAndCompare(planeScene(texturedPlane(8), s), 128, 128, GetParam());
}

TEST_P(SurfaceTest, BaseColorTextureMagnifiedLinear) {
  auto s = dielectric();
  s->baseColor = bind(checker(8, 8, 1), TextureFilter::Linear);
  renderAndCompare(planeScene(texturedPlane(8), s), 128, 128, GetParam());
}

// Minified: the mip chain and the level of detail (a smooth texture, so that the two
// implementations' level choice moves little).
TEST_P(SurfaceTest, BaseColorTextureMinifiedThroughMips) {
  auto s = dielectric();
  s->baseColor = bind(gradient(256, 256), TextureFilter::Linear);
  renderAndCompare(planeScene(texturedPlane(8), s), 96, 96, GetParam());
}

TEST_P(SurfaceTest, VertexColorsModulateTheBaseColor) {
  auto s = dielectric();
  s->baseColorFactor = {0.9f, 0.8f, 0.7f, 1.0f};
  renderAndCompare(planeScene(texturedPlane(8, true), s), 128, 128, GetParam());
}

TEST_P(SurfaceTest, EmissiveTextureAddsLight) {
  auto s = dielectric();
  s->baseColorFactor = {0.2f, 0.2f, 0.2f, 1.0f};
  s->emissiveFactor = {1.0f, 0.5f, 0.25f};
  s->emissive = bind(checker(4, 4, 1), TextureFilter::Nearest);
  renderAndCompare(planeScene(texturedPlane(8), s), 128, 128, GetParam());
}

TEST_P(SurfaceTest, MaskDiscardsBelowTheCutoff) {
  auto s = dielectric();
  s->alphaMode = AlphaMode::Mask;
  s->alphaCutoff = 0.5f;
  s->baseColor = bind(makeTexture(4, 4,
                                  [](int x, int y) {
                                    return glm::u8vec4(200, 100, 50, (x + y) % 2 == 0 ? 255 : 40);
                                  }),
                      TextureFilter::Nearest);
  Scene scene = planeScene(texturedPlane(4), s);
  scene.background = {0.1f, 0.3f, 0.1f, 1.0f};
  const Image image = renderAndCompare(scene, 128, 128, GetParam());
  // The holes show the background (0.1, 0.3, 0.1), stored as 25 or 26, 76 or 77.
  int background = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgba8 p = pixel(image, x, y);
      background += std::abs(p.r - 26) <= 1 && std::abs(p.g - 77) <= 1 && std::abs(p.b - 26) <= 1;
    }
  EXPECT_GT(background, image.width * image.height / 4);
}

TEST_P(SurfaceTest, BlendTakesTheTexturesAlpha) {
  auto s = dielectric();
  s->alphaMode = AlphaMode::Blend;
  s->baseColor = bind(
      makeTexture(2, 2, [](int x, int) { return glm::u8vec4(250, 250, 250, x == 0 ? 255 : 64); }),
      TextureFilter::Nearest);
  Scene scene = planeScene(texturedPlane(4), s);
  scene.background = {0.0f, 0.0f, 0.6f, 1.0f};
  renderAndCompare(scene, 128, 128, GetParam());
}

INSTANTIATE_TEST_SUITE_P(AllMethods, SurfaceTest, ::testing::ValuesIn(kAllMethods), methodName);

// Phong only: the per-fragment textures that per-vertex lighting does not read.
class PhongSurfaceTest : public GpuTest {};

TEST_F(PhongSurfaceTest, MetallicRoughnessTextureVariesTheHighlight) {
  auto s = dielectric();
  s->baseColorFactor = {0.9f, 0.6f, 0.3f, 1.0f};
  s->metallicFactor = 1.0f;
  s->roughnessFactor = 1.0f;
  // g roughness across u (0.39 .. 0.98: shininess up to 90, where float and double agree on
  // the highlight's flanks; a mirror-like exponent turns 1 ulp into a visible step), b metallic
  // across v.
  s->metallicRoughness = bind(
      makeTexture(16, 16, [](int x, int y) { return glm::u8vec4(0, 100 + 10 * x, 16 * y, 255); }),
      TextureFilter::Linear);
  renderAndCompare(planeScene(texturedPlane(8), s), 128, 128, ShadingMethod::Phong);
}

TEST_F(PhongSurfaceTest, NormalMapTiltsTheNormal) {
  auto s = dielectric();
  s->baseColorFactor = {0.8f, 0.8f, 0.8f, 1.0f};
  // Stripes of normals tilted towards +u and -u (tangent space).
  s->normal = bind(makeTexture(8, 8,
                               [](int x, int) {
                                 return (x / 2) % 2 == 0 ? glm::u8vec4(218, 128, 218, 255)
                                                         : glm::u8vec4(38, 128, 218, 255);
                               }),
                   TextureFilter::Nearest);
  s->normalScale = 0.8f;
  renderAndCompare(planeScene(texturedPlane(8), s), 128, 128, ShadingMethod::Phong);
}

TEST_F(PhongSurfaceTest, MirroredTangentFlipsTheBitangent) {
  auto s = dielectric();
  s->baseColorFactor = {0.8f, 0.8f, 0.8f, 1.0f};
  s->normal = bind(makeTexture(1, 1, [](int, int) { return glm::u8vec4(128, 220, 200, 255); }),
                   TextureFilter::Nearest);
  auto mesh = texturedPlane(4);
  auto mirrored = std::make_shared<Mesh>(*mesh);
  for (glm::vec4& t : mirrored->tangents) t.w = -1.0f;
  const Image plain = renderAndCompare(planeScene(mesh, s), 96, 96, ShadingMethod::Phong);
  const Image flipped = renderAndCompare(planeScene(mirrored, s), 96, 96, ShadingMethod::Phong);
  EXPECT_NE(plain.bytes, flipped.bytes);
}

TEST_F(PhongSurfaceTest, OcclusionDarkensOnlyTheAmbient) {
  auto s = dielectric();
  s->baseColorFactor = {0.8f, 0.7f, 0.6f, 1.0f};
  s->occlusion = bind(checker(4, 4, 1), TextureFilter::Nearest);
  s->occlusionStrength = 1.0f;
  Scene scene = planeScene(texturedPlane(8), s);
  scene.globalAmbient = {0.6f, 0.6f, 0.6f, 1.0f};
  renderAndCompare(scene, 128, 128, ShadingMethod::Phong);
}

TEST_F(PhongSurfaceTest, TextureTransformAndSecondTexcoordSet) {
  auto s = dielectric();
  // Linear: a nearest texel boundary inside a triangle may fall either side in float.
  TextureBinding b = bind(checker(8, 8, 2), TextureFilter::Linear);
  b.texCoord = 1;
  b.transform.offset = {0.25f, 0.1f};
  b.transform.rotation = 0.4f;
  b.transform.scale = {1.5f, 0.75f};
  s->baseColor = b;
  auto mesh = texturedPlane(8);
  for (const glm::vec2& uv : mesh->texcoords0) mesh->texcoords1.emplace_back(uv.y, uv.x);
  renderAndCompare(planeScene(mesh, s), 128, 128, ShadingMethod::Phong);
}

// Anisotropic filtering, where the device has it: a renderer of its own with it on, the same
// scene, no validation message, and an image close to the isotropic one (it differs only where
// the texture is minified at a grazing angle).
TEST_F(PhongSurfaceTest, AnisotropicFilteringDrawsCleanly) {
  std::vector<std::string> messages;
  RendererOptions options;
  options.validation = true;
  options.maxAnisotropy = 16.0f;
  options.onValidationMessage = [&](const std::string& m) { messages.push_back(m); };
  Image sharp;
  {
    Renderer anisotropic(options);
    auto s = dielectric();
    s->baseColor = bind(checker(64, 64, 2), TextureFilter::Linear);
    RenderSettings settings;
    settings.width = 96;
    settings.height = 96;
    Scene scene = planeScene(texturedPlane(8), s, {0.0f, 0.4f, 2.2f});
    sharp = anisotropic.render(scene, settings);
    const Image plain = render(scene, 96, 96);
    int close = 0;
    for (int y = 0; y < 96; ++y)
      for (int x = 0; x < 96; ++x) {
        const Rgba8 a = pixel(sharp, x, y);
        const Rgba8 b = pixel(plain, x, y);
        close += std::abs(a.r - b.r) <= 8 && std::abs(a.g - b.g) <= 8 && std::abs(a.b - b.b) <= 8;
      }
    EXPECT_GT(close, 96 * 96 / 2);
  }
  EXPECT_TRUE(messages.empty()) << messages.front();
}

// Lecture materials draw with no surface modules at all: a scene file's image cannot change.
TEST_F(PhongSurfaceTest, LectureScenesUseNoSurfacePipelines) {
  Scene scene;
  scene.lights.push_back(pointLight({1.0f, 1.0f, 2.0f}));
  scene.objects.push_back(sphereObject(16, 8));
  const Image before = render(scene, 64, 64);
  auto s = dielectric();
  s->baseColor = bind(checker(4, 4, 1), TextureFilter::Nearest);
  render(planeScene(texturedPlane(2), s), 64, 64);  // surface pipelines now exist
  EXPECT_EQ(render(scene, 64, 64).bytes, before.bytes);
}

}  // namespace
}  // namespace facet::test
