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

#include "geometry/bezier_eval.hpp"
#include "geometry/normal_matrix.hpp"

namespace facet::detail {

namespace {

constexpr double kZeroLength2 = 1e-12;  // as ZERO_LENGTH2 in lighting.glsl
constexpr double kLightAtPoint = 1e-6;
constexpr float kMaxChordSine = 0.5f;  // the interior's tangent-plane test (docs/STUDY.md)
constexpr int kInteriorRadius = 2;     // the interior: the 5x5 neighbourhood

enum class Kind { Directional, Point, Spot };

struct EyeLight {
  Kind kind = Kind::Point;
  glm::dvec3 position{0.0};  // eye space; a directional light's unit direction
  glm::dvec3 ambient{0.0}, diffuse{0.0}, specular{0.0};
  glm::dvec3 attenuation{1.0, 0.0, 0.0};
  bool attenuated = false;
  bool gltf = false;
  glm::dvec3 spotDirection{0.0, 0.0, -1.0};
  double cosCutoff = -1.0, exponent = 0.0, cosInner = 1.0, range = 0.0;
};

// x^e with x^0 = 1, a non-positive base giving 0 and the base clamped to 1 (definedPow).
double definedPow(double x, double e) {
  if (e == 0.0) return 1.0;
  return x > 0.0 ? std::pow(std::min(x, 1.0), e) : 0.0;
}

glm::dvec3 rgb(const glm::vec4& v) {
  return glm::dvec3(v.r, v.g, v.b);
}

// The shading equation of SHADING_MODEL.md, as lighting.glsl's shade() evaluates it, in double.
class Shading {
 public:
  explicit Shading(const Scene& scene) : globalAmbient_(rgb(scene.globalAmbient)) {
    for (const Light& light : scene.lights) {
      const EyeSpaceLight eye = toEyeSpace(scene, light);
      EyeLight l;
      l.kind = light.directional() ? Kind::Directional : light.spot() ? Kind::Spot : Kind::Point;
      l.position =
          light.directional() ? glm::normalize(glm::dvec3(eye.position)) : glm::dvec3(eye.position);
      l.ambient = rgb(light.ambient);
      l.diffuse = rgb(light.diffuse);
      l.specular = rgb(light.specular);
      l.attenuation = glm::dvec3(light.attenuation);
      l.attenuated = light.attenuation != glm::vec3(1.0f, 0.0f, 0.0f);
      l.gltf = light.falloff == LightFalloff::Gltf;
      l.spotDirection = eye.spotDirection;
      l.cosCutoff = light.spotCutoffDegrees == 90.0f
                        ? 0.0
                        : std::cos(glm::radians(static_cast<double>(light.spotCutoffDegrees)));
      l.exponent = light.spotExponent;
      l.cosInner = std::cos(glm::radians(static_cast<double>(light.spotInnerDegrees)));
      l.range = light.range;
      lights_.push_back(l);
    }
  }

  // `clampResult` false: lighting.glsl's shadeUnclamped (what Gouraud interpolates by default).
  glm::dvec3 shade(const glm::dvec3& p, const glm::dvec3& rawNormal, const Material& m,
                   bool clampResult = true) const {
    glm::dvec3 colour = rgb(m.emission) + rgb(m.ambient) * globalAmbient_;
    const double n2 = glm::dot(rawNormal, rawNormal);
    const bool hasNormal = n2 >= kZeroLength2;
    const glm::dvec3 n = hasNormal ? rawNormal / std::sqrt(n2) : glm::dvec3(0.0);
    const double p2 = glm::dot(p, p);
    const glm::dvec3 v = p2 > 0.0 ? -p / std::sqrt(p2) : glm::dvec3(0.0, 0.0, 1.0);
    const bool specular = m.hasSpecular();
    for (const EyeLight& light : lights_) {
      glm::dvec3 l = light.position;
      double attenuation = 1.0, spot = 1.0;
      bool atPoint = false;
      if (light.kind != Kind::Directional) {
        const glm::dvec3 toLight = light.position - p;
        const double d = glm::length(toLight);
        atPoint = d < kLightAtPoint;
        l = d > 0.0 ? toLight / d : glm::dvec3(0.0);
        if (light.attenuated) {
          const glm::dvec3& abc = light.attenuation;
          attenuation = 1.0 / std::max(abc.x + d * (abc.y + abc.z * d), 1e-30);
        }
        if (light.gltf && light.range > 0.0) {
          const double r = d / light.range;
          attenuation *= std::clamp(1.0 - (r * r) * (r * r), 0.0, 1.0);
        }
        if (light.kind == Kind::Spot) {
          const double c = glm::dot(-l, light.spotDirection);
          if (light.gltf) {
            const double t = std::clamp(
                (c - light.cosCutoff) / std::max(light.cosInner - light.cosCutoff, 0.001), 0.0,
                1.0);
            spot = t * t;
          } else {
            spot = c >= light.cosCutoff ? definedPow(c, light.exponent) : 0.0;
          }
        }
      }
      const glm::dvec3 ambient = rgb(m.ambient) * light.ambient;
      const double ln = glm::dot(l, n);
      glm::dvec3 term =
          ambient + (hasNormal ? std::max(ln, 0.0) : 0.0) * rgb(m.diffuse) * light.diffuse;
      if (specular) {
        const glm::dvec3 h = l + v;
        const double h2 = glm::dot(h, h);
        if (hasNormal && ln > 0.0 && h2 >= kZeroLength2) {
          term += definedPow(glm::dot(n, h / std::sqrt(h2)), m.shininess) * rgb(m.specular) *
                  light.specular;
        }
      }
      colour += atPoint ? ambient : attenuation * spot * term;
    }
    return clampResult ? glm::clamp(colour, 0.0, 1.0) : glm::clamp(colour, 0.0, 65504.0);
  }

