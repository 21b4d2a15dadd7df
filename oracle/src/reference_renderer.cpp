#include "facet_oracle/reference_renderer.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>

#include "facet_oracle/surface_material.hpp"

namespace facet::oracle {

namespace {

constexpr std::int64_t kSubpixelSteps = 256;  // 8 sub-pixel bits, as lavapipe
constexpr std::int64_t kHalfPixel = kSubpixelSteps / 2;
// Vertices are clipped to this many pixels outside the image. It bounds snapped coordinates by
// 2^29, so edge-function products stay below 2^61 in 64-bit integers; the extra clip edges lie
// far outside the image and change no pixel inside it.
constexpr double kGuardBandPixels = 1 << 20;
// The w > 0 plane: only reachable with a zero near distance, where the near plane is w = 0.
constexpr double kMinClipW = 1e-12;

// One polygon vertex through clipping: clip position plus every attribute any method interpolates.
struct ClipVertex {
  glm::dvec4 clip;
  glm::dvec3 eyePosition;
  glm::dvec3 eyeNormal;   // NormalMatrix * vertex normal, not normalised (Phong)
  glm::dvec4 frontColor;  // Gouraud vertex colours: unclamped, or clamped with GouraudClamp::Vertex
  glm::dvec4 backColor;
  // Surface attributes, for objects with a SurfaceMaterial only (zero otherwise).
  std::array<glm::dvec2, 2> texCoord{};
  glm::dvec4 color{1.0};     // COLOR_0
  glm::dvec4 tangent{0.0};   // upper 3x3 of ModelView * xyz, w kept
  SplitLighting frontSplit;  // Gouraud's D and S of a textured side (clamped with Vertex)
  SplitLighting backSplit;
};

SplitLighting mix(const SplitLighting& a, const SplitLighting& b, double t) {
  return {a.diffuse + t * (b.diffuse - a.diffuse), a.specular + t * (b.specular - a.specular)};
}

ClipVertex mix(const ClipVertex& a, const ClipVertex& b, double t) {
  return {a.clip + t * (b.clip - a.clip),
          a.eyePosition + t * (b.eyePosition - a.eyePosition),
          a.eyeNormal + t * (b.eyeNormal - a.eyeNormal),
          a.frontColor + t * (b.frontColor - a.frontColor),
          a.backColor + t * (b.backColor - a.backColor),
          {a.texCoord[0] + t * (b.texCoord[0] - a.texCoord[0]),
           a.texCoord[1] + t * (b.texCoord[1] - a.texCoord[1])},
          a.color + t * (b.color - a.color),
          a.tangent + t * (b.tangent - a.tangent),
          mix(a.frontSplit, b.frontSplit, t),
          mix(a.backSplit, b.backSplit, t)};
}

// A clip plane: a vertex is inside where dot(coefficients, clip) - offset >= 0.
struct ClipPlane {
  glm::dvec4 coefficients;
  double offset = 0.0;
  double distance(const glm::dvec4& clip) const { return glm::dot(coefficients, clip) - offset; }
};

// Sutherland-Hodgman against at most six planes leaves at most 3 + 6 vertices.
constexpr std::size_t kMaxPolygonVertices = 9;
struct Polygon {
  std::array<ClipVertex, kMaxPolygonVertices> vertices;
  std::size_t count = 0;
};

void clipPolygon(Polygon& polygon, const ClipPlane& plane) {
  Polygon out;
  for (std::size_t i = 0; i < polygon.count; ++i) {
    const ClipVertex& a = polygon.vertices[i];
    const ClipVertex& b = polygon.vertices[(i + 1) % polygon.count];
    const double da = plane.distance(a.clip);
    const double db = plane.distance(b.clip);
    if (da >= 0.0) out.vertices[out.count++] = a;
    if ((da >= 0.0) != (db >= 0.0)) {
      ClipVertex v = mix(a, b, da / (da - db));
      // Put the new vertex exactly on the plane when it is a coordinate plane (the near plane
      // z = 0), so rounding cannot push its depth just below 0 and discard it.
      if (plane.offset == 0.0 && plane.coefficients == glm::dvec4(0.0, 0.0, 1.0, 0.0)) {
        v.clip.z = 0.0;
      }
      out.vertices[out.count++] = v;
    }
    assert(out.count <= kMaxPolygonVertices);
  }
  polygon = out;
}

// A vertex after projection: snapped framebuffer position, linear depth, 1 / w.
struct ScreenVertex {
  std::int64_t x = 0;
  std::int64_t y = 0;
  double z = 0.0;
  double invW = 0.0;
};

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

// The top-left rule for an edge a -> b of a triangle with positive area in y-down coordinates
// (clockwise on screen): a top edge runs exactly horizontally to the right, a left edge upwards.
bool isTopLeft(const ScreenVertex& a, const ScreenVertex& b) {
  const std::int64_t dx = b.x - a.x;
  const std::int64_t dy = b.y - a.y;
  return (dy == 0 && dx > 0) || dy < 0;
}

SplitLighting clampSplit(const SplitLighting& split) {
  const auto clamp3 = [](const glm::dvec3& c) {
    return glm::dvec3(clampColor(glm::dvec4(c, 0.0)));
  };
  return {clamp3(split.diffuse), clamp3(split.specular)};
}

glm::dvec3 normalizedOrZero(const glm::dvec3& v) {
  const double len2 = glm::dot(v, v);
  return (len2 > 0.0 && std::isfinite(len2)) ? v / std::sqrt(len2) : glm::dvec3(0.0);
}

// The lecture's rule, for meshes handed over without normals: unweighted sum of unit face normals.
std::vector<glm::dvec3> averagedNormals(const facet::Mesh& mesh) {
  std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    if (i0 >= sums.size() || i1 >= sums.size() || i2 >= sums.size()) continue;
    const glm::dvec3 p0 = toDouble(mesh.positions[i0]);
    const glm::dvec3 n = normalizedOrZero(
        glm::cross(toDouble(mesh.positions[i1]) - p0, toDouble(mesh.positions[i2]) - p0));
    sums[i0] += n;
    sums[i1] += n;
    sums[i2] += n;
  }
  for (glm::dvec3& n : sums) n = normalizedOrZero(n);
  return sums;
}

// What one object's triangles share while they are drawn.
struct ObjectDraw {
  int objectIndex = 0;
  facet::ShadingMethod method = facet::ShadingMethod::Phong;
  const facet::Material* frontMaterial = nullptr;
  const facet::Material* backMaterial = nullptr;  // back faces when two-sided
  bool twoSided = false;
  bool translucent = false;
  facet::CullMode cull = facet::CullMode::None;
  // The surface materials of the two sides (null for a lecture material); textured when either
  // is set, and then the mesh's surface attributes that are present (one per position).
  const facet::SurfaceMaterial* frontSurface = nullptr;
  const facet::SurfaceMaterial* backSurface = nullptr;
  bool textured = false;
  std::array<bool, 2> hasTexCoords{};
  bool hasColors = false;
  bool hasTangents = false;
};

struct TriangleDraw {
  std::int64_t id = 0;
  glm::dvec4 flatFront{0.0};
  glm::dvec4 flatBack{0.0};
  SplitLighting flatFrontSplit;  // Flat's D and S of a textured side
  SplitLighting flatBackSplit;
};

// How the barycentric weights change from one pixel centre to the next (x + 1, y + 1): what
// the derivatives of the texture coordinates are taken from.
struct PixelSteps {
  std::array<double, 3> dx{};
  std::array<double, 3> dy{};
};

class Rasterizer {
 public:
  // `sample`: where in the pixel coverage and depth are evaluated, in 1/256 pixel from its
  // top-left corner (the centre for one sample per pixel); attributes are always evaluated at
  // the pixel centre, as a multisampled draw without sample shading does.
  Rasterizer(const facet::Scene& scene, int width, int height,
             std::optional<facet::ShadingMethod> methodOverride, facet::OutputFormat format,
             glm::i64vec2 sample = {kHalfPixel, kHalfPixel})
      : scene_(scene),
        sample_(sample),
        width_(width),
        height_(height),
        methodOverride_(methodOverride),
        format_(format),
        eightBit_(format != facet::OutputFormat::Rgba32F),
        view_(viewMatrix(scene.camera)),
        projection_(projectionMatrix(scene.camera,
                                     static_cast<double>(width) / static_cast<double>(height))),
        lights_(eyeSpaceLights(scene)),
        globalAmbient_(toDouble(scene.globalAmbient)) {
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    const glm::dvec4 background = toDouble(scene.background);
    const glm::dvec4 clear = eightBit_ ? glm::clamp(background, 0.0, 1.0) : background;
    color_.assign(pixels, clear);
    if (eightBit_) {
      const std::array<std::uint8_t, 4> stored = quantise(clear, format);
      bytes_.resize(pixels);
      std::fill(bytes_.begin(), bytes_.end(), stored);
    }
    depth_.assign(pixels, 1.0);
    triangleId_.assign(pixels, -1);
    depthTie_.assign(pixels, 0);
    translucentDepth_.assign(pixels, 2.0);  // beyond any depth that passes
    translucentId_.assign(pixels, -1);
    alphaCutoff_.assign(pixels, 0);

    const double gx = 1.0 + 2.0 * kGuardBandPixels / static_cast<double>(width);
    const double gy = 1.0 + 2.0 * kGuardBandPixels / static_cast<double>(height);
    planes_ = {{
        {{0.0, 0.0, 1.0, 0.0}, 0.0},        // near: z_clip >= 0
        {{0.0, 0.0, 0.0, 1.0}, kMinClipW},  // w > 0
        {{1.0, 0.0, 0.0, gx}, 0.0},         // guard band, x >= -gx w
        {{-1.0, 0.0, 0.0, gx}, 0.0},        // x <= gx w
        {{0.0, 1.0, 0.0, gy}, 0.0},         // y >= -gy w
        {{0.0, -1.0, 0.0, gy}, 0.0},        // y <= gy w
    }};
  }

