// generateTangents: tangent frames for normal maps when a glTF gives none, by MikkTSpace's rules
// (docs/GLTF.md, "Tangents"): per triangle the direction of +u from the texture coordinates'
// derivatives, made orthogonal to each corner's normal and summed by corner angle; Gram-Schmidt
// against the vertex normal; the handedness w chosen so that B = w cross(N, T) points to the
// image's top (-v: glTF's v runs down the image, its normal maps are +Y up), and a vertex whose
// triangles disagree on w (mirrored texture coordinates) split in two.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "facet/errors.hpp"
#include "facet/mesh.hpp"

namespace facet {
namespace {

// Texture coordinates whose signed area is this small relative to their edges' squared lengths
// map the triangle onto a line or a point: they give no direction for +u.
constexpr double kDegenerateUvArea = 1e-12;
constexpr double kTinyLength = 1e-20;

// A unit vector perpendicular to n: n made orthogonal to the axis it is least aligned with.
glm::dvec3 anyPerpendicular(const glm::dvec3& n) {
  const glm::dvec3 a = glm::abs(n);
  const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                          : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                   : glm::dvec3(0, 0, 1);
  const glm::dvec3 t = axis - n * glm::dot(n, axis);
  const double length = glm::length(t);
  return length > kTinyLength ? t / length : glm::dvec3(1, 0, 0);
}

glm::dvec3 orthogonalTo(const glm::dvec3& n, const glm::dvec3& v) {
  return v - n * glm::dot(n, v);
}

template <typename T>
void appendCopies(std::vector<T>& values, const std::vector<std::uint32_t>& sources) {
  if (values.empty()) return;
  values.reserve(values.size() + sources.size());
  for (std::uint32_t s : sources) values.push_back(values[s]);
}

}  // namespace

void generateTangents(Mesh& mesh, int texCoordSet) {
  const std::vector<glm::vec2>& uv = texCoordSet == 1 ? mesh.texcoords1 : mesh.texcoords0;
  const std::size_t vertexCount = mesh.positions.size();
  const std::string field = "TEXCOORD_" + std::to_string(texCoordSet);
  if (texCoordSet != 0 && texCoordSet != 1)
    throw InputError("generateTangents", "texCoordSet", std::to_string(texCoordSet),
                     "expected 0 or 1");
  if (uv.size() != vertexCount || mesh.normals.size() != vertexCount)
    throw InputError("generateTangents", "mesh", std::to_string(vertexCount) + " positions",
                     "needs one normal and one " + field + " coordinate per position");
  if (mesh.indices.size() % 3 != 0)
    throw InputError("generateTangents", "mesh.indices", std::to_string(mesh.indices.size()),
                     "a triangle list needs a multiple of 3 indices");
  for (std::size_t k = 0; k < mesh.indices.size(); ++k) {
    if (mesh.indices[k] >= vertexCount)
      throw InputError("generateTangents", "mesh.indices[" + std::to_string(k) + "]",
                       std::to_string(mesh.indices[k]),
                       "out of range for " + std::to_string(vertexCount) + " positions");
  }

  // Per vertex and handedness (0: w = +1, 1: w = -1): the angle-weighted sum of the triangles'
  // tangents, and whether any corner of that handedness uses the vertex.
  std::array<std::vector<glm::dvec3>, 2> sums{
      std::vector<glm::dvec3>(vertexCount, glm::dvec3(0.0)),
      std::vector<glm::dvec3>(vertexCount, glm::dvec3(0.0))};
  std::array<std::vector<char>, 2> used{std::vector<char>(vertexCount, 0),
                                        std::vector<char>(vertexCount, 0)};
  std::vector<std::uint8_t> cornerSide(mesh.indices.size(), 0);
  std::vector<char> degenerate(mesh.indices.size() / 3, 0);

  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const glm::dvec3 p[3] = {glm::dvec3(mesh.positions[v[0]]), glm::dvec3(mesh.positions[v[1]]),
                             glm::dvec3(mesh.positions[v[2]])};
    const glm::dvec2 st[3] = {glm::dvec2(uv[v[0]]), glm::dvec2(uv[v[1]]), glm::dvec2(uv[v[2]])};
    const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const glm::dvec2 d1 = st[1] - st[0], d2 = st[2] - st[0];
    const double r = d1.x * d2.y - d2.x * d1.y;
    const double scale = std::max(glm::dot(d1, d1), glm::dot(d2, d2));
    if (!std::isfinite(r) || !(std::abs(r) > kDegenerateUvArea * scale)) {
      degenerate[t / 3] = 1;
      continue;
    }
    const glm::dvec3 dPdu = (e1 * d2.y - e2 * d1.y) / r;
    const glm::dvec3 dPdv = (e2 * d1.x - e1 * d2.x) / r;
    // One handedness per triangle, judged against the normals the shader will use.
    glm::dvec3 facing = glm::dvec3(mesh.normals[v[0]]) + glm::dvec3(mesh.normals[v[1]]) +
                        glm::dvec3(mesh.normals[v[2]]);
    if (!(glm::length(facing) > kTinyLength)) facing = glm::cross(e1, e2);
    const std::uint8_t side = glm::dot(glm::cross(facing, dPdu), -dPdv) < 0.0 ? 1 : 0;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 corner = p[k];
      const glm::dvec3 a = p[(k + 1) % 3] - corner, b = p[(k + 2) % 3] - corner;
      const double angle = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
      const glm::dvec3 n = glm::dvec3(mesh.normals[v[k]]);
      glm::dvec3 tangent = orthogonalTo(n, dPdu);
      const double length = glm::length(tangent);
      if (length > kTinyLength && std::isfinite(length) && std::isfinite(angle))
        sums[side][v[k]] += tangent * (angle / length);
      used[side][v[k]] = 1;
      cornerSide[t + static_cast<std::size_t>(k)] = side;
    }
  }
  // A triangle with degenerate coordinates joins whichever side its corners already have.
  for (std::size_t f = 0; f < degenerate.size(); ++f) {
    if (!degenerate[f]) continue;
    for (std::size_t k = 3 * f; k < 3 * f + 3; ++k) {
      const std::uint32_t v = mesh.indices[k];
      const std::uint8_t side = !used[0][v] && used[1][v] ? 1 : 0;
      used[side][v] = 1;
      cornerSide[k] = side;
    }
  }

  // Split every vertex used with both handednesses: the w = -1 corners get a copy.
  std::vector<std::uint32_t> copyOf(vertexCount, 0);
  std::vector<std::uint32_t> sources;
  for (std::uint32_t v = 0; v < vertexCount; ++v) {
    if (used[0][v] && used[1][v]) {
      copyOf[v] = static_cast<std::uint32_t>(vertexCount + sources.size());
      sources.push_back(v);
    }
  }
  auto frame = [&](std::uint32_t v, int side) {
    const glm::dvec3 n = glm::dvec3(mesh.normals[v]);
    const glm::dvec3 t = orthogonalTo(n, sums[static_cast<std::size_t>(side)][v]);
    const double length = glm::length(t);
    const glm::dvec3 unit =
        length > kTinyLength && std::isfinite(length) ? t / length : anyPerpendicular(n);
    return glm::vec4(glm::vec3(unit), side == 0 ? 1.0f : -1.0f);
  };
  std::vector<glm::vec4> tangents(vertexCount + sources.size());
  for (std::uint32_t v = 0; v < vertexCount; ++v) tangents[v] = frame(v, used[1][v] && !used[0][v]);
  for (std::size_t i = 0; i < sources.size(); ++i) tangents[vertexCount + i] = frame(sources[i], 1);
  for (std::size_t k = 0; k < mesh.indices.size(); ++k) {
    const std::uint32_t v = mesh.indices[k];
    if (cornerSide[k] == 1 && used[0][v]) mesh.indices[k] = copyOf[v];
  }
  appendCopies(mesh.positions, sources);
  appendCopies(mesh.normals, sources);
  appendCopies(mesh.texcoords0, sources);
  appendCopies(mesh.texcoords1, sources);
  appendCopies(mesh.colors, sources);
  mesh.tangents = std::move(tangents);
}

}  // namespace facet
