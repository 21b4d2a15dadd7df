// SPDX-License-Identifier: MIT
// The tessellations the automatic choice and the study consider (tessellation_ladder.hpp).
#include "auto/tessellation_ladder.hpp"

#include <algorithm>
#include <cmath>

namespace facet {

namespace {

// The swept ladder of a shape kind, as its one tessellation parameter (sphere: segments, with
// rings = segments / 2; torus: minor segments, with twice as many major; plane: divisions;
// teapot: level). Empty for kinds without one.
std::vector<int> ladderParameters(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Sphere:
      return {8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256};
    case ShapeKind::Torus:
      return {6, 8, 12, 16, 24, 32, 48, 64, 96};
    case ShapeKind::Plane:
      return {1, 2, 4, 8, 16, 32, 64};
    case ShapeKind::Teapot:
      return {1, 2, 3, 4, 6, 8, 12, 16, 24};
    case ShapeKind::Cube:
    case ShapeKind::Mesh:
      break;
  }
  return {};
}

// `shape` with its tessellation parameter set to n (as ladderParameters reads it).
Shape withLadderParameter(const Shape& shape, int n) {
  Shape s = shape;
  switch (s.kind) {
    case ShapeKind::Sphere:
      s.segments = n, s.rings = n / 2;
      break;
    case ShapeKind::Torus:
      s.minorSegments = n, s.majorSegments = 2 * n;
      break;
    case ShapeKind::Plane:
      s.divisions = n;
      break;
    case ShapeKind::Teapot:
      s.level = n;
      break;
    case ShapeKind::Cube:
    case ShapeKind::Mesh:
      break;
  }
  return s;
}

}  // namespace

std::vector<Shape> tessellationLadder(const Shape& shape) {
  std::vector<Shape> ladder;
  for (int n : ladderParameters(shape.kind)) ladder.push_back(withLadderParameter(shape, n));
  return ladder;
}

std::vector<Shape> autoTessellationCandidates(const Shape& shape) {
  std::vector<int> values = ladderParameters(shape.kind);
  if (values.empty()) return {};
  // Spheres keep an even segment count (rings = segments / 2).
  const int step = shape.kind == ShapeKind::Sphere ? 2 : 1;
  const int last = values.back();
  for (int n = values.front(); n < last;) {
    values.push_back(n);
    int next = static_cast<int>(std::lround(n * 1.08 / step)) * step;
    n = std::max(n + step, next);
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  std::vector<Shape> candidates;
  for (int n : values) candidates.push_back(withLadderParameter(shape, n));
  return candidates;
}

std::string tessellationText(const Shape& shape) {
  switch (shape.kind) {
    case ShapeKind::Sphere:
      return "segments " + std::to_string(shape.segments);
    case ShapeKind::Torus:
      return "segments " + std::to_string(shape.majorSegments) + "x" +
             std::to_string(shape.minorSegments);
    case ShapeKind::Plane:
      return "divisions " + std::to_string(shape.divisions);
    case ShapeKind::Teapot:
      return "level " + std::to_string(shape.level);
    case ShapeKind::Cube:
    case ShapeKind::Mesh:
      break;
  }
  return "its own mesh";
}
}  // namespace facet