 private:
  glm::dvec3 globalAmbient_;
  std::vector<EyeLight> lights_;
};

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

// The true surface seen through a pixel: where the ray through the mesh point `p` (object
// space, unit direction `ray` away from the eye) meets the shape's own surface nearest to p, with
// the unit normal there. False where the shape has no surface of its own (the mesh is its own
// truth) or the search fails (the caller then takes the mesh point as the truth).
struct TrueSurface {
  const Shape& shape;
  const Mesh& mesh;
  bool teapotLayout = false;
  int side = 0;  // teapot: vertices per patch side (level + 1)

  TrueSurface(const Shape& s, const Mesh& m) : shape(s), mesh(m) {
    if (shape.kind == ShapeKind::Teapot && shape.level > 0) {
      side = shape.level + 1;
      const std::size_t perPatch = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
      teapotLayout = mesh.positions.size() == utahTeapotPatches().patches.size() * perPatch;
    }
  }

  bool at(const glm::dvec3& p, const glm::dvec3& ray, const std::uint32_t* corners,
          const glm::dvec3& b, glm::dvec3& position, glm::dvec3& normal) const {
    switch (shape.kind) {
      case ShapeKind::Sphere: {
        // |p + s ray|^2 = r^2, the root nearest s = 0.
        const double r = shape.radius;
        const double half = glm::dot(p, ray);
        const double disc = half * half - (glm::dot(p, p) - r * r);
        if (disc < 0.0) return false;
        const double root = std::sqrt(disc);
        const double s1 = -half - root, s2 = -half + root;
        position = p + (std::abs(s1) < std::abs(s2) ? s1 : s2) * ray;
        normal = position / r;
        return true;
      }
      case ShapeKind::Torus: {
        // Newton's method along the ray on the torus's signed distance.
        const double big = shape.majorRadius, small = shape.minorRadius;
        double s = 0.0;
        for (int iteration = 0; iteration < 8; ++iteration) {
          const glm::dvec3 q = p + s * ray;
          const double around = std::hypot(q.x, q.z);
          if (around <= 0.0) return false;
          const glm::dvec2 tube(around - big, q.y);
          const double length = glm::length(tube);
          if (length <= 0.0) return false;
          const double distance = length - small;
          const glm::dvec3 gradient =
              glm::dvec3(q.x / around * tube.x, tube.y, q.z / around * tube.x) / length;
          normal = gradient;
          position = q;
          if (std::abs(distance) < 1e-10 * big) return true;
          const double slope = glm::dot(gradient, ray);
          if (std::abs(slope) < 0.05) return false;  // grazing: left to the interior test
          s -= distance / slope;
        }
        return false;
      }
      case ShapeKind::Plane:
        if (std::abs(ray.y) < 1e-9) return false;
        position = p - (p.y / ray.y) * ray;
        normal = glm::dvec3(0.0, 1.0, 0.0);
        return true;
      case ShapeKind::Teapot: {
        if (!teapotLayout) return false;
        const std::size_t perPatch =
            static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
        const std::size_t patch = corners[0] / perPatch;
        double u = 0.0, v = 0.0;
        for (int k = 0; k < 3; ++k) {
          const std::size_t inPatch = corners[k] - patch * perPatch;
          if (corners[k] / perPatch != patch) return false;
          u += b[k] * static_cast<double>(inPatch / static_cast<std::size_t>(side));
          v += b[k] * static_cast<double>(inPatch % static_cast<std::size_t>(side));
        }
        const double level = static_cast<double>(shape.level);
        u /= level;
        v /= level;
        // Newton's method on patch(u, v) = p + s ray.
        double s = 0.0;
        for (int iteration = 0; iteration < 6; ++iteration) {
          const geometry::BezierSample at =
              geometry::evaluateBezierPatch(utahTeapotPatches(), patch, u, v, /*zUpToYUp=*/true);
          const glm::dvec3 residual = at.position - (p + s * ray);
          const glm::dmat3 jacobian(at.du, at.dv, -ray);
          if (std::abs(glm::determinant(jacobian)) < 1e-14) break;
          const glm::dvec3 step = glm::inverse(jacobian) * residual;
          u = std::clamp(u - step.x, 0.0, 1.0);
          v = std::clamp(v - step.y, 0.0, 1.0);
          s -= step.z;
        }
        const geometry::BezierSample at =
            geometry::evaluateBezierPatch(utahTeapotPatches(), patch, u, v, /*zUpToYUp=*/true);
        if (glm::dot(at.normal, at.normal) <= 0.0) return false;
        position = at.position;
        normal = at.normal;
        return true;
      }
      case ShapeKind::Cube:
      case ShapeKind::Mesh:
        break;
    }
    return false;
  }
};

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
  const Shading shading(scene);