  void drawObject(int objectIndex) {
    const facet::Object& object = scene_.objects[static_cast<std::size_t>(objectIndex)];
    const facet::Mesh& mesh = *object.mesh;

    ObjectDraw draw;
    draw.objectIndex = objectIndex;
    draw.method = scene_.methodFor(object, methodOverride_);
    draw.frontMaterial = &object.material;
    draw.backMaterial = object.backMaterial ? &*object.backMaterial : &object.material;
    draw.twoSided = object.twoSided;
    draw.translucent = object.translucent();
    draw.cull = object.cull;
    draw.frontSurface = object.material.surface.get();
    draw.backSurface = draw.twoSided ? draw.backMaterial->surface.get() : draw.frontSurface;
    draw.textured = draw.frontSurface != nullptr || draw.backSurface != nullptr;
    const std::size_t count = mesh.positions.size();
    if (draw.textured) {
      draw.hasTexCoords = {mesh.texcoords0.size() == count, mesh.texcoords1.size() == count};
      draw.hasColors = mesh.colors.size() == count;
      draw.hasTangents = mesh.tangents.size() == count;
    }

    const glm::dmat4 modelView = view_ * toDouble(object.model);
    const glm::dmat3 toEyeNormal = normalMatrix(modelView);
    const bool haveNormals = mesh.normals.size() == mesh.positions.size();
    const std::vector<glm::dvec3> computedNormals =
        haveNormals ? std::vector<glm::dvec3>{} : averagedNormals(mesh);

    std::vector<ClipVertex> vertices(mesh.positions.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      ClipVertex& v = vertices[i];
      const glm::dvec4 eye = modelView * glm::dvec4(toDouble(mesh.positions[i]), 1.0);
      v.eyePosition = glm::dvec3(eye);
      v.clip = projection_ * eye;
      v.eyeNormal = toEyeNormal * (haveNormals ? toDouble(mesh.normals[i]) : computedNormals[i]);
      if (draw.textured) {
        for (std::size_t set = 0; set < 2; ++set) {
          if (!draw.hasTexCoords[set]) continue;
          const std::vector<glm::vec2>& uv = set == 0 ? mesh.texcoords0 : mesh.texcoords1;
          v.texCoord[set] = glm::dvec2(uv[i]);
        }
        if (draw.hasColors) v.color = toDouble(mesh.colors[i]);
        if (draw.hasTangents) {
          // A direction along the surface, carried like a difference of positions.
          const glm::dvec4 t = toDouble(mesh.tangents[i]);
          v.tangent = glm::dvec4(glm::dmat3(modelView) * glm::dvec3(t), t.w);
        }
      }
      if (draw.method == facet::ShadingMethod::Gouraud) {
        // The equation at the vertex; clamped there only with the fixed-function option, else
        // per fragment after the interpolation (SHADING_MODEL.md).
        const bool clampAtVertex = scene_.gouraudClamp == facet::GouraudClamp::Vertex;
        const auto vertexColor = [&](const glm::dvec3& n, const facet::Material& m) {
          const glm::dvec4 c = shadeUnclamped(v.eyePosition, n, m, lights_, globalAmbient_);
          return clampAtVertex ? clampColor(c) : c;
        };
        // A textured side: D and S, each clamped at the vertex with the fixed-function option.
        const auto vertexSplit = [&](const glm::dvec3& n, const facet::SurfaceMaterial& m) {
          SplitLighting split =
              shadeSplit(v.eyePosition, n, surfaceFactorMaterial(m), lights_, globalAmbient_);
          if (clampAtVertex) split = clampSplit(split);
          return split;
        };
        if (draw.frontSurface) {
          v.frontSplit = vertexSplit(v.eyeNormal, *draw.frontSurface);
        } else {
          v.frontColor = vertexColor(v.eyeNormal, *draw.frontMaterial);
        }
        if (!draw.twoSided) {
          v.backColor = v.frontColor;
          v.backSplit = v.frontSplit;
        } else if (draw.backSurface) {
          v.backSplit = vertexSplit(-v.eyeNormal, *draw.backSurface);
        } else {
          v.backColor = vertexColor(-v.eyeNormal, *draw.backMaterial);
        }
      }
    }

    const std::size_t triangles = mesh.indices.size() / 3;
    for (std::size_t t = 0; t < triangles; ++t) {
      const std::uint32_t i0 = mesh.indices[3 * t];
      const std::uint32_t i1 = mesh.indices[3 * t + 1];
      const std::uint32_t i2 = mesh.indices[3 * t + 2];
      if (i0 >= vertices.size() || i1 >= vertices.size() || i2 >= vertices.size()) continue;

      TriangleDraw triangle;
      triangle.id = (static_cast<std::int64_t>(objectIndex) << 32) | static_cast<std::int64_t>(t);
      if (draw.method == facet::ShadingMethod::Flat) {
        const glm::dvec3& e0 = vertices[i0].eyePosition;
        const glm::dvec3& e1 = vertices[i1].eyePosition;
        const glm::dvec3& e2 = vertices[i2].eyePosition;
        const glm::dvec3 n = flatNormal(e0, e1, e2);
        const glm::dvec3 centroid = (e0 + e1 + e2) / 3.0;
        if (draw.frontSurface) {
          triangle.flatFrontSplit = shadeSplit(
              centroid, n, surfaceFactorMaterial(*draw.frontSurface), lights_, globalAmbient_);
        } else {
          triangle.flatFront = shade(centroid, n, *draw.frontMaterial, lights_, globalAmbient_);
        }
        if (!draw.twoSided) {
          triangle.flatBack = triangle.flatFront;
          triangle.flatBackSplit = triangle.flatFrontSplit;
        } else if (draw.backSurface) {
          triangle.flatBackSplit = shadeSplit(
              centroid, -n, surfaceFactorMaterial(*draw.backSurface), lights_, globalAmbient_);
        } else {
          triangle.flatBack = shade(centroid, -n, *draw.backMaterial, lights_, globalAmbient_);
        }
      }
      drawTriangle(draw, triangle, vertices[i0], vertices[i1], vertices[i2]);
    }
  }

