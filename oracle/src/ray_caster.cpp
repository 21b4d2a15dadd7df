#include "facet_oracle/ray_caster.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <optional>

#include "facet_oracle/bezier_surface.hpp"
#include "facet_oracle/draw_order.hpp"
#include "facet_oracle/shading.hpp"
#include "facet_oracle/transforms.hpp"

namespace facet::oracle {

namespace {

// Two hits whose chord leaves either tangent plane at more than this sine are on different
// pieces of surface (an occlusion edge), not neighbours on one smooth piece.
constexpr double kMaxChordSine = 0.5;
// Torus marching: the smallest step, as a fraction of the chord through the bounding sphere, and
// a bound on the steps (only a ray grazing the surface for its whole length comes near it).
constexpr double kMinStepFraction = 1e-7;
constexpr int kMaxMarchSteps = 1 << 22;
constexpr double kOverRelaxation = 1.6;

void sphereHits(double radius, const glm::dvec3& o, const glm::dvec3& d, double tMin, double tMax,
                std::vector<SurfaceHit>& hits) {
  const double a = glm::dot(d, d);
  const double b = glm::dot(o, d);
  const double c = glm::dot(o, o) - radius * radius;
  const double discriminant = b * b - a * c;
  if (!(a > 0.0) || !(discriminant >= 0.0)) return;
  // The stable pair of roots: q never suffers cancellation.
  const double q = -(b + std::copysign(std::sqrt(discriminant), b));
  std::array<double, 2> roots = {q / a, q != 0.0 ? c / q : q / a};
  if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
  for (const double t : roots) {
    if (t >= tMin && t <= tMax) hits.push_back({t, o + t * d});
  }
}

void planeHits(double size, const glm::dvec3& o, const glm::dvec3& d, double tMin, double tMax,
               std::vector<SurfaceHit>& hits) {
  if (d.y == 0.0) return;  // edge-on: the square has no area on screen
  const double t = -o.y / d.y;
  if (!(t >= tMin && t <= tMax)) return;
  const glm::dvec3 p = o + t * d;
  const double half = size / 2.0;
  if (std::abs(p.x) <= half && std::abs(p.z) <= half) hits.push_back({t, {0.0, 1.0, 0.0}});
}

// The torus around +Y is the set of points at distance r from some point of the core circle
// (radius R in the XZ plane), i.e. the zeros of the quartic
//   Q(p) = (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) = g1(p) g2(p) (positive factor),
// with g1 = |p - nearest core point| - r and g2 = |p - farthest core point| - r. Both are
// 1-Lipschitz, so min(|g1|, |g2|) is a step that cannot cross the surface; for a ring torus
// (r < R) g2 > 0 everywhere and only g1 matters.
struct TorusSample {
  double g1;
  double g2;
  bool inside() const { return (g1 < 0.0) != (g2 < 0.0); }  // sign of Q
  double distanceBound() const { return std::min(std::abs(g1), std::abs(g2)); }
};

TorusSample sampleTorus(double R, double r, const glm::dvec3& p) {
  const double rho = std::sqrt(p.x * p.x + p.z * p.z);
  const double y2 = p.y * p.y;  // (not std::hypot: much slower, and no overflow is possible here)
  return {std::sqrt((rho - R) * (rho - R) + y2) - r, std::sqrt((rho + R) * (rho + R) + y2) - r};
}

glm::dvec3 torusNormal(double R, const glm::dvec3& p, bool farSurface) {
  const double rho = std::sqrt(p.x * p.x + p.z * p.z);
  if (rho == 0.0) return {0.0, p.y >= 0.0 ? 1.0 : -1.0, 0.0};  // on the axis (spindle tori only)
  const double scale = (farSurface ? -R : R) / rho;
  return p - glm::dvec3(p.x * scale, 0.0, p.z * scale);  // away from the generating core point
}

// The root of `f` (g1 or g2 along the ray) in [lo, hi], where f changes sign: Illinois-modified
// regula falsi, which keeps the bracket and converges superlinearly, down to adjacent doubles.
template <typename F>
double refineRoot(const F& f, double lo, double hi, double fLo, double fHi) {
  for (int i = 0; i < 100 && fLo != 0.0 && fHi != 0.0; ++i) {
    double t = (lo * fHi - hi * fLo) / (fHi - fLo);
    const double mid = 0.5 * (lo + hi);
    if (!(t > lo && t < hi)) t = mid;  // rounding pushed the secant out: bisect instead
    if (t <= lo || t >= hi) break;     // the bracket is two adjacent doubles
    const double ft = f(t);
    if ((ft < 0.0) == (fLo < 0.0)) {
      lo = t;
      fLo = ft;
      fHi *= 0.5;  // Illinois: stop the stale end from pinning the secant
    } else {
      hi = t;
      fHi = ft;
      fLo *= 0.5;
    }
  }
  return std::abs(fLo) <= std::abs(fHi) ? lo : hi;
}

void torusHits(double R, double r, const glm::dvec3& o, const glm::dvec3& d, double tMin,
               double tMax, std::vector<SurfaceHit>& hits) {
  // Restrict the march to the bounding sphere (with a margin for rounding).
  std::vector<SurfaceHit> bounds;
  sphereHits((R + r) * (1.0 + 1e-9), o, d, -1e300, 1e300, bounds);
  if (bounds.size() < 2) return;
  const double t0 = std::max(tMin, bounds[0].t);
  const double t1 = std::min(tMax, bounds[1].t);
  if (!(t0 < t1)) return;

  const double speed = glm::length(d);
  const double minStep = (t1 - t0) * kMinStepFraction;
  const auto at = [&](double t) { return sampleTorus(R, r, o + t * d); };
  double t = t0;
  TorusSample sample = at(t);
  for (int step = 0; step < kMaxMarchSteps && t < t1; ++step) {
    // Over-relaxed sphere tracing: try 1.6 times the safe step and keep it only if the two
    // surface-free balls at its ends still cover it; else take the safe step.
    const double safe = sample.distanceBound() / speed;
    double next = std::min(t1, t + std::max(kOverRelaxation * safe, minStep));
    TorusSample nextSample = at(next);
    if (next - t > std::max(safe, minStep) &&
        (next - t) * speed > sample.distanceBound() + nextSample.distanceBound()) {
      next = std::min(t1, t + std::max(safe, minStep));
      nextSample = at(next);
    }
    if (nextSample.inside() != sample.inside()) {
      // g1 or g2 changed sign in [t, next]; find where.
      const bool farSurface = (sample.g1 < 0.0) == (nextSample.g1 < 0.0);
      const double root =
          farSurface
              ? refineRoot([&](double u) { return at(u).g2; }, t, next, sample.g2, nextSample.g2)
              : refineRoot([&](double u) { return at(u).g1; }, t, next, sample.g1, nextSample.g1);
      const glm::dvec3 p = o + root * d;
      hits.push_back({root, torusNormal(R, p, farSurface)});
    }
    t = next;
    sample = nextSample;
  }
}

glm::dvec3 normalizedOrZero(const glm::dvec3& v) {
  const double len2 = glm::dot(v, v);
  return (len2 > 0.0 && std::isfinite(len2)) ? v / std::sqrt(len2) : glm::dvec3(0.0);
}

// Per-object data for casting: the transforms and what the rasterizer would draw it with.
struct CastObject {
  int index = 0;
  const facet::Object* object = nullptr;
  glm::dmat4 eyeToObject{1.0};
  glm::dmat3 toEyeNormal{1.0};
  bool mirrored = false;  // det < 0: a mesh's winding, hence its facing, flips on screen
};

// The visible hit of one object along one ray, or a translucent layer.
struct Hit {
  double t = 0.0;
  int object = -1;
  glm::dvec3 eyePosition{0.0};
  glm::dvec3 eyeNormal{0.0};  // unit, outward (before any two-sided flip)
  glm::dvec4 color{0.0};
};

}  // namespace

std::vector<SurfaceHit> intersectShape(const facet::Shape& shape, const glm::dvec3& origin,
                                       const glm::dvec3& direction, double tMin, double tMax) {
  std::vector<SurfaceHit> hits;
  switch (shape.kind) {
    case facet::ShapeKind::Sphere:
      sphereHits(static_cast<double>(shape.radius), origin, direction, tMin, tMax, hits);
      break;
    case facet::ShapeKind::Plane:
      planeHits(static_cast<double>(shape.size), origin, direction, tMin, tMax, hits);
      break;
    case facet::ShapeKind::Torus:
      torusHits(static_cast<double>(shape.majorRadius), static_cast<double>(shape.minorRadius),
                origin, direction, tMin, tMax, hits);
      break;
    case facet::ShapeKind::Teapot:
      return utahTeapotSurface().intersect(origin, direction, tMin, tMax);
    case facet::ShapeKind::Cube:
    case facet::ShapeKind::Mesh:
      break;
  }
  return hits;
}

RayCastImage rayCast(const facet::Scene& scene, int width, int height) {
  assert(width > 0 && height > 0);
  const glm::dmat4 view = viewMatrix(scene.camera);
  const glm::dmat4 projection =
      projectionMatrix(scene.camera, static_cast<double>(width) / static_cast<double>(height));
  const glm::dmat4 clipToEye = glm::inverse(projection);
  const std::vector<EyeLight> lights = eyeSpaceLights(scene);
  const glm::dvec4 globalAmbient = toDouble(scene.globalAmbient);
  const glm::dvec4 background = toDouble(scene.background);

  std::vector<CastObject> opaque, translucent;
  for (const int index : drawOrder(scene)) {
    const facet::Object& object = scene.objects[static_cast<std::size_t>(index)];
    const facet::ShapeKind kind = object.shape.kind;
    if (kind != facet::ShapeKind::Sphere && kind != facet::ShapeKind::Plane &&
        kind != facet::ShapeKind::Torus && kind != facet::ShapeKind::Teapot) {
      continue;
    }
    const glm::dmat4 modelView = view * toDouble(object.model);
    const double det = glm::determinant(glm::dmat3(modelView));
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) continue;
    CastObject cast{index, &object, glm::inverse(modelView), normalMatrix(modelView), det < 0.0};
    (object.material.translucent() ? translucent : opaque).push_back(cast);
  }