  std::vector<glm::dvec3> eyePosition(vertices), eyeNormal(vertices, glm::dvec3(0.0));
  std::vector<glm::dvec4> clip(vertices);
  std::vector<glm::dvec3> gouraudFront(vertices), gouraudBack(vertices);
  const bool hasNormals = mesh.normals.size() == vertices;
  for (std::size_t v = 0; v < vertices; ++v) {
    eyePosition[v] = glm::dvec3(modelView * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0));
    if (hasNormals) eyeNormal[v] = normalMatrix * glm::dvec3(mesh.normals[v]);
    clip[v] = projection * glm::dvec4(eyePosition[v], 1.0);
    // Unclamped at the vertex unless the scene asks for the fixed-function clamp; the
    // interpolated colour is clamped below, per pixel, as facet.frag does.
    const bool clampAtVertex = scene.gouraudClamp == GouraudClamp::Vertex;
    gouraudFront[v] = shading.shade(eyePosition[v], eyeNormal[v], front, clampAtVertex);
    gouraudBack[v] = object.twoSided
                         ? shading.shade(eyePosition[v], -eyeNormal[v], back, clampAtVertex)
                         : gouraudFront[v];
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
  // lies near both tangent planes, as the oracle's interior test asks of the true surface.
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
  std::vector<glm::dvec3> flatColour(triangles);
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
    const glm::dvec3 phong = shading.shade(p, sign * at(eyeNormal, hit), material);
    const glm::dvec3 gouraud = glm::clamp(at(useBack ? gouraudBack : gouraudFront, hit), 0.0, 1.0);
    if (!flatDone[t]) {
      const glm::dvec3 &a = eyePosition[corner[0]], &e1 = eyePosition[corner[1]],
                       &e2 = eyePosition[corner[2]];
      const double scale = glm::length(e1 - a) * glm::length(e2 - a);
      const glm::dvec3 n = scale > 0.0 ? glm::cross(e1 - a, e2 - a) / scale : glm::dvec3(0.0);
      flatColour[t] = shading.shade((a + e1 + e2) / 3.0, sign * n, material);
      flatDone[t] = 1;
    }
    glm::dvec3 truth = phong;
    glm::dvec3 objectPoint(0.0), position, normal;
    for (int k = 0; k < 3; ++k) objectPoint += b[k] * glm::dvec3(mesh.positions[corner[k]]);
    const glm::dvec3 ray = glm::normalize(perspective ? objectPoint - eyeInObject : viewInObject);
    if (surface.at(objectPoint, ray, corner, b, position, normal)) {
      truth = shading.shade(glm::dvec3(modelView * glm::dvec4(position, 1.0)),
                            sign * (normalMatrix * normal), material);
    }
    errors[static_cast<std::size_t>(ShadingMethod::Flat)].push_back(
        difference(flatColour[t], truth));
    errors[static_cast<std::size_t>(ShadingMethod::Gouraud)].push_back(difference(gouraud, truth));
    errors[static_cast<std::size_t>(ShadingMethod::Phong)].push_back(difference(phong, truth));
  }
  out.shadedPixels = static_cast<long>(errors[0].size());
  for (std::size_t m = 0; m < 3; ++m) out.p99[m] = percentile(errors[m], 0.99);
  return out;
}

}  // namespace facet::detail
