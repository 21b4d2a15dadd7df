// The automatic choice's error estimate (error_estimate.hpp): rasterise the candidate mesh at the
// image's size, keep the interior as the study's metric defines it, and shade a regular sample of
// it three ways -- flat, Gouraud, Phong, as the shaders do -- and once on the true surface.
#include "auto/error_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/gtc/matrix_inverse.hpp>

#include "auto/estimate_shading.hpp"
#include "auto/true_surface.hpp"
#include "geometry/normal_matrix.hpp"

namespace facet::detail {

namespace {

constexpr float kMaxChordSine = 0.5f;  // the interior's tangent-plane test (docs/STUDY.md)
constexpr int kInteriorRadius = 2;     // the interior: the 5x5 neighbourhood

int quantise(double value) {
  return static_cast<int>(std::lround(value * 255.0));
}

double difference(const glm::dvec3& a, const glm::dvec3& b) {
  return std::max({std::abs(quantise(a.r) - quantise(b.r)), std::abs(quantise(a.g) - quantise(b.g)),
                   std::abs(quantise(a.b) - quantise(b.b))});
}

// The oracle's percentile: the ceil(q n)-th smallest.
double percentile(std::vector<double>& values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())) - 1.0);
  const std::size_t index = std::min(k, values.size() - 1);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                   values.end());
  return values[index];
}

struct Hit {
  float depth = std::numeric_limits<float>::infinity();
  std::int32_t triangle = -1;
  float b1 = 0.0f, b2 = 0.0f;  // perspective-correct barycentrics of corners 1 and 2
};

}  // namespace

