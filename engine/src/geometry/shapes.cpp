// The procedural shapes: UV sphere, plane, cube, torus. Every shape is wound counter-clockwise
// seen from outside (front faces CCW, right-handed world, +Y up) and carries exact analytic
// normals. Angles and positions are computed in double and stored as float.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "facet/errors.hpp"
#include "facet/mesh.hpp"
#include "geometry/number_text.hpp"
#include "geometry/shape_limits.hpp"

namespace facet {
namespace {

constexpr double kPi = std::numbers::pi;

glm::vec3 toFloat(double x, double y, double z) {
  return glm::vec3(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

}  // namespace

Mesh makeUvSphere(int segments, int rings, float radius) {
  geometry::requireInRange(segments, geometry::kSphereSegments, "makeUvSphere", "shape.segments");
  geometry::requireInRange(rings, geometry::kSphereRings, "makeUvSphere", "shape.rings");
  geometry::requirePositive(radius, "makeUvSphere", "shape.radius");

  Mesh mesh;
  const std::size_t vertexCount = static_cast<std::size_t>(rings + 1) * (segments + 1);
  mesh.positions.reserve(vertexCount);
  mesh.normals.reserve(vertexCount);
  const double r = radius;
  // The peer benchmark's layout (tools/peer_gl.py): vertex i * (segments + 1) + j at
  // theta = pi i / rings (from +Y), phi = 2 pi j / segments; the seam column j = segments
  // repeats j = 0 (at phi = 2 pi) and each pole is a row of vertices at the pole. The angles
  // are formed as numpy.linspace forms them (i * step, the last one exactly the end), and the
  // products in double, so that the float positions are bit for bit the peer's.
  const double thetaStep = kPi / rings;
  const double phiStep = 2.0 * kPi / segments;
  for (int i = 0; i <= rings; ++i) {
    const double theta = i == rings ? kPi : i * thetaStep;
    for (int j = 0; j <= segments; ++j) {
      const double phi = j == segments ? 2.0 * kPi : j * phiStep;
      const double nx = std::sin(theta) * std::cos(phi);
      const double ny = std::cos(theta);
      const double nz = std::sin(theta) * std::sin(phi);
      mesh.positions.push_back(toFloat(r * nx, r * ny, r * nz));
      mesh.normals.push_back(toFloat(nx, ny, nz));
    }
  }

  // The peer emits (a, b, a+1), (a+1, b, b+1). With theta growing downwards (d/dtheta points
  // to -Y at the equator) and phi growing from +X towards +Z, that order is CLOCKWISE seen from
  // outside: cross(b - a, (a+1) - a) = cross(-Y, +Z) = -X at the point (1, 0, 0). Facet's front
  // faces are counter-clockwise, so each triangle is flipped: (a, a+1, b), (a+1, b+1, b). The
  // vertices, their order and the triangle order are the peer's. The pole triangles of zero
  // area are kept, as in the peer.
  mesh.indices.reserve(static_cast<std::size_t>(rings) * segments * 6);
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a =
          static_cast<std::uint32_t>(i) * stride + static_cast<std::uint32_t>(j);
      const std::uint32_t b = a + stride;
      mesh.indices.insert(mesh.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  }
  return mesh;
}

Mesh makePlane(float size, int divisions) {
  geometry::requirePositive(size, "makePlane", "shape.size");
  geometry::requireInRange(divisions, geometry::kPlaneDivisions, "makePlane", "shape.divisions");

  Mesh mesh;
  const std::size_t side = static_cast<std::size_t>(divisions) + 1;
  mesh.positions.reserve(side * side);
  mesh.normals.assign(side * side, glm::vec3(0.0f, 1.0f, 0.0f));
  const double half = 0.5 * static_cast<double>(size);
  // Row i runs along +Z, column j along +X; the last row and column land exactly on +half.
  auto coordinate = [&](int k) {
    return k == divisions ? half : -half + static_cast<double>(size) * k / divisions;
  };
  for (int i = 0; i <= divisions; ++i) {
    for (int j = 0; j <= divisions; ++j) {
      mesh.positions.push_back(toFloat(coordinate(j), 0.0, coordinate(i)));
    }
  }
  // Seen from +Y, +Z then +X is counter-clockwise: cross(+Z, +X) = +Y.
  mesh.indices.reserve(static_cast<std::size_t>(divisions) * divisions * 6);
  const auto stride = static_cast<std::uint32_t>(side);
  for (int i = 0; i < divisions; ++i) {
    for (int j = 0; j < divisions; ++j) {
      const std::uint32_t v00 =
          static_cast<std::uint32_t>(i) * stride + static_cast<std::uint32_t>(j);
      const std::uint32_t v01 = v00 + 1;       // +X
      const std::uint32_t v10 = v00 + stride;  // +Z
      const std::uint32_t v11 = v10 + 1;
      mesh.indices.insert(mesh.indices.end(), {v00, v10, v01, v01, v10, v11});
    }
  }
  return mesh;
}

Mesh makeCube(float size) {
  geometry::requirePositive(size, "makeCube", "shape.size");

  struct Face {
    glm::vec3 normal, u, v;  // cross(u, v) == normal, so -u-v, +u-v, +u+v, -u+v is CCW
  };
  static const Face kFaces[6] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  static constexpr float kCorners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

  Mesh mesh;
  mesh.positions.reserve(24);
  mesh.normals.reserve(24);
  mesh.indices.reserve(36);
  const float half = 0.5f * size;
  for (const Face& face : kFaces) {
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (const auto& corner : kCorners) {
      mesh.positions.push_back(half * (face.normal + corner[0] * face.u + corner[1] * face.v));
      mesh.normals.push_back(face.normal);
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return mesh;
}

Mesh makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments) {
  geometry::requirePositive(majorRadius, "makeTorus", "shape.major_radius");
  geometry::requirePositive(minorRadius, "makeTorus", "shape.minor_radius");
  if (!(minorRadius < majorRadius)) {
    throw InputError("makeTorus", "shape.minor_radius", geometry::numberText(minorRadius),
                     "must be less than major_radius (" + geometry::numberText(majorRadius) +
                         "): a spindle torus intersects itself");
  }
  geometry::requireInRange(majorSegments, geometry::kTorusMajorSegments, "makeTorus",
                           "shape.major_segments");
  geometry::requireInRange(minorSegments, geometry::kTorusMinorSegments, "makeTorus",
                           "shape.minor_segments");

  Mesh mesh;
  const std::size_t vertexCount =
      static_cast<std::size_t>(minorSegments + 1) * static_cast<std::size_t>(majorSegments + 1);
  mesh.positions.reserve(vertexCount);
  mesh.normals.reserve(vertexCount);
  const double big = majorRadius;
  const double small = minorRadius;
  // Row i: angle theta around the tube (0 = outer equator, growing towards +Y); column j:
  // angle phi around +Y, from +X towards +Z. Seams are duplicated so normals stay exact.
  for (int i = 0; i <= minorSegments; ++i) {
    const double theta = 2.0 * kPi * i / minorSegments;
    for (int j = 0; j <= majorSegments; ++j) {
      const double phi = 2.0 * kPi * j / majorSegments;
      const double nx = std::cos(theta) * std::cos(phi);
      const double ny = std::sin(theta);
      const double nz = std::cos(theta) * std::sin(phi);
      const double ring = big + small * std::cos(theta);
      mesh.positions.push_back(
          toFloat(ring * std::cos(phi), small * std::sin(theta), ring * std::sin(phi)));
      mesh.normals.push_back(toFloat(nx, ny, nz));
    }
  }
  // cross(d/dtheta, d/dphi) points outwards (at theta = phi = 0: cross(+Y, +Z) = +X), so
  // (a, b, a+1) with b one row further in theta and a+1 one column further in phi is CCW.
  mesh.indices.reserve(static_cast<std::size_t>(minorSegments) * majorSegments * 6);
  const auto stride = static_cast<std::uint32_t>(majorSegments + 1);
  for (int i = 0; i < minorSegments; ++i) {
    for (int j = 0; j < majorSegments; ++j) {
      const std::uint32_t a =
          static_cast<std::uint32_t>(i) * stride + static_cast<std::uint32_t>(j);
      const std::uint32_t b = a + stride;
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return mesh;
}

}  // namespace facet
