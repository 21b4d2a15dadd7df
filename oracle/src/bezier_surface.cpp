#include "facet_oracle/bezier_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace facet::oracle {

namespace {

// The cubic Bernstein polynomials and their derivatives at t.
void bernstein(double t, double b[4], double db[4]) {
  const double s = 1.0 - t;
  b[0] = s * s * s;
  b[1] = 3.0 * t * s * s;
  b[2] = 3.0 * t * t * s;
  b[3] = t * t * t;
  db[0] = -3.0 * s * s;
  db[1] = 3.0 * s * (s - 2.0 * t);
  db[2] = 3.0 * t * (2.0 * s - t);
  db[3] = 3.0 * t * t;
}

struct Derivatives {
  glm::dvec3 s, su, sv;
};

// Control point (row, column) is control[4 * row + column]; u selects the row.
Derivatives evaluatePatch(const std::array<glm::dvec3, 16>& control, double u, double v) {
  double bu[4], dbu[4], bv[4], dbv[4];
  bernstein(u, bu, dbu);
  bernstein(v, bv, dbv);
  Derivatives out{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      const glm::dvec3& c = control[static_cast<std::size_t>(4 * row + column)];
      out.s += (bu[row] * bv[column]) * c;
      out.su += (dbu[row] * bv[column]) * c;
      out.sv += (bu[row] * dbv[column]) * c;
    }
  }
  return out;
}

bool rayHitsBox(const glm::dvec3& low, const glm::dvec3& high, const glm::dvec3& o,
                const glm::dvec3& d, double tMin, double tMax) {
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0.0) {
      if (o[axis] < low[axis] || o[axis] > high[axis]) return false;
      continue;
    }
    double t0 = (low[axis] - o[axis]) / d[axis];
    double t1 = (high[axis] - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    tMin = std::max(tMin, t0);
    tMax = std::min(tMax, t1);
    if (tMin > tMax) return false;
  }
  return true;
}

// Moller-Trumbore without culling; barycentrics (b1, b2) of p1, p2 with a margin, so that a ray
// just outside the seed triangle (near a silhouette) still seeds Newton.
bool rayHitsTriangle(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                     const glm::dvec3& o, const glm::dvec3& d, double& b1, double& b2) {
  constexpr double kMargin = 0.05;
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::dvec3 p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (det == 0.0 || !std::isfinite(det)) return false;
  const glm::dvec3 s = o - p0;
  b1 = glm::dot(s, p) / det;
  if (b1 < -kMargin || b1 > 1.0 + kMargin) return false;
  const glm::dvec3 q = glm::cross(s, e1);
  b2 = glm::dot(d, q) / det;
  return b2 >= -kMargin && b1 + b2 <= 1.0 + kMargin;
}

}  // namespace

BezierSurface::BezierSurface(const facet::BezierPatchSet& patches, bool zUpToYUp) {
  glm::dvec3 low(std::numeric_limits<double>::max()), high(-std::numeric_limits<double>::max());
  for (const auto& source : patches.patches) {
    Patch patch;
    patch.control = source;
    if (zUpToYUp) {
      for (glm::dvec3& c : patch.control) c = glm::dvec3(c.x, c.z, -c.y);
    }
    patch.bounds = {patch.control[0], patch.control[0]};
    for (const glm::dvec3& c : patch.control) {
      patch.bounds.low = glm::min(patch.bounds.low, c);
      patch.bounds.high = glm::max(patch.bounds.high, c);
    }
    low = glm::min(low, patch.bounds.low);
    high = glm::max(high, patch.bounds.high);
    const double extent = glm::length(patch.bounds.high - patch.bounds.low);
    patch.degenerate = 1e-10 * extent * extent;

    patch.grid.resize(static_cast<std::size_t>((kGrid + 1) * (kGrid + 1)));
    for (int i = 0; i <= kGrid; ++i) {
      for (int j = 0; j <= kGrid; ++j) {
        patch.grid[static_cast<std::size_t>(i * (kGrid + 1) + j)] =
            evaluatePatch(patch.control, static_cast<double>(i) / kGrid,
                          static_cast<double>(j) / kGrid)
                .s;
      }
    }
    constexpr int cellsPerSide = kGrid / kCell;
    for (int ci = 0; ci < cellsPerSide; ++ci) {
      for (int cj = 0; cj < cellsPerSide; ++cj) {
        Box box{glm::dvec3(std::numeric_limits<double>::max()),
                glm::dvec3(-std::numeric_limits<double>::max())};
        for (int i = ci * kCell; i <= (ci + 1) * kCell; ++i) {
          for (int j = cj * kCell; j <= (cj + 1) * kCell; ++j) {
            const glm::dvec3& p = patch.grid[static_cast<std::size_t>(i * (kGrid + 1) + j)];
            box.low = glm::min(box.low, p);
            box.high = glm::max(box.high, p);
          }
        }
        // The surface bulges out of its sample points' box by far less than this.
        const double margin = 0.1 * glm::length(box.high - box.low) + 1e-9 * extent;
        box.low -= glm::dvec3(margin);
        box.high += glm::dvec3(margin);
        patch.cells[static_cast<std::size_t>(ci * cellsPerSide + cj)] = box;
      }
    }
    patches_.push_back(std::move(patch));
  }
  scale_ = patches_.empty() ? 1.0 : glm::length(high - low);
}

