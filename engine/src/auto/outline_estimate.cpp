// The outline's error of a tessellation in a view (outline_estimate.hpp): the gap between a
// chord of the polygonal silhouette and the true surface, times pixels per unit at the
// silhouette's depth.
#include "auto/outline_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/gtc/matrix_access.hpp>

#include "geometry/bezier_eval.hpp"

namespace facet::detail {

namespace {

// 1 - cos(pi / n): a chord's sagitta over a circle of unit radius cut into n equal arcs.
double sagitta(int n) {
  return n > 0 ? 1.0 - std::cos(std::numbers::pi / static_cast<double>(n)) : 1.0;
}

// The largest distance between a teapot cell's two diagonal midpoints and the patch at the
// cell's centre, in object units, per cell.
std::vector<double> teapotCellGaps(const Shape& shape, const Mesh& mesh) {
  std::vector<double> gaps;
  const BezierPatchSet& patches = utahTeapotPatches();
  const int level = shape.level;
  if (level <= 0) return gaps;
  const std::size_t side = static_cast<std::size_t>(level) + 1;
  if (mesh.positions.size() != patches.patches.size() * side * side) return gaps;
  gaps.reserve(patches.patches.size() * static_cast<std::size_t>(level * level));
  for (std::size_t patch = 0; patch < patches.patches.size(); ++patch) {
    const glm::vec3* grid = &mesh.positions[patch * side * side];
    for (std::size_t i = 0; i + 1 < side; ++i) {
      for (std::size_t j = 0; j + 1 < side; ++j) {
        const glm::dvec3 p00(grid[i * side + j]), p01(grid[i * side + j + 1]),
            p10(grid[(i + 1) * side + j]), p11(grid[(i + 1) * side + j + 1]);
        const double u = (static_cast<double>(i) + 0.5) / level;
        const double v = (static_cast<double>(j) + 0.5) / level;
        const glm::dvec3 centre =
            geometry::evaluateBezierPatch(patches, patch, u, v, /*zUpToYUp=*/true).position;
        gaps.push_back(std::max(glm::length(0.5 * (p00 + p11) - centre),
                                glm::length(0.5 * (p01 + p10) - centre)));
      }
    }
  }
  return gaps;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace

OutlineEstimate estimateOutline(const Scene& scene, const Object& object, const Mesh& mesh,
                                int width, int height) {
  OutlineEstimate out;
  const Shape& shape = object.shape;
  if (width <= 0 || height <= 0 || mesh.positions.empty()) return out;
  if (shape.kind == ShapeKind::Plane || shape.kind == ShapeKind::Cube ||
      shape.kind == ShapeKind::Mesh)
    return out;

  const glm::dmat4 modelView = glm::dmat4(scene.camera.view()) * glm::dmat4(object.model);
  const glm::dmat3 linear(modelView);
  // The largest stretch of the model matrix: a bound where it scales unevenly.
  const double scale =
      std::max({glm::length(glm::column(linear, 0)), glm::length(glm::column(linear, 1)),
                glm::length(glm::column(linear, 2))});

  // The object's bounding sphere in eye space (object space: the shape's own extent).
  glm::dvec3 centre(0.0);
  double radius = 0.0;
  switch (shape.kind) {
    case ShapeKind::Sphere:
      radius = shape.radius;
      break;
    case ShapeKind::Torus:
      radius = static_cast<double>(shape.majorRadius) + static_cast<double>(shape.minorRadius);
      break;
    default: {
      glm::dvec3 low(mesh.positions[0]), high(mesh.positions[0]);
      for (const glm::vec3& p : mesh.positions) {
        low = glm::min(low, glm::dvec3(p));
        high = glm::max(high, glm::dvec3(p));
      }
      centre = 0.5 * (low + high);
      for (const glm::vec3& p : mesh.positions)
        radius = std::max(radius, glm::length(glm::dvec3(p) - centre));
      break;
    }
  }
  radius *= scale;
  const glm::dvec3 centreEye = glm::dvec3(modelView * glm::dvec4(centre, 1.0));

  // Pixels per unit, perpendicular to the view ray, at the outline's depth. A displacement
  // across a ray at distance L from the eye and angle theta off the view axis moves the image
  // by focal / (L cos^2 theta); theta is bounded by the centre's angle off the axis plus the
  // bounding sphere's angular radius.
  double pixelsPerUnit = 0.0;
  if (scene.camera.projection == Camera::Projection::Perspective) {
    const double distance = glm::length(centreEye);
    if (distance <= radius) return out;
    const double focal =
        0.5 * height / std::tan(glm::radians(static_cast<double>(scene.camera.fovYDegrees)) / 2.0);
    const double offAxis = std::acos(std::clamp(-centreEye.z / distance, -1.0, 1.0));
    const double theta = std::min(offAxis + std::asin(radius / distance), glm::radians(80.0));
    // A sphere's silhouette lies at sqrt(d^2 - r^2) along its rays; the other kinds are taken at
    // their bounding sphere's nearest point (a bound: nearer is larger on screen).
    const double along = shape.kind == ShapeKind::Sphere
                             ? std::sqrt(distance * distance - radius * radius)
                             : distance - radius;
    pixelsPerUnit = focal / (std::max(along, static_cast<double>(scene.camera.nearPlane)) *
                             std::cos(theta) * std::cos(theta));
  } else {
    pixelsPerUnit = height / std::max(static_cast<double>(scene.camera.orthoHeight), 1e-9);
  }

  switch (shape.kind) {
    case ShapeKind::Sphere: {
      // The worst orientation: the outline runs through the middle of a grid cell (half-angles
      // pi / segments and pi / (2 rings) at the equator), whose centre lies 1 - cos a cos b of
      // the radius inside the cell's plane; a chord along one grid line alone gives half of it.
      const double gap =
          radius * (1.0 - (1.0 - sagitta(shape.segments)) * (1.0 - sagitta(2 * shape.rings)));
      out.maxPx = out.p99Px = gap * pixelsPerUnit;
      break;
    }
    case ShapeKind::Torus: {
      const double gap =
          scale *
          ((static_cast<double>(shape.majorRadius) + static_cast<double>(shape.minorRadius)) *
               sagitta(shape.majorSegments) +
           static_cast<double>(shape.minorRadius) * sagitta(shape.minorSegments));
      out.maxPx = out.p99Px = gap * pixelsPerUnit;
      break;
    }
    case ShapeKind::Teapot: {
      const std::vector<double> gaps = teapotCellGaps(shape, mesh);
      if (gaps.empty()) break;
      out.maxPx = *std::max_element(gaps.begin(), gaps.end()) * scale * pixelsPerUnit;
      out.p99Px = percentile(gaps, 0.99) * scale * pixelsPerUnit;
      break;
    }
    case ShapeKind::Plane:
    case ShapeKind::Cube:
    case ShapeKind::Mesh:
      break;
  }
  return out;
}

}  // namespace facet::detail