  RayCastImage image;
  image.width = width;
  image.height = height;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  image.color.assign(pixels, background);
  image.objectId.assign(pixels, -1);
  image.depth.assign(pixels, 1.0);
  image.interior.assign(pixels, 0);
  std::vector<glm::dvec3> hitPosition(pixels, glm::dvec3(0.0));
  std::vector<glm::dvec3> hitNormal(pixels, glm::dvec3(0.0));
  std::vector<std::uint64_t> translucentMask(pixels, 0);  // which translucent objects show

  std::vector<Hit> layers;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // The ray through the pixel centre, from the near plane (t = 0) to the far plane (t = 1);
      // t is the same parameter in every space the ray is carried to by an affine map.
      const double ndcX = (static_cast<double>(x) + 0.5) / static_cast<double>(width) * 2.0 - 1.0;
      const double ndcY = 1.0 - (static_cast<double>(y) + 0.5) / static_cast<double>(height) * 2.0;
      const glm::dvec4 nearH = clipToEye * glm::dvec4(ndcX, ndcY, 0.0, 1.0);
      const glm::dvec4 farH = clipToEye * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
      const glm::dvec3 eyeNear = glm::dvec3(nearH) / nearH.w;
      const glm::dvec3 eyeFar = glm::dvec3(farH) / farH.w;
      const glm::dvec3 eyeDirection = eyeFar - eyeNear;