  ReferenceImage finish() {
    ReferenceImage image;
    image.width = width_;
    image.height = height_;
    image.format = format_;
    const std::size_t pixels = color_.size();
    image.color = std::move(color_);
    if (eightBit_) {
      image.rgba8.resize(pixels * 4);
      for (std::size_t i = 0; i < pixels; ++i) {
        std::copy(bytes_[i].begin(), bytes_[i].end(),
                  image.rgba8.begin() + static_cast<std::ptrdiff_t>(4 * i));
      }
    }
    image.triangleId = std::move(triangleId_);
    image.depth = std::move(depth_);
    image.objectId.assign(pixels, -1);
    for (std::size_t i = 0; i < pixels; ++i) {
      if (image.triangleId[i] < 0 && translucentId_[i] >= 0) {
        image.triangleId[i] = translucentId_[i];
        image.depth[i] = translucentDepth_[i];
      }
      if (image.triangleId[i] >= 0) image.objectId[i] = static_cast<int>(image.triangleId[i] >> 32);
    }
    image.nearEdge = neighbourhoodDiffers(image.triangleId);
    image.nearSilhouette = neighbourhoodDiffers(image.objectId);
    image.nearDepthTie = std::move(depthTie_);
    image.nearAlphaCutoff = std::move(alphaCutoff_);
    return image;
  }

