// The CPU oracle's rules for textured glTF surfaces (docs/SHADING_MODEL.md, "Textured
// surfaces"), each checked against values worked out by hand: wrap modes, filters, sRGB
// decoding before filtering, the mip chain, the level of detail, KHR_texture_transform, normal
// mapping, alpha MASK and BLEND, COLOR_0, the Gouraud / Flat split, and that a scene without
// surface materials renders as it did before textures existed.
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "facet/gltf.hpp"
#include "facet/scene.hpp"
#include "facet_oracle/colour.hpp"
#include "facet_oracle/reference_renderer.hpp"
#include "facet_oracle/shading.hpp"
#include "facet_oracle/surface_material.hpp"
#include "facet_oracle/texture_sampling.hpp"

namespace facet::oracle {
namespace {

using facet::TextureFilter;
using facet::TextureWrap;

std::shared_ptr<facet::TextureImage> image(int width, int height, std::vector<std::uint8_t> rgba) {
  auto out = std::make_shared<facet::TextureImage>();
  out->name = "test";
  out->width = width;
  out->height = height;
  out->rgba = std::move(rgba);
  return out;
}

// A grey image: every channel of texel i is values[i] (alpha too).
std::shared_ptr<facet::TextureImage> greyImage(int width, int height,
                                               const std::vector<int>& values) {
  std::vector<std::uint8_t> rgba;
  for (const int v : values) {
    for (int c = 0; c < 4; ++c) rgba.push_back(static_cast<std::uint8_t>(v));
  }
  return image(width, height, std::move(rgba));
}

facet::TextureSampler sampler(TextureFilter filter, TextureWrap wrap = TextureWrap::Repeat) {
  facet::TextureSampler s;
  s.magFilter = s.minFilter = s.mipFilter = filter;
  s.wrapU = s.wrapV = wrap;
  return s;
}

facet::TextureBinding binding(std::shared_ptr<facet::TextureImage> img,
                              const facet::TextureSampler& s) {
  facet::TextureBinding b;
  b.image = std::move(img);
  b.sampler = s;
  return b;
}

// --- Sampling --------------------------------------------------------------------------------

TEST(OracleTexture, WrapModesAtMinusOneWidthAndTwiceWidth) {
  const int w = 4;
  EXPECT_EQ(wrapTexelIndex(TextureWrap::Repeat, -1, w), 3);
  EXPECT_EQ(wrapTexelIndex(TextureWrap::Repeat, w, w), 0);
  EXPECT_EQ(wrapTexelIndex(TextureWrap::Repeat, 2 * w, w), 0);
  EXPECT_EQ(wrapTexelIndex(TextureWrap::ClampToEdge, -1, w), 0);
  EXPECT_EQ(wrapTexelIndex(TextureWrap::ClampToEdge, w, w), 3);
  EXPECT_EQ(wrapTexelIndex(TextureWrap::ClampToEdge, 2 * w, w), 3);
  EXPECT_EQ(wrapTexelIndex(TextureWrap::MirroredRepeat, -1, w), 0);
  EXPECT_EQ(wrapTexelIndex(TextureWrap::MirroredRepeat, w, w), 3);
  EXPECT_EQ(wrapTexelIndex(TextureWrap::MirroredRepeat, 2 * w, w), 0);
  EXPECT_EQ(wrapTexelIndex(TextureWrap::MirroredRepeat, w + 1, w), 2);
  EXPECT_EQ(wrapTexelIndex(TextureWrap::MirroredRepeat, -w - 1, w), 3);
}

TEST(OracleTexture, NearestReadsTheTexelUnderTheCoordinateAndWrapsOutside) {
  const MipChain chain = buildMipChain(*greyImage(4, 1, {0, 51, 102, 153}), false);
  const MipLevel& level = chain.levels[0];
  const auto at = [&](double u, TextureWrap wrap) {
    return filterLevel(level, sampler(TextureFilter::Nearest, wrap), TextureFilter::Nearest,
                       {u, 0.5})
        .r;
  };
  EXPECT_DOUBLE_EQ(at(0.3, TextureWrap::Repeat), 51.0 / 255.0);    // floor(1.2) = 1
  EXPECT_DOUBLE_EQ(at(0.25, TextureWrap::Repeat), 51.0 / 255.0);   // a texel's left edge is in
  EXPECT_DOUBLE_EQ(at(-0.1, TextureWrap::Repeat), 153.0 / 255.0);  // index -1
  EXPECT_DOUBLE_EQ(at(-0.1, TextureWrap::ClampToEdge), 0.0);
  EXPECT_DOUBLE_EQ(at(-0.1, TextureWrap::MirroredRepeat), 0.0);
  EXPECT_DOUBLE_EQ(at(1.1, TextureWrap::Repeat), 0.0);  // index 4
  EXPECT_DOUBLE_EQ(at(1.1, TextureWrap::ClampToEdge), 153.0 / 255.0);
  EXPECT_DOUBLE_EQ(at(1.1, TextureWrap::MirroredRepeat), 153.0 / 255.0);
}

TEST(OracleTexture, LinearBlendsTheFourTexelsAroundTheShiftedCoordinate) {
  const MipChain row = buildMipChain(*greyImage(4, 1, {0, 51, 102, 153}), false);
  const auto at = [&](double u, TextureWrap wrap) {
    return filterLevel(row.levels[0], sampler(TextureFilter::Linear, wrap), TextureFilter::Linear,
                       {u, 0.5})
        .r;
  };
  EXPECT_NEAR(at(0.375, TextureWrap::Repeat), 51.0 / 255.0, 1e-15);  // a texel centre
  EXPECT_NEAR(at(0.25, TextureWrap::Repeat), 25.5 / 255.0, 1e-15);   // half way 0 -> 1
  EXPECT_NEAR(at(0.3125, TextureWrap::Repeat), (0.25 * 0 + 0.75 * 51) / 255.0, 1e-15);
  // Left of texel 0's centre the other neighbour is index -1.
  EXPECT_NEAR(at(0.0, TextureWrap::Repeat), 76.5 / 255.0, 1e-15);  // (153 + 0) / 2
  EXPECT_NEAR(at(0.0, TextureWrap::ClampToEdge), 0.0, 1e-15);
  EXPECT_NEAR(at(0.0, TextureWrap::MirroredRepeat), 0.0, 1e-15);

  // In two dimensions: 2 x 2 texels 0, 100 / 200, 40. At (0.5, 0.25) the shifted coordinate is
  // (0.5, 0): half and half across, the top row only; at (0.5, 0.5) all four equally.
  const MipChain square = buildMipChain(*greyImage(2, 2, {0, 100, 200, 40}), false);
  const double v =
      filterLevel(square.levels[0], sampler(TextureFilter::Linear, TextureWrap::ClampToEdge),
                  TextureFilter::Linear, {0.5, 0.25})
          .r;
  EXPECT_NEAR(v, (0.5 * 0 + 0.5 * 100) / 255.0, 1e-15);
  const double v2 =
      filterLevel(square.levels[0], sampler(TextureFilter::Linear, TextureWrap::ClampToEdge),
                  TextureFilter::Linear, {0.5, 0.5})
          .r;
  EXPECT_NEAR(v2, (0 + 100 + 200 + 40) / 4.0 / 255.0, 1e-15);
}

TEST(OracleTexture, SrgbTexelsAreDecodedBeforeTheyAreFiltered) {
  // Black and white, sampled half way between their centres: the mean of the linear values
  // 0 and 1 is 0.5, where filtering the encoded values would give decode(0.5) = 0.214.
  const auto img = greyImage(2, 1, {0, 255});
  const facet::TextureBinding b =
      binding(img, sampler(TextureFilter::Linear, TextureWrap::ClampToEdge));
  const glm::dvec4 colour = sampleTexture(b, {0.5, 0.5}, {0.0, 0.0}, {0.0, 0.0}, true);
  EXPECT_NEAR(colour.r, 0.5, 1e-12);
  EXPECT_NEAR(colour.a, 0.5, 1e-12);  // alpha is never sRGB
  const glm::dvec4 data = sampleTexture(b, {0.5, 0.5}, {0.0, 0.0}, {0.0, 0.0}, false);
  EXPECT_NEAR(data.r, 0.5, 1e-12);
  // A mid-grey byte: decoded for colour, value / 255 for data.
  const auto grey = greyImage(1, 1, {128});
  const facet::TextureBinding g = binding(grey, sampler(TextureFilter::Nearest));
  EXPECT_NEAR(sampleTexture(g, {0.5, 0.5}, {}, {}, true).r, srgbDecode(128.0 / 255.0), 1e-15);
  EXPECT_NEAR(sampleTexture(g, {0.5, 0.5}, {}, {}, true).r, 0.2158605, 1e-6);
  EXPECT_NEAR(sampleTexture(g, {0.5, 0.5}, {}, {}, false).r, 128.0 / 255.0, 1e-15);
}

TEST(OracleTexture, MipChainOfAFourByFourImageByHand) {
  // clang-format off
  const auto img = greyImage(4, 4, {  0,  10, 100, 101,
                                     20,  31, 102, 103,
                                    255, 255,   0,   0,
                                    255, 254,   0,   1});
  // clang-format on
  const MipChain data = buildMipChain(*img, false);
  ASSERT_EQ(data.levels.size(), 3u);
  EXPECT_EQ(data.levels[1].width, 2);
  EXPECT_EQ(data.levels[1].height, 2);
  EXPECT_EQ(data.levels[2].width, 1);
  // Means of bytes, half up: (0+10+20+31)/4 = 15.25 -> 15; (100+101+102+103)/4 = 101.5 -> 102;
  // (255+255+255+254)/4 = 254.75 -> 255; (0+0+0+1)/4 = 0.25 -> 0.
  EXPECT_EQ(data.levels[1].rgba8[0], 15);
  EXPECT_EQ(data.levels[1].rgba8[4], 102);
  EXPECT_EQ(data.levels[1].rgba8[8], 255);
  EXPECT_EQ(data.levels[1].rgba8[12], 0);
  // Level 2 from level 1's stored bytes: (15 + 102 + 255 + 0) / 4 = 93.
  EXPECT_EQ(data.levels[2].rgba8[0], 93);
  EXPECT_DOUBLE_EQ(data.levels[2].texels[0].r, 93.0 / 255.0);

  // As colour: averaged in linear values. Black and white average to linear 0.5, sRGB 188.
  const MipChain colour = buildMipChain(*greyImage(2, 2, {0, 255, 255, 0}), true);
  ASSERT_EQ(colour.levels.size(), 2u);
  EXPECT_EQ(colour.levels[1].rgba8[0], quantiseUnorm8(srgbEncode(0.5)));
  EXPECT_EQ(colour.levels[1].rgba8[0], 188);
  EXPECT_EQ(colour.levels[1].rgba8[3], 128);  // alpha linear: 127.5 -> 128
  EXPECT_NEAR(colour.levels[1].texels[0].r, srgbDecode(188.0 / 255.0), 1e-15);
}

TEST(OracleTexture, MipChainOfAFiveByThreeImageByHand) {
  // clang-format off
  const auto img = greyImage(5, 3, {  0,   4,   8,  12, 200,
                                     16,  20,  24,  28, 200,
                                    250, 250, 250, 250, 250});
  // clang-format on
  const MipChain chain = buildMipChain(*img, false);
  ASSERT_EQ(chain.levels.size(), 3u);
  // 5 x 3 -> 2 x 1 -> 1 x 1: the last column and row of level 0 fall out.
  EXPECT_EQ(chain.levels[1].width, 2);
  EXPECT_EQ(chain.levels[1].height, 1);
  EXPECT_EQ(chain.levels[2].width, 1);
  EXPECT_EQ(chain.levels[2].height, 1);
  EXPECT_EQ(chain.levels[1].rgba8[0], 10);  // (0 + 4 + 16 + 20) / 4
  EXPECT_EQ(chain.levels[1].rgba8[4], 18);  // (8 + 12 + 24 + 28) / 4
  // 2 x 1 -> 1 x 1: rows 0 and 1 of a one-row level are both row 0 (clamped).
  EXPECT_EQ(chain.levels[2].rgba8[0], 14);  // (10 + 18 + 10 + 18) / 4
}

TEST(OracleTexture, LevelOfDetailIsLog2OfTheLargerFootprint) {
  EXPECT_DOUBLE_EQ(levelOfDetail({4.0 / 64.0, 0.0}, {0.0, 1.0 / 64.0}, 64, 64), 2.0);
  EXPECT_DOUBLE_EQ(levelOfDetail({0.0, 0.0}, {0.0, 8.0 / 32.0}, 64, 32), 3.0);
  EXPECT_DOUBLE_EQ(levelOfDetail({3.0 / 64.0, 4.0 / 64.0}, {0.0, 0.0}, 64, 64), std::log2(5.0));
}

// A chain whose levels hold one distinct grey each (0.1 * (l + 1)), to see which is read.
MipChain markedChain(int size) {
  MipChain chain = buildMipChain(*greyImage(size, size, std::vector<int>(size * size, 0)), false);
  for (std::size_t l = 0; l < chain.levels.size(); ++l) {
    for (glm::dvec4& t : chain.levels[l].texels) t = glm::dvec4(0.1 * static_cast<double>(l + 1));
  }
  return chain;
}

TEST(OracleTexture, MinifiedFourTimesPicksLevelTwo) {
  const MipChain chain = markedChain(64);
  ASSERT_EQ(chain.levels.size(), 7u);
  const glm::dvec2 four(4.0 / 64.0, 0.0);  // 4 texels per pixel
  const glm::dvec2 one(0.0, 1.0 / 64.0);
  for (const TextureFilter mip : {TextureFilter::Nearest, TextureFilter::Linear}) {
    facet::TextureSampler s = sampler(TextureFilter::Linear);
    s.mipFilter = mip;
    EXPECT_NEAR(sampleChain(chain, s, {0.3, 0.6}, four, one).r, 0.3, 1e-12);
  }
  // Between levels: lambda = log2(6) = 2.585: linear blends 2 and 3, nearest takes 3.
  facet::TextureSampler s = sampler(TextureFilter::Linear);
  const glm::dvec2 six(6.0 / 64.0, 0.0);
  const double f = std::log2(6.0) - 2.0;
  EXPECT_NEAR(sampleChain(chain, s, {0.3, 0.6}, six, one).r, 0.3 * (1 - f) + 0.4 * f, 1e-12);
  s.mipFilter = TextureFilter::Nearest;
  EXPECT_NEAR(sampleChain(chain, s, {0.3, 0.6}, six, one).r, 0.4, 1e-12);
  // lambda 2.4: the nearest level is 2 (ceil(2.9) - 1).
  const glm::dvec2 lod24(std::exp2(2.4) / 64.0, 0.0);
  EXPECT_NEAR(sampleChain(chain, s, {0.3, 0.6}, lod24, one).r, 0.3, 1e-12);
  // Magnified: level 0; minified without mipmaps: level 0; beyond the chain: the last level.
  EXPECT_NEAR(sampleChain(chain, s, {0.3, 0.6}, {0.5 / 64.0, 0.0}, one).r, 0.1, 1e-12);
  s.mipmaps = false;
  EXPECT_NEAR(sampleChain(chain, s, {0.3, 0.6}, four, one).r, 0.1, 1e-12);
  s.mipmaps = true;
  EXPECT_NEAR(sampleChain(chain, s, {0.3, 0.6}, {1000.0, 0.0}, one).r, 0.7, 1e-12);
}

TEST(OracleTexture, MagnificationAndMinificationUseTheirOwnFilters) {
  const MipChain chain = buildMipChain(*greyImage(2, 1, {0, 200}), false);
  facet::TextureSampler s;
  s.wrapU = s.wrapV = TextureWrap::ClampToEdge;
  s.magFilter = TextureFilter::Nearest;
  s.minFilter = TextureFilter::Linear;
  s.mipmaps = false;
  const glm::dvec2 magnified(0.1, 0.0), minified(1.0, 0.0), none(0.0);
  EXPECT_NEAR(sampleChain(chain, s, {0.5, 0.5}, magnified, none).r, 200.0 / 255.0, 1e-15);
  EXPECT_NEAR(sampleChain(chain, s, {0.5, 0.5}, minified, none).r, 100.0 / 255.0, 1e-15);
}

TEST(OracleTexture, MipChainsAreCachedPerImageAndUse) {
  const auto img = greyImage(2, 2, {0, 255, 255, 0});
  const auto linear1 = cachedMipChain(img, false);
  const auto linear2 = cachedMipChain(img, false);
  const auto colour = cachedMipChain(img, true);
  EXPECT_EQ(linear1.get(), linear2.get());
  EXPECT_NE(linear1.get(), colour.get());
  EXPECT_EQ(linear1->levels[1].rgba8[0], 128);
  EXPECT_EQ(colour->levels[1].rgba8[0], 188);
}

// --- Texture coordinates -----------------------------------------------------------------------

TEST(OracleTexture, TextureTransformIsOffsetRotationScaleOnAPoint) {
  facet::TextureTransform t;
  t.offset = {0.5f, 0.25f};
  t.rotation = static_cast<float>(std::numbers::pi / 2.0);
  t.scale = {2.0f, 3.0f};
  // S: (1, 1) -> (2, 3); R, rows (cos, sin), (-sin, cos) at 90 degrees: (3, -2); T: (3.5, -1.75).
  const glm::dvec2 uv = transformTexCoord(t, {1.0, 1.0});
  EXPECT_NEAR(uv.x, 3.5, 1e-6);
  EXPECT_NEAR(uv.y, -1.75, 1e-6);
  const glm::dvec2 d = transformTexCoordDerivative(t, {1.0, 0.0});  // no offset
  EXPECT_NEAR(d.x, 0.0, 1e-6);
  EXPECT_NEAR(d.y, -2.0, 1e-6);
  // The engine's own matrix for the same transform agrees (two independent derivations).
  glm::vec3 row0, row1;
  t.rows(row0, row1);
  EXPECT_NEAR(static_cast<double>(glm::dot(row0, glm::vec3(1, 1, 1))), uv.x, 1e-5);
  EXPECT_NEAR(static_cast<double>(glm::dot(row1, glm::vec3(1, 1, 1))), uv.y, 1e-5);
  // Identity and a pure offset.
  EXPECT_EQ(transformTexCoord(facet::TextureTransform{}, {0.3, 0.7}), glm::dvec2(0.3, 0.7));
  facet::TextureTransform offset;
  offset.offset = {0.5f, -1.0f};
  EXPECT_EQ(transformTexCoord(offset, {0.25, 0.25}), glm::dvec2(0.75, -0.75));
}

// --- Material ----------------------------------------------------------------------------------

TEST(OracleTexture, ShininessFromRoughnessAsGltfMdWritesIt) {
  EXPECT_DOUBLE_EQ(gltfShininess(1.0), 0.0);
  EXPECT_DOUBLE_EQ(gltfShininess(0.5), 30.0);
  EXPECT_NEAR(gltfShininess(0.3), 2.0 / 0.0081 - 2.0, 1e-9);
  EXPECT_NEAR(gltfShininess(0.2), 1248.0, 1e-9);
  EXPECT_DOUBLE_EQ(gltfShininess(0.1), kMaxGltfShininess);
  EXPECT_DOUBLE_EQ(gltfShininess(0.0), kMaxGltfShininess);
  EXPECT_DOUBLE_EQ(kMaxGltfShininess, static_cast<double>(facet::kGltfMaxShininess));
  for (const double r : {0.15, 0.3, 0.45, 0.7, 0.9}) {
    const double engine = static_cast<double>(facet::shininessFromRoughness(static_cast<float>(r)));
    EXPECT_NEAR(gltfShininess(static_cast<double>(static_cast<float>(r))), engine,
                1e-6 * std::max(1.0, engine));
  }
}

TEST(OracleTexture, PhongMaterialFromFactorsTexturesAndVertexColour) {
  facet::SurfaceMaterial m;
  m.baseColorFactor = {0.5f, 1.0f, 1.0f, 0.75f};
  m.metallicFactor = 0.5f;
  m.roughnessFactor = 1.0f;
  m.emissiveFactor = {0.25f, 0.5f, 1.0f};
  m.occlusionStrength = 0.5f;
  // Metallic-roughness texel: g (roughness) 0, b (metallic) 1; occlusion texel: r 0.
  m.metallicRoughness = binding(image(1, 1, {0, 0, 255, 255}), sampler(TextureFilter::Nearest));
  m.occlusion = binding(image(1, 1, {0, 0, 0, 255}), sampler(TextureFilter::Nearest));
  SurfaceCoordinates at;
  at.color = {1.0, 0.5, 0.25, 1.0};
  const glm::dvec4 s = surfaceBaseColor(m, at);
  EXPECT_EQ(s, glm::dvec4(0.5, 0.5, 0.25, 0.75));
  const PointMaterial pm = surfacePhongMaterial(m, at, s);
  // metallic 0.5 * 1, roughness 1 * 0; F0 = k_s = mix(0.04, s, 0.5); k_d = s (1 - 0.5) (1 - F0);
  // k_a = k_d, with the occlusion 1 + 0.5 (0 - 1) = 0.5 and roughness 0 in the glTF lobe.
  const glm::dvec3 f0(0.02 + 0.25, 0.02 + 0.25, 0.02 + 0.125);
  EXPECT_EQ(pm.specular, f0);
  const glm::dvec3 kd = glm::dvec3(0.25, 0.25, 0.125) * (glm::dvec3(1.0) - f0);
  EXPECT_NEAR(pm.diffuse.r, kd.r, 1e-12);
  EXPECT_NEAR(pm.diffuse.b, kd.b, 1e-12);
  EXPECT_EQ(pm.ambient, pm.diffuse);
  ASSERT_TRUE(pm.gltf.has_value());
  EXPECT_EQ(pm.gltf->occlusion, 0.5);
  EXPECT_EQ(pm.gltf->roughness, 0.0);
  EXPECT_EQ(pm.emission, glm::dvec3(0.25, 0.5, 1.0));
  EXPECT_EQ(pm.shininess, kMaxGltfShininess);
  EXPECT_EQ(pm.alpha, 1.0);  // OPAQUE
  m.alphaMode = facet::AlphaMode::Blend;
  EXPECT_EQ(surfacePhongMaterial(m, at, s).alpha, 0.75);
  m.alphaMode = facet::AlphaMode::Mask;
  m.alphaCutoff = 0.8f;
  EXPECT_FALSE(surfaceAlpha(m, s.a).has_value());
  m.alphaCutoff = 0.75f;
  EXPECT_EQ(surfaceAlpha(m, s.a).value_or(-1.0), 1.0);  // at the cut-off: kept
}

TEST(OracleTexture, NormalMappingWithAHandComputedTangentFrame) {
  const glm::dvec3 n(0.0, 0.0, 2.0);  // any length: normalised first
  // T = +X, w = +1: B = N x T = +Y.
  glm::dvec3 out = perturbNormal(n, {1.0, 0.0, 0.0, 1.0}, {0.6, 0.0, 0.8});
  EXPECT_NEAR(glm::distance(out, glm::dvec3(0.6, 0.0, 0.8)), 0.0, 1e-15);
  out = perturbNormal(n, {1.0, 0.0, 0.0, 1.0}, {0.0, 0.6, 0.8});
  EXPECT_NEAR(glm::distance(out, glm::dvec3(0.0, 0.6, 0.8)), 0.0, 1e-15);
  // w = -1 flips B.
  out = perturbNormal(n, {1.0, 0.0, 0.0, -1.0}, {0.0, 0.6, 0.8});
  EXPECT_NEAR(glm::distance(out, glm::dvec3(0.0, -0.6, 0.8)), 0.0, 1e-15);
  // A tangent with a component along N, and of any length, is made orthogonal and unit first.
  out = perturbNormal(n, {3.0, 0.0, 3.0, 1.0}, {0.6, 0.0, 0.8});
  EXPECT_NEAR(glm::distance(out, glm::dvec3(0.6, 0.0, 0.8)), 0.0, 1e-15);
  // A tangent parallel to N (or zero) leaves N_g.
  EXPECT_EQ(perturbNormal(n, {0.0, 0.0, 5.0, 1.0}, {0.6, 0.0, 0.8}), glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_EQ(perturbNormal(n, {0.0, 0.0, 0.0, 1.0}, {0.6, 0.0, 0.8}), glm::dvec3(0.0, 0.0, 1.0));
  // A zero normal stays zero (ambient and emission only, as without a normal map).
  EXPECT_EQ(perturbNormal(glm::dvec3(0.0), {1.0, 0.0, 0.0, 1.0}, {0.6, 0.0, 0.8}), glm::dvec3(0.0));

  // The tangent-space normal from a texel: 2 rgb - 1, x and y times normalScale.
  facet::SurfaceMaterial m;
  m.normalScale = 0.5f;
  m.normal = binding(image(1, 1, {255, 0, 255, 255}), sampler(TextureFilter::Nearest));
  const glm::dvec3 nt = *surfaceTangentNormal(m, SurfaceCoordinates{});
  EXPECT_EQ(nt, glm::dvec3(0.5, -0.5, 1.0));
  EXPECT_FALSE(surfaceTangentNormal(facet::SurfaceMaterial{}, SurfaceCoordinates{}).has_value());
}

TEST(OracleTexture, SplitLightingSumsToTheEquationAndKeepsEmissionInD) {
  facet::Scene scene;
  facet::Light light;
  light.position = {1.0f, 2.0f, 3.0f, 1.0f};
  light.ambient = {0.1f, 0.2f, 0.3f, 1.0f};
  light.attachment = facet::LightAttachment::Camera;
  scene.lights = {light};
  const std::vector<EyeLight> lights = eyeSpaceLights(scene);
  facet::Material mat;
  mat.specular = {0.5f, 0.5f, 0.5f, 1.0f};
  mat.shininess = 20.0f;
  mat.emission = {0.05f, 0.0f, 0.0f, 1.0f};
  const glm::dvec3 P(0.1, 0.2, -2.0), N(0.0, 0.3, 1.0);
  const glm::dvec4 A(0.02, 0.03, 0.04, 1.0);
  const glm::dvec4 whole = shadeUnclamped(P, N, mat, lights, A);
  const SplitLighting split = shadeSplit(P, N, pointMaterial(mat), lights, A);
  EXPECT_NEAR(glm::distance(split.diffuse + split.specular, glm::dvec3(whole)), 0.0, 1e-14);
  PointMaterial noSpecular = pointMaterial(mat);
  noSpecular.specular = glm::dvec3(0.0);
  EXPECT_EQ(shadeSplit(P, N, noSpecular, lights, A).specular, glm::dvec3(0.0));
  EXPECT_NEAR(glm::distance(shadeSplit(P, N, noSpecular, lights, A).diffuse,
                            glm::dvec3(shadeUnclamped(P, N, noSpecular, lights, A))),
              0.0, 1e-14);
}

TEST(OracleTexture, GouraudAndFlatModulateDAndSPerFragment) {
  facet::SurfaceMaterial m;
  m.baseColorFactor = {0.8f, 0.8f, 0.8f, 0.5f};
  m.metallicFactor = 0.25f;
  m.emissiveFactor = {0.1f, 0.0f, 0.0f};
  m.baseColor = binding(image(1, 1, {255, 255, 255, 255}), sampler(TextureFilter::Nearest));
  SurfaceCoordinates at;
  at.color = {0.5, 1.0, 0.0, 0.5};
  const SplitLighting ds{{0.4, 0.4, 0.4}, {0.2, 0.2, 0.2}};
  // c = (0.5, 1, 0, 0.5); rgb = D c + S mix(1, c, 0.25) + e; alpha 1 for OPAQUE.
  const glm::dvec4 out = *surfaceSplitColor(m, ds, at);
  EXPECT_NEAR(out.r, 0.4 * 0.5 + 0.2 * (0.75 + 0.25 * 0.5) + 0.1, 1e-7);
  EXPECT_NEAR(out.g, 0.4 * 1.0 + 0.2 * 1.0, 1e-7);
  EXPECT_NEAR(out.b, 0.2 * 0.75, 1e-7);
  EXPECT_EQ(out.a, 1.0);
  m.alphaMode = facet::AlphaMode::Blend;
  EXPECT_NEAR(surfaceSplitColor(m, ds, at)->a, 0.25, 1e-7);  // baseColorFactor.a c.a
  m.alphaMode = facet::AlphaMode::Mask;
  EXPECT_FALSE(surfaceSplitColor(m, ds, at).has_value());  // 0.25 < 0.5
  // The lighting material: factors only, k_e = 0.
  const PointMaterial f = surfaceFactorMaterial(m);
  const double f0r = 0.04 * 0.75 + 0.8 * 0.25;
  EXPECT_NEAR(f.diffuse.r, 0.8 * 0.75 * (1.0 - f0r), 1e-7);
  EXPECT_EQ(f.ambient, f.diffuse);
  EXPECT_NEAR(f.specular.r, f0r, 1e-7);
  EXPECT_EQ(f.emission, glm::dvec3(0.0));
  EXPECT_EQ(f.shininess, 0.0);  // roughness 1
}

// --- Through renderReference -------------------------------------------------------------------

// A square facing the camera, [-h, h]^2 at depth z, texture coordinates (0, 0) at its top-left
// corner and (1, 1) at its bottom-right.
std::shared_ptr<facet::Mesh> square(float h, float z) {
  auto mesh = std::make_shared<facet::Mesh>();
  mesh->positions = {{-h, -h, z}, {h, -h, z}, {h, h, z}, {-h, h, z}};
  mesh->normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
  mesh->texcoords0 = {{0.0f, 1.0f}, {1.0f, 1.0f}, {1.0f, 0.0f}, {0.0f, 0.0f}};
  mesh->indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

// An orthographic camera that maps [-1, 1]^2 onto the whole image; no lights.
facet::Scene orthographicScene() {
  facet::Scene scene;
  scene.camera.projection = facet::Camera::Projection::Orthographic;
  scene.camera.orthoHeight = 2.0f;
  scene.camera.position = {0.0f, 0.0f, 3.0f};
  scene.background = {0.0f, 0.0f, 1.0f, 1.0f};
  return scene;
}

facet::Object texturedObject(std::shared_ptr<facet::Mesh> mesh,
                             std::shared_ptr<const facet::SurfaceMaterial> surface) {
  facet::Object object;
  object.shape.kind = facet::ShapeKind::Mesh;
  object.mesh = std::move(mesh);
  object.material.surface = std::move(surface);
  return object;
}

// Emission only (no lights, no ambient): each pixel is emissiveFactor * t_emissive.
std::shared_ptr<facet::SurfaceMaterial> emissiveSurface(glm::vec3 factor) {
  auto m = std::make_shared<facet::SurfaceMaterial>();
  m->baseColorFactor = {0.0f, 0.0f, 0.0f, 1.0f};
  m->metallicFactor = 0.0f;
  m->emissiveFactor = factor;
  return m;
}

TEST(OracleTexture, RenderedSquareMinifiedFourTimesShowsLevelTwo) {
  // 64 x 64 texels of 4 x 4 black and white blocks, on 16 x 16 pixels: level 2 is a
  // one-texel checkerboard whose texel centres are the pixel centres; level 1 or 3 would blur.
  std::vector<int> texels;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) texels.push_back(((x / 4 + y / 4) % 2) != 0 ? 255 : 0);
  }
  auto surface = emissiveSurface({1.0f, 1.0f, 1.0f});
  surface->emissive = binding(greyImage(64, 64, texels), sampler(TextureFilter::Linear));
  facet::Scene scene = orthographicScene();
  scene.objects.push_back(texturedObject(square(1.0f, 0.0f), surface));
  for (const facet::ShadingMethod method :
       {facet::ShadingMethod::Phong, facet::ShadingMethod::Gouraud, facet::ShadingMethod::Flat}) {
    const ReferenceImage img = renderReference(scene, 16, 16, method, facet::OutputFormat::Rgba32F);
    for (int y = 0; y < 16; ++y) {
      for (int x = 0; x < 16; ++x) {
        const double expected = ((x + y) % 2) != 0 ? 1.0 : 0.0;
        ASSERT_NEAR(img.color[img.index(x, y)].r, expected, 1e-9)
            << facet::toString(method) << " at " << x << ", " << y;
      }
    }
  }
}

TEST(OracleTexture, MaskDiscardsBelowTheCutoffAndShowsWhatIsBehind) {
  facet::Scene scene = orthographicScene();
  facet::Object back;
  back.shape.kind = facet::ShapeKind::Mesh;
  back.mesh = square(1.0f, -1.0f);
  back.material.diffuse = {0.0f, 0.0f, 0.0f, 1.0f};
  back.material.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  back.material.emission = {0.0f, 1.0f, 0.0f, 1.0f};
  scene.objects.push_back(back);
  // Alpha 1 in the left texel, 0 in the right; nearest: the left half of the square stays.
  auto surface = emissiveSurface({1.0f, 0.0f, 0.0f});
  surface->baseColorFactor = {0.0f, 0.0f, 0.0f, 1.0f};
  surface->baseColor = binding(image(2, 1, {0, 0, 0, 255, 0, 0, 0, 0}),
                               sampler(TextureFilter::Nearest, TextureWrap::ClampToEdge));
  surface->alphaMode = facet::AlphaMode::Mask;
  scene.objects.push_back(texturedObject(square(1.0f, 0.0f), surface));
  const ReferenceImage img =
      renderReference(scene, 8, 8, facet::ShadingMethod::Phong, facet::OutputFormat::Rgba32F);
  for (int x = 0; x < 8; ++x) {
    const std::size_t p = img.index(x, 4);
    if (x < 4) {
      EXPECT_EQ(img.color[p], glm::dvec4(1.0, 0.0, 0.0, 1.0)) << x;
      EXPECT_EQ(img.objectId[p], 1) << x;
    } else {
      EXPECT_EQ(img.color[p], glm::dvec4(0.0, 1.0, 0.0, 1.0)) << x;
      EXPECT_EQ(img.objectId[p], 0) << x;
    }
    EXPECT_EQ(img.nearAlphaCutoff[p], 0) << x;  // alphas 0 and 1 are far from 0.5
  }
  // A cut-off at the texel's alpha is flagged as a pixel the GPU may decide either way.
  auto nearCut = std::make_shared<facet::SurfaceMaterial>(*surface);
  nearCut->alphaCutoff = 1.0f;
  scene.objects[1].material.surface = nearCut;
  const ReferenceImage flagged =
      renderReference(scene, 8, 8, facet::ShadingMethod::Phong, facet::OutputFormat::Rgba32F);
  EXPECT_EQ(flagged.nearAlphaCutoff[flagged.index(1, 4)], 1);
  EXPECT_EQ(flagged.nearAlphaCutoff[flagged.index(6, 4)], 0);
}

TEST(OracleTexture, BlendUsesTheBaseColourAlphaInTheTranslucentPass) {
  facet::Scene scene = orthographicScene();
  auto surface = emissiveSurface({1.0f, 0.0f, 0.0f});
  surface->baseColorFactor = {0.0f, 0.0f, 0.0f, 0.25f};
  surface->alphaMode = facet::AlphaMode::Blend;
  // Listed first, drawn last: BLEND makes the object translucent.
  scene.objects.push_back(texturedObject(square(1.0f, 0.0f), surface));
  facet::Object back;
  back.shape.kind = facet::ShapeKind::Mesh;
  back.mesh = square(1.0f, -1.0f);
  back.material.diffuse = {0.0f, 0.0f, 0.0f, 1.0f};
  back.material.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  back.material.emission = {0.0f, 1.0f, 0.0f, 1.0f};
  scene.objects.push_back(back);
  ASSERT_TRUE(scene.objects[0].translucent());
  for (const facet::ShadingMethod method :
       {facet::ShadingMethod::Phong, facet::ShadingMethod::Gouraud, facet::ShadingMethod::Flat}) {
    const ReferenceImage img = renderReference(scene, 4, 4, method, facet::OutputFormat::Rgba32F);
    const glm::dvec4 c = img.color[img.index(2, 2)];
    EXPECT_NEAR(glm::distance(c, glm::dvec4(0.25, 0.75, 0.0, 1.0)), 0.0, 1e-7)
        << facet::toString(method);
    EXPECT_EQ(img.objectId[img.index(2, 2)], 1);  // the opaque surface behind
  }
}

TEST(OracleTexture, VertexColourIsInterpolatedPerspectiveCorrect) {
  // Lit head-on by a white directional light with no specular and roughness 1: the pixel is
  // k_d = COLOR_0 (1 - F0) (metallic 0, base factor 1, F0 = 0.04).
  const double kd = 0.96;
  const auto lit = [](facet::Scene scene) {
    facet::Light light;
    light.position = {0.0f, 0.0f, 1.0f, 0.0f};
    light.specular = {0.0f, 0.0f, 0.0f, 1.0f};
    light.attachment = facet::LightAttachment::Camera;
    scene.lights = {light};
    return scene;
  };
  auto mesh = square(1.0f, 0.0f);
  mesh->colors = {{1, 0, 0, 1}, {0, 0, 1, 1}, {0, 0, 1, 1}, {1, 0, 0, 1}};  // red left, blue right
  auto surface = std::make_shared<facet::SurfaceMaterial>();
  surface->metallicFactor = 0.0f;
  facet::Scene scene = lit(orthographicScene());
  scene.objects.push_back(texturedObject(mesh, surface));
  const int w = 16;
  for (const facet::ShadingMethod method :
       {facet::ShadingMethod::Phong, facet::ShadingMethod::Gouraud, facet::ShadingMethod::Flat}) {
    const ReferenceImage img = renderReference(scene, w, w, method, facet::OutputFormat::Rgba32F);
    for (int x = 0; x < w; ++x) {
      const double u = (x + 0.5) / w;  // orthographic: linear in the screen
      const glm::dvec4 c = img.color[img.index(x, 7)];
      EXPECT_NEAR(c.r, kd * (1.0 - u), 1e-7) << facet::toString(method) << " x " << x;
      EXPECT_NEAR(c.b, kd * u, 1e-7) << facet::toString(method) << " x " << x;
    }
  }

  // In perspective, along a square receding in depth: the colour follows the surface, not the
  // screen. A point at parameter t along the square (near edge red, far edge blue) has blue = t.
  facet::Scene persp = lit(facet::Scene{});
  persp.camera.position = {0.0f, 0.0f, 0.0f};
  persp.camera.target = {0.0f, 0.0f, -1.0f};
  auto floor = std::make_shared<facet::Mesh>();
  floor->positions = {{-1, -1, -1}, {1, -1, -1}, {1, -1, -5}, {-1, -1, -5}};
  floor->normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));  // lit head-on whatever the geometry
  floor->colors = {{1, 0, 0, 1}, {1, 0, 0, 1}, {0, 0, 1, 1}, {0, 0, 1, 1}};
  floor->indices = {0, 1, 2, 0, 2, 3};
  persp.objects.push_back(texturedObject(floor, surface));
  const int size = 64;
  const ReferenceImage img =
      renderReference(persp, size, size, facet::ShadingMethod::Phong, facet::OutputFormat::Rgba32F);
  const double f = 1.0 / std::tan(22.5 * std::numbers::pi / 180.0);  // fovY 45
  int checked = 0;
  for (int y = size / 2; y < size; ++y) {
    const std::size_t p = img.index(size / 2, y);
    if (img.objectId[p] != 0 || img.nearEdge[p]) continue;
    // The eye ray through the pixel centre meets y = -1 at depth d: y_ndc = f (-1) / d.
    const double yNdc = 1.0 - 2.0 * (y + 0.5) / size;
    const double depth = f / -yNdc;  // distance along -Z
    const double t = (depth - 1.0) / 4.0;
    // The rasterizer snaps the vertices to 1/256 pixel, which moves t by up to about 1e-4 here;
    // interpolating linearly in the screen instead would be off by more than 0.1.
    EXPECT_NEAR(img.color[p].b, kd * t, 2e-4) << y;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(OracleTexture, GouraudVertexClampClampsDAndSAtEachVertex) {
  // D = 3 at every vertex (a light of diffuse 3 head-on), c = COLOR_0 = 0.5: clamped per
  // fragment the pixel is clamp(3 * 0.5) = 1; with GouraudClamp::Vertex D is clamped to 1
  // before it is interpolated and modulated, giving 0.5.
  auto mesh = square(1.0f, 0.0f);
  mesh->colors.assign(4, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  auto surface = std::make_shared<facet::SurfaceMaterial>();
  surface->metallicFactor = 0.0f;
  facet::Scene scene = orthographicScene();
  facet::Light light;
  light.position = {0.0f, 0.0f, 1.0f, 0.0f};
  light.diffuse = {3.0f, 3.0f, 3.0f, 1.0f};
  light.specular = {0.0f, 0.0f, 0.0f, 1.0f};
  light.attachment = facet::LightAttachment::Camera;
  scene.lights = {light};
  scene.objects.push_back(texturedObject(mesh, surface));
  ReferenceImage img =
      renderReference(scene, 4, 4, facet::ShadingMethod::Gouraud, facet::OutputFormat::Rgba32F);
  EXPECT_NEAR(img.color[img.index(1, 1)].r, 1.0, 1e-12);
  scene.gouraudClamp = facet::GouraudClamp::Vertex;
  img = renderReference(scene, 4, 4, facet::ShadingMethod::Gouraud, facet::OutputFormat::Rgba32F);
  EXPECT_NEAR(img.color[img.index(1, 1)].r, 0.5, 1e-12);
}

TEST(OracleTexture, NormalMapTiltsTheShadingNormalThroughTheTangentFrame) {
  // A normal texel (255, 128, 255) is n_t ~ (1, 0, 1): with T = +X the normal leans 45 degrees
  // toward +X; a light from +X then gives cos 45 where the flat normal would give 0.
  auto mesh = square(1.0f, 0.0f);
  mesh->tangents.assign(4, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  auto surface = std::make_shared<facet::SurfaceMaterial>();
  surface->metallicFactor = 0.0f;
  surface->normal = binding(image(1, 1, {255, 128, 255, 255}), sampler(TextureFilter::Nearest));
  facet::Scene scene = orthographicScene();
  facet::Light light;
  light.position = {1.0f, 0.0f, 0.0f, 0.0f};
  light.specular = {0.0f, 0.0f, 0.0f, 1.0f};
  light.attachment = facet::LightAttachment::Camera;
  scene.lights = {light};
  scene.objects.push_back(texturedObject(mesh, surface));
  const glm::dvec3 nt(1.0, 2.0 * 128.0 / 255.0 - 1.0, 1.0);
  const double kd = 0.96;  // base 1 (1 - F0), F0 = 0.04
  const double expected = kd * nt.x / glm::length(nt);
  ReferenceImage img =
      renderReference(scene, 8, 8, facet::ShadingMethod::Phong, facet::OutputFormat::Rgba32F);
  EXPECT_NEAR(img.color[img.index(3, 3)].r, expected, 1e-12);
  // Rotated about the view axis by 90 degrees, the tangent (T = +Y in eye space, B = N x T =
  // -X) and the lean follow the object: lit from +Y as it was from +X, barely from +X.
  scene.objects[0].model = glm::mat4(glm::vec4(0, 1, 0, 0), glm::vec4(-1, 0, 0, 0),
                                     glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1));
  scene.lights[0].position = {0.0f, 1.0f, 0.0f, 0.0f};
  img = renderReference(scene, 8, 8, facet::ShadingMethod::Phong, facet::OutputFormat::Rgba32F);
  EXPECT_NEAR(img.color[img.index(3, 3)].r, expected, 1e-12);
  scene.lights[0].position = {-1.0f, 0.0f, 0.0f, 0.0f};
  img = renderReference(scene, 8, 8, facet::ShadingMethod::Phong, facet::OutputFormat::Rgba32F);
  EXPECT_NEAR(img.color[img.index(3, 3)].r, kd * nt.y / glm::length(nt), 1e-12);  // B n_t.y . -X
  scene.lights[0].position = {1.0f, 0.0f, 0.0f, 0.0f};
  // Without tangents the map cannot be applied: the flat normal, unlit by a light from +X.
  scene.objects[0].model = glm::mat4(1.0f);
  mesh->tangents.clear();
  img = renderReference(scene, 8, 8, facet::ShadingMethod::Phong, facet::OutputFormat::Rgba32F);
  EXPECT_NEAR(img.color[img.index(3, 3)].r, 0.0, 1e-12);
}

TEST(OracleTexture, ASceneWithoutSurfacesIgnoresTheMeshesSurfaceAttributes) {
  // The lecture path: the same meshes with texture coordinates, colours and tangents added,
  // and no SurfaceMaterial, render byte for byte (and value for value) as without them.
  facet::Scene plain;
  plain.camera.position = {0.4f, 0.8f, 3.5f};
  facet::Light light;
  light.position = {2.0f, 3.0f, 2.0f, 1.0f};
  light.ambient = {0.2f, 0.2f, 0.2f, 1.0f};
  plain.lights = {light};
  facet::Object sphere;
  sphere.shape.kind = facet::ShapeKind::Sphere;
  sphere.shape.segments = 16;
  sphere.shape.rings = 8;
  sphere.mesh = facet::buildMesh(sphere.shape);
  sphere.material.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  sphere.material.shininess = 40.0f;
  sphere.twoSided = true;
  facet::Object glass = sphere;
  glass.model = glm::mat4(glm::vec4(0.5f, 0, 0, 0), glm::vec4(0, 0.5f, 0, 0),
                          glm::vec4(0, 0, 0.5f, 0), glm::vec4(0.6f, 0.2f, 1.2f, 1));
  glass.material.diffuse.a = 0.5f;
  plain.objects = {sphere, glass};

  facet::Scene decorated = plain;
  for (facet::Object& object : decorated.objects) {
    auto mesh = std::make_shared<facet::Mesh>(*object.mesh);
    const std::size_t n = mesh->positions.size();
    mesh->texcoords0.assign(n, glm::vec2(0.25f, 0.5f));
    mesh->texcoords1.assign(n, glm::vec2(0.75f, 0.5f));
    mesh->colors.assign(n, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
    mesh->tangents.assign(n, glm::vec4(1.0f, 0.0f, 0.0f, -1.0f));
    object.mesh = mesh;
  }
  for (const facet::ShadingMethod method :
       {facet::ShadingMethod::Phong, facet::ShadingMethod::Gouraud, facet::ShadingMethod::Flat}) {
    for (const int samples : {1, 4}) {
      const ReferenceImage a =
          renderReference(plain, 48, 40, method, facet::OutputFormat::Rgba8, samples);
      const ReferenceImage b =
          renderReference(decorated, 48, 40, method, facet::OutputFormat::Rgba8, samples);
      EXPECT_EQ(a.rgba8, b.rgba8) << facet::toString(method);
      EXPECT_EQ(a.color, b.color) << facet::toString(method);
      EXPECT_EQ(a.triangleId, b.triangleId);
      EXPECT_EQ(a.nearEdge, b.nearEdge);
      EXPECT_EQ(b.nearAlphaCutoff, std::vector<std::uint8_t>(b.nearEdge.size(), 0));
    }
  }
}

}  // namespace
}  // namespace facet::oracle