      // Every non-culled hit of `cast` in [0, tMax), ascending, shaded.
      const auto objectHits = [&](const CastObject& cast, double tMax, bool firstOnly,
                                  std::vector<Hit>& out) {
        const glm::dvec3 o = glm::dvec3(cast.eyeToObject * glm::dvec4(eyeNear, 1.0));
        const glm::dvec3 d = glm::dmat3(cast.eyeToObject) * eyeDirection;
        const facet::Object& object = *cast.object;
        for (const SurfaceHit& surface : intersectShape(object.shape, o, d, 0.0, 1.0)) {
          if (!(surface.t < tMax)) break;
          // n_eye . d_eye = n_obj . d_obj for the inverse-transpose, so facing needs no transform.
          const bool front = (glm::dot(surface.normal, d) < 0.0) != cast.mirrored;
          if ((object.cull == facet::CullMode::Back && !front) ||
              (object.cull == facet::CullMode::Front && front)) {
            continue;
          }
          Hit hit;
          hit.t = surface.t;
          hit.object = cast.index;
          hit.eyePosition = eyeNear + surface.t * eyeDirection;
          hit.eyeNormal = normalizedOrZero(cast.toEyeNormal * surface.normal);
          const bool useBack = object.twoSided && !front;
          const facet::Material& material =
              useBack && object.backMaterial ? *object.backMaterial : object.material;
          hit.color = shade(hit.eyePosition, useBack ? -hit.eyeNormal : hit.eyeNormal, material,
                            lights, globalAmbient);
          out.push_back(hit);
          if (firstOnly) return;
        }
      };