 private:
  template <typename T>
  std::vector<std::uint8_t> neighbourhoodDiffers(const std::vector<T>& ids) const {
    std::vector<std::uint8_t> out(ids.size(), 0);
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const T centre = ids[pixelIndex(x, y)];
        bool differs = false;
        for (int dy = -1; dy <= 1 && !differs; ++dy) {
          for (int dx = -1; dx <= 1 && !differs; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
            differs = ids[pixelIndex(nx, ny)] != centre;
          }
        }
        out[pixelIndex(x, y)] = differs ? 1 : 0;
      }
    }
    return out;
  }

  std::size_t pixelIndex(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }

  void drawTriangle(const ObjectDraw& draw, const TriangleDraw& triangle, const ClipVertex& a,
                    const ClipVertex& b, const ClipVertex& c) {
    for (const ClipVertex* v : {&a, &b, &c}) {
      for (int k = 0; k < 4; ++k) {
        if (!std::isfinite(v->clip[k])) return;  // only from a broken model matrix
      }
    }
    // Skip triangles wholly outside one plane of the view volume (the far plane and the image
    // sides included: they could only produce discarded fragments).
    const auto allOutside = [&](const glm::dvec4& plane) {
      return glm::dot(plane, a.clip) < 0.0 && glm::dot(plane, b.clip) < 0.0 &&
             glm::dot(plane, c.clip) < 0.0;
    };
    if (allOutside({0.0, 0.0, 1.0, 0.0}) || allOutside({0.0, 0.0, -1.0, 1.0}) ||
        allOutside({1.0, 0.0, 0.0, 1.0}) || allOutside({-1.0, 0.0, 0.0, 1.0}) ||
        allOutside({0.0, 1.0, 0.0, 1.0}) || allOutside({0.0, -1.0, 0.0, 1.0})) {
      return;
    }

    Polygon polygon;
    polygon.vertices[0] = a;
    polygon.vertices[1] = b;
    polygon.vertices[2] = c;
    polygon.count = 3;
    for (const ClipPlane& plane : planes_) {
      const bool needed = plane.distance(a.clip) < 0.0 || plane.distance(b.clip) < 0.0 ||
                          plane.distance(c.clip) < 0.0;
      if (needed) clipPolygon(polygon, plane);
      if (polygon.count < 3) return;
    }

    std::array<ScreenVertex, kMaxPolygonVertices> screen;
    for (std::size_t i = 0; i < polygon.count; ++i) {
      const glm::dvec4& clip = polygon.vertices[i].clip;
      const double invW = 1.0 / clip.w;
      const glm::dvec2 fb = ndcToFramebuffer({clip.x * invW, clip.y * invW}, width_, height_);
      screen[i].x = std::llround(fb.x * static_cast<double>(kSubpixelSteps));
      screen[i].y = std::llround(fb.y * static_cast<double>(kSubpixelSteps));
      screen[i].z = clip.z * invW;
      screen[i].invW = invW;
    }
    // A fan over the clipped (convex) polygon; each piece is set up like a triangle of its own.
    for (std::size_t i = 1; i + 1 < polygon.count; ++i) {
      rasterize(draw, triangle, {screen[0], screen[i], screen[i + 1]},
                {&polygon.vertices[0], &polygon.vertices[i], &polygon.vertices[i + 1]});
    }
  }

  void rasterize(const ObjectDraw& draw, const TriangleDraw& triangle,
                 std::array<ScreenVertex, 3> s, std::array<const ClipVertex*, 3> v) {
    std::int64_t area =
        (s[1].x - s[0].x) * (s[2].y - s[0].y) - (s[2].x - s[0].x) * (s[1].y - s[0].y);
    if (area == 0) return;
    // Counter-clockwise with y up is clockwise in y-down framebuffer coordinates: negative area.
    const bool front = area < 0;
    if ((draw.cull == facet::CullMode::Back && !front) ||
        (draw.cull == facet::CullMode::Front && front)) {
      return;
    }
    if (area < 0) {  // orient positively so that inside means all edge functions >= 0
      std::swap(s[1], s[2]);
      std::swap(v[1], v[2]);
      area = -area;
    }

    // Edge k is opposite vertex k; its edge function at a point is that vertex's weight * area.
    struct Edge {
      std::int64_t value;  // at the current pixel centre
      std::int64_t stepX, stepY;
      std::int64_t bias;  // 0 for top-left edges, -1 otherwise: centres on other edges are out
    };
    const auto minX = std::min({s[0].x, s[1].x, s[2].x});
    const auto maxX = std::max({s[0].x, s[1].x, s[2].x});
    const auto minY = std::min({s[0].y, s[1].y, s[2].y});
    const auto maxY = std::max({s[0].y, s[1].y, s[2].y});
    const int x0 = static_cast<int>(
        std::max<std::int64_t>(0, -floorDiv(-(minX - sample_.x), kSubpixelSteps)));  // ceil
    const int x1 = static_cast<int>(
        std::min<std::int64_t>(width_ - 1, floorDiv(maxX - sample_.x, kSubpixelSteps)));
    const int y0 =
        static_cast<int>(std::max<std::int64_t>(0, -floorDiv(-(minY - sample_.y), kSubpixelSteps)));
    const int y1 = static_cast<int>(
        std::min<std::int64_t>(height_ - 1, floorDiv(maxY - sample_.y, kSubpixelSteps)));
    if (x0 > x1 || y0 > y1) return;

    const std::int64_t startX = x0 * kSubpixelSteps + sample_.x;
    const std::int64_t startY = y0 * kSubpixelSteps + sample_.y;
    // From the sample to the pixel centre, per edge (the edge functions are linear).
    const glm::i64vec2 toCentre = glm::i64vec2(kHalfPixel, kHalfPixel) - sample_;
    std::array<Edge, 3> edges;
    for (int k = 0; k < 3; ++k) {
      const ScreenVertex& from = s[static_cast<std::size_t>((k + 1) % 3)];
      const ScreenVertex& to = s[static_cast<std::size_t>((k + 2) % 3)];
      const std::int64_t dx = to.x - from.x;
      const std::int64_t dy = to.y - from.y;
      edges[static_cast<std::size_t>(k)] = {dx * (startY - from.y) - dy * (startX - from.x),
                                            -dy * kSubpixelSteps, dx * kSubpixelSteps,
                                            isTopLeft(from, to) ? 0 : -1};
    }

    const double invArea = 1.0 / static_cast<double>(area);
    PixelSteps steps;
    for (std::size_t k = 0; k < 3; ++k) {
      steps.dx[k] = static_cast<double>(edges[k].stepX) * invArea;
      steps.dy[k] = static_cast<double>(edges[k].stepY) * invArea;
    }
    for (int y = y0; y <= y1; ++y) {
      std::array<std::int64_t, 3> e = {edges[0].value, edges[1].value, edges[2].value};
      for (int x = x0; x <= x1; ++x) {
        if (e[0] + edges[0].bias >= 0 && e[1] + edges[1].bias >= 0 && e[2] + edges[2].bias >= 0) {
          const std::array<double, 3> lambda = {static_cast<double>(e[0]) * invArea,
                                                static_cast<double>(e[1]) * invArea,
                                                static_cast<double>(e[2]) * invArea};
          std::array<double, 3> centre = lambda;
          if (toCentre != glm::i64vec2(0)) {
            for (std::size_t k = 0; k < 3; ++k) {
              const std::int64_t atCentre = e[k] + (edges[k].stepX / kSubpixelSteps) * toCentre.x +
                                            (edges[k].stepY / kSubpixelSteps) * toCentre.y;
              centre[k] = static_cast<double>(atCentre) * invArea;
            }
          }
          fragment(draw, triangle, front, x, y, s, v, lambda, centre, steps);
        }
        for (std::size_t k = 0; k < 3; ++k) e[k] += edges[k].stepX;
      }
      for (std::size_t k = 0; k < 3; ++k) edges[k].value += edges[k].stepY;
    }
  }

  void fragment(const ObjectDraw& draw, const TriangleDraw& triangle, bool front, int x, int y,
                const std::array<ScreenVertex, 3>& s, const std::array<const ClipVertex*, 3>& v,
                const std::array<double, 3>& lambda, const std::array<double, 3>& centre,
                const PixelSteps& steps) {
    // Depth is linear in screen space, as Vulkan interpolates z_ndc.
    const double z = lambda[0] * s[0].z + lambda[1] * s[1].z + lambda[2] * s[2].z;
    if (!(z >= 0.0 && z <= 1.0)) return;
    const std::size_t p = pixelIndex(x, y);

    const bool useBack = draw.twoSided && !front;
    const facet::SurfaceMaterial* surface = useBack ? draw.backSurface : draw.frontSurface;
    // Perspective-correct weights for the attributes.
    std::array<double, 3> w = {centre[0] * s[0].invW, centre[1] * s[1].invW, centre[2] * s[2].invW};
    const double sum = w[0] + w[1] + w[2];
    for (double& wk : w) wk /= sum;
    SurfaceCoordinates at;
    bool nearCutoff = false;
    if (surface) {
      at = surfaceCoordinates(draw, s, v, centre, w, steps);
      if (surface->alphaMode == facet::AlphaMode::Mask) {
        // The discard comes before the depth test's effects: a discarded fragment is no surface.
        const double a = surfaceBaseColor(*surface, at).a;
        nearCutoff =
            std::abs(a - static_cast<double>(surface->alphaCutoff)) < kAlphaCutoffTolerance;
        if (nearCutoff && z < depth_[p]) alphaCutoff_[p] = 1;
        if (!surfaceAlpha(*surface, a)) return;
      }
    }

    if (!draw.translucent && triangleId_[p] >= 0 && triangleId_[p] != triangle.id) {
      // The flag describes the front-most surface: set by a near miss either way, cleared when a
      // clearly nearer one takes over.
      if (std::abs(z - depth_[p]) < kDepthTieTolerance) {
        depthTie_[p] = 1;
      } else if (z < depth_[p]) {
        depthTie_[p] = 0;
      }
    }
    if (!(z < depth_[p])) return;

    glm::dvec4 color;
    if (surface) {
      color = surfaceColor(draw, triangle, *surface, useBack, v, w, at);
    } else {
      switch (draw.method) {
        case facet::ShadingMethod::Flat:
          color = useBack ? triangle.flatBack : triangle.flatFront;
          break;
        case facet::ShadingMethod::Gouraud:
          color = clampColor(
              useBack
                  ? w[0] * v[0]->backColor + w[1] * v[1]->backColor + w[2] * v[2]->backColor
                  : w[0] * v[0]->frontColor + w[1] * v[1]->frontColor + w[2] * v[2]->frontColor);
          break;
        case facet::ShadingMethod::Phong: {
          const glm::dvec3 P =
              w[0] * v[0]->eyePosition + w[1] * v[1]->eyePosition + w[2] * v[2]->eyePosition;
          const glm::dvec3 N =
              w[0] * v[0]->eyeNormal + w[1] * v[1]->eyeNormal + w[2] * v[2]->eyeNormal;
          color = useBack ? shade(P, -N, *draw.backMaterial, lights_, globalAmbient_)
                          : shade(P, N, *draw.frontMaterial, lights_, globalAmbient_);
          break;
        }
      }
    }

    if (!draw.translucent) {
      depth_[p] = z;
      triangleId_[p] = triangle.id;
      alphaCutoff_[p] = nearCutoff ? 1 : 0;
      store(p, color);
      return;
    }
    if (z < translucentDepth_[p]) {
      translucentDepth_[p] = z;
      translucentId_[p] = triangle.id;
    }
    // src * src.a + dst * (1 - src.a) for colour, src.a + dst.a * (1 - src.a) for alpha, with the
    // destination as the target holds it (an 8-bit target is read back quantised).
    const glm::dvec4 dst = eightBit_ ? dequantise(bytes_[p], format_) : color_[p];
    const double alpha = color.a;
    glm::dvec4 blended(glm::dvec3(color) * alpha + glm::dvec3(dst) * (1.0 - alpha),
                       alpha + dst.a * (1.0 - alpha));
    if (eightBit_) blended = glm::clamp(blended, 0.0, 1.0);
    store(p, blended);
  }

  // The perspective-correct weights for screen-space barycentrics `b`: b_k / w_k, normalised;
  // no value where the point lies beyond the triangle's horizon (sum <= 0), which only an
  // extrapolated point can.
  static std::optional<std::array<double, 3>> perspectiveWeights(
      const std::array<double, 3>& b, const std::array<ScreenVertex, 3>& s) {
    std::array<double, 3> w = {b[0] * s[0].invW, b[1] * s[1].invW, b[2] * s[2].invW};
    const double sum = w[0] + w[1] + w[2];
    if (!(sum > 0.0) || !std::isfinite(sum)) return std::nullopt;
    for (double& wk : w) wk /= sum;
    return w;
  }

  // Both texture-coordinate sets and COLOR_0 at the pixel centre, and the sets' derivatives:
  // the same triangle's perspective-correct coordinates at the centres one pixel right and one
  // down, minus those here (what a 2 x 2 quad wholly inside the triangle gives the GPU). Where
  // the point beyond lies past the triangle's horizon, the pixel on the other side is used.
  SurfaceCoordinates surfaceCoordinates(const ObjectDraw& draw,
                                        const std::array<ScreenVertex, 3>& s,
                                        const std::array<const ClipVertex*, 3>& v,
                                        const std::array<double, 3>& centre,
                                        const std::array<double, 3>& w,
                                        const PixelSteps& steps) const {
    const auto texCoordsAt = [&](const std::array<double, 3>& weights) {
      std::array<glm::dvec2, 2> uv{};
      for (std::size_t set = 0; set < 2; ++set) {
        uv[set] = weights[0] * v[0]->texCoord[set] + weights[1] * v[1]->texCoord[set] +
                  weights[2] * v[2]->texCoord[set];
      }
      return uv;
    };
    const auto derivative = [&](const std::array<double, 3>& step,
                                const std::array<glm::dvec2, 2>& here) {
      std::array<glm::dvec2, 2> d{};
      for (const double direction : {1.0, -1.0}) {
        const std::array<double, 3> b = {centre[0] + direction * step[0],
                                         centre[1] + direction * step[1],
                                         centre[2] + direction * step[2]};
        const std::optional<std::array<double, 3>> weights = perspectiveWeights(b, s);
        if (!weights) continue;
        const std::array<glm::dvec2, 2> there = texCoordsAt(*weights);
        for (std::size_t set = 0; set < 2; ++set) d[set] = direction * (there[set] - here[set]);
        return d;
      }
      return d;
    };

    SurfaceCoordinates at;
    at.uv = texCoordsAt(w);
    at.dUVdx = derivative(steps.dx, at.uv);
    at.dUVdy = derivative(steps.dy, at.uv);
    if (draw.hasColors) at.color = w[0] * v[0]->color + w[1] * v[1]->color + w[2] * v[2]->color;
    return at;
  }

  // The colour of a textured fragment that MASK keeps (SHADING_MODEL.md, "Textured surfaces").
  glm::dvec4 surfaceColor(const ObjectDraw& draw, const TriangleDraw& triangle,
                          const facet::SurfaceMaterial& surface, bool useBack,
                          const std::array<const ClipVertex*, 3>& v, const std::array<double, 3>& w,
                          const SurfaceCoordinates& at) const {
    switch (draw.method) {
      case facet::ShadingMethod::Flat:
        return surfaceSplitColor(surface,
                                 useBack ? triangle.flatBackSplit : triangle.flatFrontSplit, at)
            .value_or(glm::dvec4(0.0));
      case facet::ShadingMethod::Gouraud: {
        const SplitLighting split =
            useBack
                ? SplitLighting{w[0] * v[0]->backSplit.diffuse + w[1] * v[1]->backSplit.diffuse +
                                    w[2] * v[2]->backSplit.diffuse,
                                w[0] * v[0]->backSplit.specular + w[1] * v[1]->backSplit.specular +
                                    w[2] * v[2]->backSplit.specular}
                : SplitLighting{w[0] * v[0]->frontSplit.diffuse + w[1] * v[1]->frontSplit.diffuse +
                                    w[2] * v[2]->frontSplit.diffuse,
                                w[0] * v[0]->frontSplit.specular +
                                    w[1] * v[1]->frontSplit.specular +
                                    w[2] * v[2]->frontSplit.specular};
        return surfaceSplitColor(surface, split, at).value_or(glm::dvec4(0.0));
      }
      case facet::ShadingMethod::Phong:
        break;
    }
    const glm::dvec3 P =
        w[0] * v[0]->eyePosition + w[1] * v[1]->eyePosition + w[2] * v[2]->eyePosition;
    glm::dvec3 N = w[0] * v[0]->eyeNormal + w[1] * v[1]->eyeNormal + w[2] * v[2]->eyeNormal;
    const PointMaterial material = surfacePhongMaterial(surface, at, surfaceBaseColor(surface, at));
    if (draw.hasTangents) {
      if (const std::optional<glm::dvec3> tangentNormal = surfaceTangentNormal(surface, at)) {
        const glm::dvec4 T = w[0] * v[0]->tangent + w[1] * v[1]->tangent + w[2] * v[2]->tangent;
        N = perturbNormal(N, T, *tangentNormal);
      }
    }
    // A back face under two-sided lighting: -N of the perturbed normal.
    return clampColor(shadeUnclamped(P, useBack ? -N : N, material, lights_, globalAmbient_));
  }

  void store(std::size_t p, const glm::dvec4& color) {
    color_[p] = color;
    if (eightBit_) bytes_[p] = quantise(color, format_);
  }

  const facet::Scene& scene_;
  glm::i64vec2 sample_;
  int width_;
  int height_;
  std::optional<facet::ShadingMethod> methodOverride_;
  facet::OutputFormat format_;
  bool eightBit_;
  glm::dmat4 view_;
  glm::dmat4 projection_;
  std::vector<EyeLight> lights_;
  glm::dvec4 globalAmbient_;
  std::array<ClipPlane, 6> planes_;

  std::vector<glm::dvec4> color_;
  std::vector<std::array<std::uint8_t, 4>> bytes_;
  std::vector<double> depth_;
  std::vector<std::int64_t> triangleId_;
  std::vector<std::uint8_t> depthTie_;
  std::vector<double> translucentDepth_;  // nearest translucent fragment, for the id buffers
  std::vector<std::int64_t> translucentId_;
  std::vector<std::uint8_t> alphaCutoff_;  // ReferenceImage::nearAlphaCutoff
};

}  // namespace

