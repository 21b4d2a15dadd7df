// SPDX-License-Identifier: MIT
#include "auto/true_surface.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/bezier_eval.hpp"

namespace facet::detail {

TrueSurface::TrueSurface(const Shape& s, const Mesh& m) : shape(s), mesh(m) {
  if (shape.kind == ShapeKind::Teapot && shape.level > 0) {
    side = shape.level + 1;
    const std::size_t perPatch = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
    teapotLayout = mesh.positions.size() == utahTeapotPatches().patches.size() * perPatch;
  }
}

bool TrueSurface::at(const glm::dvec3& p, const glm::dvec3& ray, const std::uint32_t* corners,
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
      const std::size_t perPatch = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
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

}  // namespace facet::detail