      std::optional<Hit> nearest;
      for (const CastObject& cast : opaque) {
        layers.clear();
        objectHits(cast, nearest ? nearest->t : 2.0, true, layers);
        if (!layers.empty()) nearest = layers.front();  // strictly nearer: ties keep the earlier
      }
      const std::size_t p = image.index(x, y);
      glm::dvec4 color = nearest ? nearest->color : background;
      std::optional<Hit> nearestTranslucent;
      for (const CastObject& cast : translucent) {
        layers.clear();
        objectHits(cast, nearest ? nearest->t : 2.0, false, layers);
        if (layers.empty()) continue;
        translucentMask[p] |= std::uint64_t{1} << (cast.index % 64);
        if (!nearestTranslucent || layers.front().t < nearestTranslucent->t) {
          nearestTranslucent = layers.front();
        }
        for (auto layer = layers.rbegin(); layer != layers.rend(); ++layer) {
          const double alpha = layer->color.a;
          color = glm::dvec4(glm::dvec3(layer->color) * alpha + glm::dvec3(color) * (1.0 - alpha),
                             alpha + color.a * (1.0 - alpha));
        }
      }
      image.color[p] = color;
      const std::optional<Hit>& shown = nearest ? nearest : nearestTranslucent;
      if (shown) {
        image.objectId[p] = shown->object;
        const glm::dvec4 clip = projection * glm::dvec4(shown->eyePosition, 1.0);
        image.depth[p] = clip.z / clip.w;
        hitPosition[p] = shown->eyePosition;
        hitNormal[p] = shown->eyeNormal;
      }
    }
  }

  // Interior: the 5x5 neighbourhood shows the same object, through the same translucent
  // objects, and every neighbour's hit lies near this hit's tangent plane and this one near
  // theirs (which fails across an occlusion edge of one object, where depth jumps).
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t p = image.index(x, y);
      if (image.objectId[p] < 0) continue;
      bool interior = true;
      for (int dy = -2; dy <= 2 && interior; ++dy) {
        for (int dx = -2; dx <= 2 && interior; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          const std::size_t q = image.index(nx, ny);
          if (image.objectId[q] != image.objectId[p] || translucentMask[q] != translucentMask[p]) {
            interior = false;
            break;
          }
          const glm::dvec3 chord = hitPosition[q] - hitPosition[p];
          const double length = glm::length(chord);
          interior = std::abs(glm::dot(chord, hitNormal[p])) <= kMaxChordSine * length &&
                     std::abs(glm::dot(chord, hitNormal[q])) <= kMaxChordSine * length;
        }
      }
      image.interior[p] = interior ? 1 : 0;
    }
  }
  return image;
}

}  // namespace facet::oracle
