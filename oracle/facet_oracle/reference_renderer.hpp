// The CPU reference rasterizer: renders a facet::Scene the way the contract says a Vulkan
// implementation (lavapipe in particular) does, in double precision, so that tests can compare
// a GPU image pixel by pixel and know which pixels are allowed to differ (near edges).
//
// What it models, in the order a triangle meets it:
//  - ModelView = View * model; clip = Projection * ModelView * position (transforms.hpp);
//  - clipping in homogeneous clip space against the near plane (z >= 0) and w > 0, with
//    Sutherland-Hodgman, attributes interpolated linearly in clip space; also against a guard
//    band about a million pixels outside the image, which keeps sub-pixel coordinates in 64-bit
//    integers and changes no visible pixel;
//  - vertices snapped to 1/256 pixel; coverage of pixel centres by integer edge functions with
//    the top-left rule in y-down framebuffer coordinates; zero-area triangles cover nothing;
//  - facing from the snapped signed area (front = counter-clockwise with y up), then culling;
//  - depth z_ndc interpolated linearly in screen space, discarded outside [0, 1], test LESS
//    against a buffer cleared to 1; attributes interpolated perspective-correct;
//  - Flat / Gouraud / Phong and two-sided lighting as SHADING_MODEL.md and shading.hpp;
//  - textured surfaces (Material::surface) as "Textured surfaces" there and
//    surface_material.hpp, with texture coordinates, COLOR_0 and tangents interpolated like
//    the other attributes and the derivatives for the level of detail taken per pixel
//    (README.md says where a GPU's quads may differ); MASK discards before the depth test;
//  - opaque objects first, then translucent ones back to front (draw_order.hpp), blended
//    src-alpha / one-minus-src-alpha without depth write into a target of the requested format
//    (8-bit targets are read back quantised, as a GPU blend unit reads them).
//
// Limits: the GPU blends 8-bit targets in its own fixed-point arithmetic and computes in float,
// so translucent pixels may differ by a unit in the last place and pixels on edges may differ in
// coverage; compare with a tolerance and mask with nearEdge / nearSilhouette.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "facet/image.hpp"
#include "facet/scene.hpp"
#include "facet_oracle/colour.hpp"
#include "facet_oracle/draw_order.hpp"
#include "facet_oracle/shading.hpp"
#include "facet_oracle/transforms.hpp"

namespace facet::oracle {

struct ReferenceImage {
  int width = 0;
  int height = 0;
  facet::OutputFormat format = facet::OutputFormat::Rgba8;
  // Final shaded and blended value per pixel, linear, before quantisation; row 0 at the top.
  std::vector<glm::dvec4> color;
  // Quantised as the GPU stores it for `format` (see colour.hpp); empty for Rgba32F.
  std::vector<std::uint8_t> rgba8;
  // Front-most opaque covering triangle, (objectIndex << 32) | triangleIndex, -1 for background.
  // Where no opaque surface covers a pixel, the front-most translucent one.
  std::vector<std::int64_t> triangleId;
  std::vector<int> objectId;  // the object of that triangle, -1 for background
  // z_ndc of that triangle's fragment (1 for background): the depth buffer, plus translucent
  // fragments where nothing opaque is.
  std::vector<double> depth;
  // 1 where the 3x3 neighbourhood (the pixel included, clipped to the image) holds more than one
  // triangleId value: every triangle edge and every silhouette against the background.
  std::vector<std::uint8_t> nearEdge;
  // 1 where the 3x3 neighbourhood holds more than one objectId value.
  std::vector<std::uint8_t> nearSilhouette;
  // 1 where another opaque triangle's fragment came within kDepthTieTolerance of the front-most
  // one (coplanar or intersecting surfaces): the GPU's float depth may resolve it either way.
  std::vector<std::uint8_t> nearDepthTie;
  // 1 where the front-most surface, or a fragment discarded in front of it, is an alpha-MASK
  // fragment whose base-colour alpha came within kAlphaCutoffTolerance of its alphaCutoff: the
  // GPU's filtered alpha may fall on the other side of the cut.
  std::vector<std::uint8_t> nearAlphaCutoff;

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
};

// In z_ndc. Far above the error of a float depth buffer and float interpolation (about 1e-7),
// yet a millimetre or so of eye-space depth at typical distances.
inline constexpr double kDepthTieTolerance = 1e-5;
// In alpha. A few units of an 8-bit texel: the GPU filters with a handful of sub-texel bits.
inline constexpr double kAlphaCutoffTolerance = 2.0 / 255.0;

// Renders `scene` at width x height. `methodOverride` replaces every object's method, as
// RenderSettings::method does. Objects with a null mesh are skipped. A mesh whose normals are
// missing (size differs from positions) gets unweighted averaged normals computed here.
// `samples` 4: multisampling as RenderSettings::samples, at the standard 4x sample positions.
ReferenceImage renderReference(const facet::Scene& scene, int width, int height,
                               std::optional<facet::ShadingMethod> methodOverride = {},
                               facet::OutputFormat format = facet::OutputFormat::Rgba8,
                               int samples = 1);

// The Vulkan spec's standard sample locations for 4 samples (VkPhysicalDeviceLimits::
// standardSampleLocations), in 1/256 pixel from the pixel's top-left corner, y down.
inline constexpr glm::i64vec2 kStandardSamplePositions4[4] = {
    {96, 32}, {224, 96}, {32, 160}, {160, 224}};

// The flat-shading normal of an eye-space triangle: cross(e1 - e0, e2 - e0) normalised (oriented
// by its winding, so it faces the eye when the triangle is front-facing), or zero for a
// degenerate triangle.
glm::dvec3 flatNormal(const glm::dvec3& e0, const glm::dvec3& e1, const glm::dvec3& e2);

}  // namespace facet::oracle
