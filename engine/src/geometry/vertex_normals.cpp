// computeVertexNormals: the lecture's averaged vertex normals, plus the area- and angle-weighted
// variants by name. Sums are formed in double so that a vertex shared by thousands of faces (a
// pole) does not lose precision.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "facet/errors.hpp"
#include "facet/mesh.hpp"
#include "geometry/face_normal.hpp"

namespace facet {
namespace {

// A summed normal this small relative to the sum of the contributions' lengths has cancelled
// out (e.g. a vertex shared by two opposite faces); it gets the zero normal.
constexpr double kCancelledRelativeLength = 1e-9;

double cornerAngle(const glm::dvec3& corner, const glm::dvec3& a, const glm::dvec3& b,
                   double doubleArea) {
  // atan2 of |cross| and dot is accurate for all angles, unlike acos of the normalised dot.
  return std::atan2(doubleArea, glm::dot(a - corner, b - corner));
}

}  // namespace

void computeVertexNormals(Mesh& mesh, NormalWeighting weighting) {
  const std::size_t vertexCount = mesh.positions.size();
  if (mesh.indices.size() % 3 != 0) {
    throw InputError("computeVertexNormals", "mesh.indices", std::to_string(mesh.indices.size()),
                     "a triangle list needs a multiple of 3 indices");
  }
  for (std::size_t k = 0; k < mesh.indices.size(); ++k) {
    if (mesh.indices[k] >= vertexCount) {
      throw InputError("computeVertexNormals", "mesh.indices[" + std::to_string(k) + "]",
                       std::to_string(mesh.indices[k]),
                       "out of range for " + std::to_string(vertexCount) + " positions");
    }
  }

  std::vector<glm::dvec3> sums(vertexCount, glm::dvec3(0.0));
  std::vector<double> contributionLengths(vertexCount, 0.0);

  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t index[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const glm::dvec3 p[3] = {glm::dvec3(mesh.positions[index[0]]),
                             glm::dvec3(mesh.positions[index[1]]),
                             glm::dvec3(mesh.positions[index[2]])};
    // A face whose direction is rounding noise adds nothing (face_normal.hpp).
    const geometry::FaceNormal face =
        geometry::faceNormal(p[0], p[1], p[2], geometry::DegenerateFace::RoundingNoise);
    if (face.degenerate) continue;
    const glm::dvec3& cross = face.cross;
    const double doubleArea = face.doubleArea;
    const glm::dvec3 unit = face.unit();
    for (int corner = 0; corner < 3; ++corner) {
      glm::dvec3 contribution;
      switch (weighting) {
        case NormalWeighting::Unweighted:
          contribution = unit;
          break;
        case NormalWeighting::Area:
          contribution = cross;
          break;
        case NormalWeighting::Angle:
          contribution =
              unit * cornerAngle(p[corner], p[(corner + 1) % 3], p[(corner + 2) % 3], doubleArea);
          break;
      }
      sums[index[corner]] += contribution;
      contributionLengths[index[corner]] += glm::length(contribution);
    }
  }

  mesh.normals.assign(vertexCount, glm::vec3(0.0f));
  for (std::size_t v = 0; v < vertexCount; ++v) {
    const double length = glm::length(sums[v]);
    if (length > kCancelledRelativeLength * contributionLengths[v]) {
      mesh.normals[v] = glm::vec3(sums[v] / length);
    }
  }
}

}  // namespace facet