glm::dvec3 flatNormal(const glm::dvec3& e0, const glm::dvec3& e1, const glm::dvec3& e2) {
  return normalizedOrZero(glm::cross(e1 - e0, e2 - e0));
}

ReferenceImage renderReference(const facet::Scene& scene, int width, int height,
                               std::optional<facet::ShadingMethod> methodOverride,
                               facet::OutputFormat format, int samples) {
  assert(width > 0 && height > 0);
  assert(samples == 1 || samples == 4);
  if (samples == 1) {
    Rasterizer rasterizer(scene, width, height, methodOverride, format);
    for (const int object : drawOrder(scene)) rasterizer.drawObject(object);
    return rasterizer.finish();
  }
  // Multisampling: every sample has its own coverage, depth test and blend, so each sample
  // position is a pass of its own over the whole scene; the colour of a triangle at a pixel is
  // evaluated at the pixel centre in every pass. Then the resolve: the mean of the samples as
  // the target stores them (an 8-bit target averages its stored values, an sRGB one in linear).
  std::vector<ReferenceImage> passes;
  for (const glm::i64vec2& position : kStandardSamplePositions4) {
    Rasterizer rasterizer(scene, width, height, methodOverride, format, position);
    for (const int object : drawOrder(scene)) rasterizer.drawObject(object);
    passes.push_back(rasterizer.finish());
  }
  ReferenceImage image = std::move(passes[0]);
  const std::size_t pixels = image.color.size();
  for (std::size_t i = 0; i < pixels; ++i) {
    glm::dvec4 sum(0.0);
    bool sameTriangle = true;
    for (std::size_t k = 0; k < passes.size(); ++k) {
      const ReferenceImage& pass = k == 0 ? image : passes[k];
      if (!image.rgba8.empty()) {
        std::array<std::uint8_t, 4> stored;
        std::copy_n(pass.rgba8.begin() + static_cast<std::ptrdiff_t>(4 * i), 4, stored.begin());
        sum += dequantise(stored, format);
      } else {
        sum += pass.color[i];
      }
      if (k > 0) {
        sameTriangle = sameTriangle && pass.triangleId[i] == image.triangleId[i];
        image.nearEdge[i] |= pass.nearEdge[i];
        image.nearSilhouette[i] |= pass.nearSilhouette[i];
        image.nearDepthTie[i] |= pass.nearDepthTie[i];
        image.nearAlphaCutoff[i] |= pass.nearAlphaCutoff[i];
      }
    }
    const glm::dvec4 mean = sum / static_cast<double>(passes.size());
    if (!sameTriangle) image.nearEdge[i] = 1;
    image.color[i] = mean;
    if (!image.rgba8.empty()) {
      const std::array<std::uint8_t, 4> stored = quantise(mean, format);
      std::copy(stored.begin(), stored.end(),
                image.rgba8.begin() + static_cast<std::ptrdiff_t>(4 * i));
    }
  }
  return image;
}

}  // namespace facet::oracle