glm::dvec3 BezierSurface::normalAt(const Patch& patch, double u, double v) const {
  const Derivatives at = evaluatePatch(patch.control, u, v);
  glm::dvec3 n = glm::cross(at.sv, at.su);
  if (glm::length(n) > patch.degenerate) return glm::normalize(n);
  // A collapsed edge: the limit from inside, stepping towards the patch centre.
  for (double step = 1e-7; step <= 1e-2; step *= 10.0) {
    const double pu = u + step * (u < 0.5 ? 1.0 : -1.0);
    const double pv = v + step * (v < 0.5 ? 1.0 : -1.0);
    const Derivatives inside = evaluatePatch(patch.control, pu, pv);
    n = glm::cross(inside.sv, inside.su);
    if (glm::length(n) > patch.degenerate) return glm::normalize(n);
  }
  return glm::dvec3(0.0);
}

BezierSurface::Point BezierSurface::evaluate(std::size_t patch, double u, double v) const {
  const Patch& p = patches_.at(patch);
  return {evaluatePatch(p.control, u, v).s, normalAt(p, u, v)};
}

bool BezierSurface::newton(const Patch& patch, const glm::dvec3& o, const glm::dvec3& d, double& u,
                           double& v, double& t) const {
  const double tolerance = 1e-11 * scale_;
  for (int iteration = 0; iteration < 40; ++iteration) {
    const Derivatives at = evaluatePatch(patch.control, u, v);
    const glm::dvec3 f = at.s - (o + t * d);
    // J (du, dv, dt) = -f with J = [S_u, S_v, -d], by Cramer's rule.
    const glm::dvec3 c0 = at.su, c1 = at.sv, c2 = -d;
    const double det = glm::dot(c0, glm::cross(c1, c2));
    if (det == 0.0 || !std::isfinite(det)) return false;
    const glm::dvec3 r = -f;
    const double du = glm::dot(r, glm::cross(c1, c2)) / det;
    const double dv = glm::dot(c0, glm::cross(r, c2)) / det;
    const double dt = glm::dot(c0, glm::cross(c1, r)) / det;
    u = std::clamp(u + du, -0.1, 1.1);
    v = std::clamp(v + dv, -0.1, 1.1);
    t += dt;
    if (!std::isfinite(t)) return false;
    if (std::abs(du) < 1e-14 && std::abs(dv) < 1e-14 && glm::length(f) < tolerance) break;
  }
  constexpr double kEdge = 1e-9;
  if (u < -kEdge || u > 1.0 + kEdge || v < -kEdge || v > 1.0 + kEdge) return false;
  u = std::clamp(u, 0.0, 1.0);
  v = std::clamp(v, 0.0, 1.0);
  const Derivatives at = evaluatePatch(patch.control, u, v);
  return glm::length(at.s - (o + t * d)) < 1e-8 * scale_;
}

std::vector<SurfaceHit> BezierSurface::intersect(const glm::dvec3& origin,
                                                 const glm::dvec3& direction, double tMin,
                                                 double tMax) const {
  std::vector<SurfaceHit> hits;
  constexpr int cellsPerSide = kGrid / kCell;
  for (const Patch& patch : patches_) {
    const double slack = 1e-9 * scale_;
    if (!rayHitsBox(patch.bounds.low - slack, patch.bounds.high + slack, origin, direction, tMin,
                    tMax)) {
      continue;
    }
    for (int cell = 0; cell < cellsPerSide * cellsPerSide; ++cell) {
      const Box& box = patch.cells[static_cast<std::size_t>(cell)];
      if (!rayHitsBox(box.low, box.high, origin, direction, tMin, tMax)) continue;
      const int ci = cell / cellsPerSide, cj = cell % cellsPerSide;
      for (int i = ci * kCell; i < (ci + 1) * kCell; ++i) {
        for (int j = cj * kCell; j < (cj + 1) * kCell; ++j) {
          const auto at = [&](int a, int b) -> const glm::dvec3& {
            return patch.grid[static_cast<std::size_t>(a * (kGrid + 1) + b)];
          };
          for (int half = 0; half < 2; ++half) {
            double b1 = 0.0, b2 = 0.0;
            double u = 0.0, v = 0.0;
            if (half == 0) {
              if (!rayHitsTriangle(at(i, j), at(i, j + 1), at(i + 1, j), origin, direction, b1,
                                   b2)) {
                continue;
              }
              u = (i + b2) / kGrid;
              v = (j + b1) / kGrid;
            } else {
              if (!rayHitsTriangle(at(i + 1, j + 1), at(i + 1, j), at(i, j + 1), origin, direction,
                                   b1, b2)) {
                continue;
              }
              u = (i + 1 - b2) / kGrid;
              v = (j + 1 - b1) / kGrid;
            }
            // The seed's t: the ray's closest approach to the seed point.
            const glm::dvec3 seed =
                evaluatePatch(patch.control, std::clamp(u, 0.0, 1.0), std::clamp(v, 0.0, 1.0)).s;
            double t = glm::dot(seed - origin, direction) / glm::dot(direction, direction);
            if (!newton(patch, origin, direction, u, v, t)) continue;
            if (t < tMin || t > tMax) continue;
            hits.push_back({t, normalAt(patch, u, v)});
          }
        }
      }
    }
  }
  std::sort(hits.begin(), hits.end(),
            [](const SurfaceHit& a, const SurfaceHit& b) { return a.t < b.t; });
  // Merge the hits one intersection gives from several seeds or two patches of a seam.
  const double merge = 1e-9 * scale_ / std::max(glm::length(direction), 1e-300);
  std::vector<SurfaceHit> merged;
  for (const SurfaceHit& hit : hits) {
    if (!merged.empty() && hit.t - merged.back().t < merge) continue;
    merged.push_back(hit);
  }
  return merged;
}

const BezierSurface& utahTeapotSurface() {
  static const BezierSurface surface(teapotPatchesFromAsset(), /*zUpToYUp=*/true);
  return surface;
}

}  // namespace facet::oracle