ErrorEstimate estimateErrors(const Scene& scene, const Object& object, const Mesh& mesh, int width,
                             int height) {
  ErrorEstimate out;
  const std::size_t vertices = mesh.positions.size();
  if (mesh.indices.size() < 3 || width <= 0 || height <= 0 || vertices == 0) return out;
  const double pixels = static_cast<double>(width) * static_cast<double>(height);
  if (pixels > static_cast<double>(kMaxRasterPixels)) {
    const double scale = std::sqrt(static_cast<double>(kMaxRasterPixels) / pixels);
    return estimateErrors(scene, object, mesh,
                          std::max(1, static_cast<int>(static_cast<double>(width) * scale)),
                          std::max(1, static_cast<int>(static_cast<double>(height) * scale)));
  }
  const glm::dmat4 modelView = glm::dmat4(scene.camera.view()) * glm::dmat4(object.model);
  const glm::dmat3 normalMatrix = geometry::normalMatrix(glm::dmat3(modelView));
  const glm::dmat4 projection(
      scene.camera.projectionZeroToOne(static_cast<float>(width) / static_cast<float>(height)));
  const bool perspective = scene.camera.projection == Camera::Projection::Perspective;
  const Material& front = object.material;
  const Material& back = object.backMaterial.value_or(object.material);
  const ShadingEquation shading(scene);

  std::vector<glm::dvec3> eyePosition(vertices), eyeNormal(vertices, glm::dvec3(0.0));
  std::vector<glm::dvec4> clip(vertices);
  // Gouraud's vertex colours; for a glTF surface its two parts D (here) and S (below), combined
  // per pixel with the vertex colour (ShadingEquation::combineSplit).
  std::vector<glm::dvec3> gouraudFront(vertices), gouraudBack(vertices);
  std::vector<glm::dvec3> gouraudFrontS(vertices), gouraudBackS(vertices);
  const bool hasNormals = mesh.normals.size() == vertices;
  const auto splitPoint = [](const Material& m) {
    return ShadingEquation::surfacePoint(*m.surface, glm::dvec3(m.surface->baseColorFactor));
  };
  // The shading at a vertex (Gouraud) or a centroid (Flat): D and S.
  const auto shadeAtVertex = [&](const glm::dvec3& position, const glm::dvec3& normal,
                                 const Material& m, bool clampAtVertex, glm::dvec3& d,
                                 glm::dvec3& s) {
    if (m.surface) {
      shading.shadeSplit(position, normal, splitPoint(m), clampAtVertex, d, s);
    } else {
      d = shading.shade(position, normal, m, clampAtVertex);
      s = glm::dvec3(0.0);
    }
  };
  for (std::size_t v = 0; v < vertices; ++v) {
    eyePosition[v] = glm::dvec3(modelView * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0));
    if (hasNormals) eyeNormal[v] = normalMatrix * glm::dvec3(mesh.normals[v]);
    clip[v] = projection * glm::dvec4(eyePosition[v], 1.0);
    // Unclamped at the vertex unless the scene asks for the fixed-function clamp; the
    // interpolated colour is clamped below, per pixel, as facet.frag does.
    const bool clampAtVertex = scene.gouraudClamp == GouraudClamp::Vertex;
    shadeAtVertex(eyePosition[v], eyeNormal[v], front, clampAtVertex, gouraudFront[v],
                  gouraudFrontS[v]);
    if (object.twoSided) {
      shadeAtVertex(eyePosition[v], -eyeNormal[v], back, clampAtVertex, gouraudBack[v],
                    gouraudBackS[v]);
    } else {
      gouraudBack[v] = gouraudFront[v];
      gouraudBackS[v] = gouraudFrontS[v];
    }
  }

  // Clip each triangle to the near and far planes (0 <= z <= w, Vulkan's depth range) and keep its
  // pieces in screen space. A piece's corners carry their weights in the whole triangle, which are
  // interpolated perspective-correct per pixel.
  struct Corner {
    glm::dvec3 screen;  // x, y in pixels; z: depth
    double invW = 0.0;
    glm::dvec3 weights;
  };
  struct Piece {
    std::uint32_t triangle = 0;
    Corner corner[3];
  };
  struct ClipVertex {
    glm::dvec4 clip;
    glm::dvec3 weights;
  };
  const auto toPixel = [](double value, int limit) {  // bounded before the cast
    return static_cast<int>(std::clamp(value, -1.0, static_cast<double>(limit) + 1.0));
  };
  const std::size_t triangles = mesh.indices.size() / 3;
  std::vector<std::uint8_t> backFacing(triangles, 0);
  std::vector<Piece> pieces;
  pieces.reserve(triangles);
  double lowX = width, lowY = height, highX = 0.0, highY = 0.0;
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t* corner = &mesh.indices[3 * t];
    if (corner[0] >= vertices || corner[1] >= vertices || corner[2] >= vertices) continue;
    const glm::dvec3 &a = eyePosition[corner[0]], &b = eyePosition[corner[1]],
                     &c = eyePosition[corner[2]];
    const glm::dvec3 faceNormal = glm::cross(b - a, c - a);
    const glm::dvec3 toEye = perspective ? -a : glm::dvec3(0.0, 0.0, 1.0);
    const bool isBack = glm::dot(faceNormal, toEye) < 0.0;
    backFacing[t] = isBack ? 1 : 0;
    if ((object.cull == CullMode::Back && isBack) || (object.cull == CullMode::Front && !isBack))
      continue;
    // Sutherland-Hodgman against z >= 0, then w - z >= 0: at most 5 corners.
    ClipVertex polygon[8], clipped[8];
    int count = 3;
    for (int k = 0; k < 3; ++k) {
      polygon[k] = {clip[corner[k]], glm::dvec3(0.0)};
      polygon[k].weights[k] = 1.0;
    }
    for (int plane = 0; plane < 2 && count >= 3; ++plane) {
      const auto distance = [plane](const ClipVertex& v) {
        return plane == 0 ? v.clip.z : v.clip.w - v.clip.z;
      };
      int kept = 0;
      for (int k = 0; k < count; ++k) {
        const ClipVertex& from = polygon[k];
        const ClipVertex& to = polygon[(k + 1) % count];
        const double dFrom = distance(from), dTo = distance(to);
        if (dFrom >= 0.0) clipped[kept++] = from;
        if ((dFrom >= 0.0) != (dTo >= 0.0)) {
          const double f = dFrom / (dFrom - dTo);
          clipped[kept++] = {from.clip + f * (to.clip - from.clip),
                             from.weights + f * (to.weights - from.weights)};
        }
      }
      count = kept;
      std::copy(clipped, clipped + count, polygon);
    }
    if (count < 3) continue;
    Corner corners[8];
    bool usable = true;
    for (int k = 0; k < count && usable; ++k) {
      const glm::dvec4& q = polygon[k].clip;
      usable = q.w > 0.0 && std::isfinite(q.x) && std::isfinite(q.y);
      if (!usable) break;
      const double invW = 1.0 / q.w;
      corners[k] = {glm::dvec3((q.x * invW * 0.5 + 0.5) * width, (q.y * invW * 0.5 + 0.5) * height,
                               q.z * invW),
                    invW, polygon[k].weights};
      lowX = std::min(lowX, corners[k].screen.x);
      lowY = std::min(lowY, corners[k].screen.y);
      highX = std::max(highX, corners[k].screen.x);
      highY = std::max(highY, corners[k].screen.y);
    }
    if (!usable) continue;
    for (int k = 1; k + 1 < count; ++k) {
      pieces.push_back({static_cast<std::uint32_t>(t), {corners[0], corners[k], corners[k + 1]}});
    }
  }
  // The raster covers the object's screen box only (clipped to the image).
  const int wx0 = std::max(0, toPixel(std::floor(lowX), width));
  const int wy0 = std::max(0, toPixel(std::floor(lowY), height));
  const int wx1 = std::min(width, toPixel(std::ceil(highX), width) + 1);
  const int wy1 = std::min(height, toPixel(std::ceil(highY), height) + 1);
  if (pieces.empty() || wx1 <= wx0 || wy1 <= wy0) return out;
  const int windowWidth = wx1 - wx0, windowHeight = wy1 - wy0;
  const auto pixel = [&](int x, int y) {
    return static_cast<std::size_t>(y - wy0) * static_cast<std::size_t>(windowWidth) +
           static_cast<std::size_t>(x - wx0);
  };

  // Rasterise: pixel centres, perspective-correct weights, nearest depth wins.
  std::vector<Hit> hits(static_cast<std::size_t>(windowWidth) *
                        static_cast<std::size_t>(windowHeight));
  for (const Piece& piece : pieces) {
    const Corner* c = piece.corner;
    const double area = (c[1].screen.x - c[0].screen.x) * (c[2].screen.y - c[0].screen.y) -
                        (c[2].screen.x - c[0].screen.x) * (c[1].screen.y - c[0].screen.y);
    if (!(std::abs(area) >= 1e-12)) continue;
    const int x0 = std::max(
        wx0, toPixel(std::floor(std::min({c[0].screen.x, c[1].screen.x, c[2].screen.x})), width));
    const int x1 = std::min(
        wx1 - 1,
        toPixel(std::ceil(std::max({c[0].screen.x, c[1].screen.x, c[2].screen.x})), width));
    const int y0 = std::max(
        wy0, toPixel(std::floor(std::min({c[0].screen.y, c[1].screen.y, c[2].screen.y})), height));
    const int y1 = std::min(
        wy1 - 1,
        toPixel(std::ceil(std::max({c[0].screen.y, c[1].screen.y, c[2].screen.y})), height));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const glm::dvec2 p(x + 0.5, y + 0.5);
        double l[3];
        for (int k = 0; k < 3; ++k) {
          const glm::dvec3& e0 = c[(k + 1) % 3].screen;
          const glm::dvec3& e1 = c[(k + 2) % 3].screen;
          l[k] = ((e1.x - e0.x) * (p.y - e0.y) - (p.x - e0.x) * (e1.y - e0.y)) / area;
        }
        if (l[0] < 0.0 || l[1] < 0.0 || l[2] < 0.0) continue;
        const double depth = l[0] * c[0].screen.z + l[1] * c[1].screen.z + l[2] * c[2].screen.z;
        Hit& hit = hits[pixel(x, y)];
        if (!(depth < static_cast<double>(hit.depth))) continue;
        const double w0 = l[0] * c[0].invW, w1 = l[1] * c[1].invW, w2 = l[2] * c[2].invW;
        const glm::dvec3 weights =
            (w0 * c[0].weights + w1 * c[1].weights + w2 * c[2].weights) / (w0 + w1 + w2);
        hit.depth = static_cast<float>(depth);
        hit.triangle = static_cast<std::int32_t>(piece.triangle);
        hit.b1 = static_cast<float>(weights[1]);
        hit.b2 = static_cast<float>(weights[2]);
      }
    }
  }

  // Per covered pixel: the mesh point and its unit normal, for the interior test.
  const auto weights = [](const Hit& h) {
    return glm::dvec3(1.0 - double(h.b1) - double(h.b2), double(h.b1), double(h.b2));
  };
  const auto at = [&](const std::vector<glm::dvec3>& attribute, const Hit& h) {
    const std::uint32_t* corner = &mesh.indices[3 * static_cast<std::size_t>(h.triangle)];
    const glm::dvec3 b = weights(h);
    return b[0] * attribute[corner[0]] + b[1] * attribute[corner[1]] + b[2] * attribute[corner[2]];
  };
  // Filled on first use: a sample of a large object reads a fraction of its pixels.
  std::vector<glm::vec3> hitPosition(hits.size()), hitNormal(hits.size());
  std::vector<std::uint8_t> hitReady(hits.size(), 0);
  const auto prepare = [&](std::size_t p) {
    if (hitReady[p]) return;
    hitReady[p] = 1;
    hitPosition[p] = glm::vec3(at(eyePosition, hits[p]));
    glm::dvec3 n = at(eyeNormal, hits[p]);
    if (glm::dot(n, n) < kZeroLength2) {
      const std::uint32_t* corner = &mesh.indices[3 * static_cast<std::size_t>(hits[p].triangle)];
      n = glm::cross(eyePosition[corner[1]] - eyePosition[corner[0]],
                     eyePosition[corner[2]] - eyePosition[corner[0]]);
    }
    hitNormal[p] = glm::dot(n, n) > 0.0 ? glm::vec3(glm::normalize(n)) : glm::vec3(0.0f);
  };
  std::vector<std::size_t> covered;
  for (std::size_t p = 0; p < hits.size(); ++p) {
    if (hits[p].triangle >= 0) covered.push_back(p);
  }
  if (covered.empty()) return out;

  // A regular sample of the covered pixels (every stride-th in row order), kept where it is
  // interior: its 5x5 neighbourhood (inside the image) is covered, and every chord to a neighbour
  // lies near both tangent planes, as the oracle's interior test asks of the true surface. A
  // mesh (or a cube) is its own truth: its creases and bevels are part of what it looks like, so
  // only the neighbourhood's coverage is asked there, as the measurement against Phong on the
  // mesh asks it (tests/gpu/auto_mesh_test.cpp).
  const bool ownTruth =
      object.shape.kind == ShapeKind::Mesh || object.shape.kind == ShapeKind::Cube;
  const std::size_t stride = (covered.size() + static_cast<std::size_t>(kMaxShadedPixels) - 1) /
                             static_cast<std::size_t>(kMaxShadedPixels);
  std::vector<std::size_t> interior;
  for (std::size_t i = 0; i < covered.size(); i += stride) {
    const std::size_t p = covered[i];
    const int x = wx0 + static_cast<int>(p % static_cast<std::size_t>(windowWidth));
    const int y = wy0 + static_cast<int>(p / static_cast<std::size_t>(windowWidth));
    bool inside = true;
    for (int dy = -kInteriorRadius; dy <= kInteriorRadius && inside; ++dy) {
      for (int dx = -kInteriorRadius; dx <= kInteriorRadius && inside; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        if (nx < wx0 || ny < wy0 || nx >= wx1 || ny >= wy1 || hits[pixel(nx, ny)].triangle < 0) {
          inside = false;
          break;
        }
        if (ownTruth) continue;
        const std::size_t q = pixel(nx, ny);
        prepare(p);
        prepare(q);
        const glm::vec3 chord = hitPosition[q] - hitPosition[p];
        const float length = glm::length(chord);
        inside = std::abs(glm::dot(chord, hitNormal[p])) <= kMaxChordSine * length &&
                 std::abs(glm::dot(chord, hitNormal[q])) <= kMaxChordSine * length;
      }
    }
    if (inside) interior.push_back(p);
  }
  out.interiorPixels = static_cast<long>(interior.size() * stride);
  if (interior.empty()) return out;

  // Shade the sample.
  const TrueSurface surface(object.shape, mesh);
  const glm::dmat4 eyeToObject = glm::inverse(modelView);
  const glm::dvec3 eyeInObject(eyeToObject * glm::dvec4(0.0, 0.0, 0.0, 1.0));
  const glm::dvec3 viewInObject(eyeToObject * glm::dvec4(0.0, 0.0, -1.0, 0.0));
  std::vector<glm::dvec3> flatColour(triangles), flatS(triangles);
  const bool hasColours = mesh.colors.size() == vertices;
  std::vector<glm::dvec3> vertexColour;
  if (hasColours) {
    vertexColour.reserve(vertices);
    for (const glm::vec4& c : mesh.colors) vertexColour.push_back(glm::dvec3(c));
  }
  // Phong at a point: the lecture's equation, or a glTF surface's with s = baseColorFactor *
  // COLOR_0 (its textures are not read: the estimate sees the factors' shading).
  const auto phongAt = [&](const glm::dvec3& position, const glm::dvec3& normal, const Material& m,
                           const glm::dvec3& c) {
    if (!m.surface) return shading.shade(position, normal, m);
    return shading.shadeSurface(
        position, normal,
        ShadingEquation::surfacePoint(*m.surface, glm::dvec3(m.surface->baseColorFactor) * c));
  };
  // Gouraud's and Flat's D and S combined at a pixel of vertex colour c.
  const auto combine = [](const Material& m, const glm::dvec3& d, const glm::dvec3& s,
                          const glm::dvec3& c) {
    return m.surface ? ShadingEquation::combineSplit(*m.surface, d, s, c) : glm::clamp(d, 0.0, 1.0);
  };
  std::vector<std::uint8_t> flatDone(triangles, 0);
  std::vector<double> errors[3];
  for (auto& e : errors) e.reserve(interior.size());
  for (std::size_t sample : interior) {
    const Hit& hit = hits[sample];
    const auto t = static_cast<std::size_t>(hit.triangle);
    const std::uint32_t* corner = &mesh.indices[3 * t];
    const bool useBack = object.twoSided && backFacing[t];
    const Material& material = useBack ? back : front;
    const double sign = useBack ? -1.0 : 1.0;
    const glm::dvec3 b = weights(hit);
    const glm::dvec3 p = at(eyePosition, hit);
    const glm::dvec3 c = hasColours ? at(vertexColour, hit) : glm::dvec3(1.0);
    const glm::dvec3 phong = phongAt(p, sign * at(eyeNormal, hit), material, c);
    const glm::dvec3 gouraud = combine(material, at(useBack ? gouraudBack : gouraudFront, hit),
                                       at(useBack ? gouraudBackS : gouraudFrontS, hit), c);
    if (!flatDone[t]) {
      const glm::dvec3 &a = eyePosition[corner[0]], &e1 = eyePosition[corner[1]],
                       &e2 = eyePosition[corner[2]];
      const double scale = glm::length(e1 - a) * glm::length(e2 - a);
      const glm::dvec3 n = scale > 0.0 ? glm::cross(e1 - a, e2 - a) / scale : glm::dvec3(0.0);
      shadeAtVertex((a + e1 + e2) / 3.0, sign * n, material, false, flatColour[t], flatS[t]);
      flatDone[t] = 1;
    }
    glm::dvec3 truth = phong;
    glm::dvec3 objectPoint(0.0), position, normal;
    for (int k = 0; k < 3; ++k) objectPoint += b[k] * glm::dvec3(mesh.positions[corner[k]]);
    const glm::dvec3 ray = glm::normalize(perspective ? objectPoint - eyeInObject : viewInObject);
    if (surface.at(objectPoint, ray, corner, b, position, normal)) {
      truth = phongAt(glm::dvec3(modelView * glm::dvec4(position, 1.0)),
                      sign * (normalMatrix * normal), material, c);
    }
    errors[static_cast<std::size_t>(ShadingMethod::Flat)].push_back(
        difference(combine(material, flatColour[t], flatS[t], c), truth));
    errors[static_cast<std::size_t>(ShadingMethod::Gouraud)].push_back(difference(gouraud, truth));
    errors[static_cast<std::size_t>(ShadingMethod::Phong)].push_back(difference(phong, truth));
  }
  out.shadedPixels = static_cast<long>(errors[0].size());
  for (std::size_t m = 0; m < 3; ++m) out.p99[m] = percentile(errors[m], 0.99);
  return out;
}

}  // namespace facet::detail
