// SPDX-License-Identifier: MIT
#include "geometry/corner_normals.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "geometry/face_normal.hpp"

namespace facet::geometry {

namespace {

struct VertexKey {
  std::uint32_t corner;  // the class of (position, attributes) the vertex belongs to
  std::array<std::uint32_t, 3> normal;
  bool operator==(const VertexKey& other) const {
    return corner == other.corner && normal == other.normal;
  }
};
struct VertexKeyHash {
  std::size_t operator()(const VertexKey& key) const noexcept {
    std::size_t hash = key.corner * 0x9E3779B97F4A7C15ull;
    for (std::uint32_t n : key.normal) hash = (hash ^ n) * 1099511628211ull;
    return hash;
  }
};

// Appends source vertex `from`'s texture coordinates and colour to `to`.
void copyAttributes(const Mesh& source, std::uint32_t from, Mesh& to) {
  if (!source.texcoords0.empty()) to.texcoords0.push_back(source.texcoords0[from]);
  if (!source.texcoords1.empty()) to.texcoords1.push_back(source.texcoords1[from]);
  if (!source.colors.empty()) to.colors.push_back(source.colors[from]);
}

template <typename T>
void appendBytes(std::string& key, const std::vector<T>& values, std::uint32_t i) {
  if (values.empty()) return;
  key.append(reinterpret_cast<const char*>(&values[i]), sizeof(T));
}

}  // namespace

Mesh flatMesh(const Mesh& source) {
  const std::vector<glm::vec3>& positions = source.positions;
  const std::vector<std::uint32_t>& triangles = source.indices;
  Mesh mesh;
  mesh.positions.reserve(triangles.size());
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const glm::vec3 normal(
        faceNormal(glm::dvec3(positions[triangles[t]]), glm::dvec3(positions[triangles[t + 1]]),
                   glm::dvec3(positions[triangles[t + 2]]), DegenerateFace::ZeroArea)
            .unit());
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t original = triangles[t + static_cast<std::size_t>(k)];
      mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
      mesh.positions.push_back(positions[original]);
      mesh.normals.push_back(normal);
      copyAttributes(source, original, mesh);
    }
  }
  return mesh;
}

std::optional<Mesh> smoothMesh(const Mesh& source, float creaseAngleDegrees,
                               std::uint64_t maxWork) {
  const std::vector<glm::vec3>& positions = source.positions;
  const std::vector<std::uint32_t>& triangles = source.indices;
  // Weld equal positions (glTF files split vertices at seams and creases).
  std::map<std::array<float, 3>, std::uint32_t> welded;
  std::vector<std::uint32_t> weldOf(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const std::array<float, 3> key{positions[i].x, positions[i].y, positions[i].z};
    weldOf[i] = welded.emplace(key, static_cast<std::uint32_t>(welded.size())).first->second;
  }
  // The class of each vertex: its welded position and, when the primitive has any, its texture
  // coordinates and colour, compared bit for bit.
  std::vector<std::uint32_t> classOf = weldOf;
  if (!source.texcoords0.empty() || !source.texcoords1.empty() || !source.colors.empty()) {
    std::unordered_map<std::string, std::uint32_t> classes;
    for (std::uint32_t i = 0; i < positions.size(); ++i) {
      std::string key(reinterpret_cast<const char*>(&weldOf[i]), sizeof weldOf[i]);
      appendBytes(key, source.texcoords0, i);
      appendBytes(key, source.texcoords1, i);
      appendBytes(key, source.colors, i);
      classOf[i] =
          classes.emplace(std::move(key), static_cast<std::uint32_t>(classes.size())).first->second;
    }
  }
  const std::size_t faceCount = triangles.size() / 3;
  std::vector<glm::dvec3> unitNormal(faceCount);  // zero for a degenerate face
  std::vector<std::vector<std::uint32_t>> facesAt(welded.size());
  std::uint64_t work = 0;
  for (std::size_t f = 0; f < faceCount; ++f) {
    unitNormal[f] =
        faceNormal(glm::dvec3(positions[triangles[3 * f]]),
                   glm::dvec3(positions[triangles[3 * f + 1]]),
                   glm::dvec3(positions[triangles[3 * f + 2]]), DegenerateFace::ZeroArea)
            .unit();
    for (int k = 0; k < 3; ++k) {
      auto& list = facesAt[weldOf[triangles[3 * f + static_cast<std::size_t>(k)]]];
      work += list.size();
      list.push_back(static_cast<std::uint32_t>(f));
    }
  }
  if (work > maxWork) return std::nullopt;
  const double cosCrease =
      std::cos(static_cast<double>(creaseAngleDegrees) * std::numbers::pi / 180.0);
  Mesh mesh;
  std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> vertices;
  for (std::size_t f = 0; f < faceCount; ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t original = triangles[3 * f + static_cast<std::size_t>(k)];
      glm::dvec3 sum(0.0);
      for (std::uint32_t g : facesAt[weldOf[original]]) {
        if (unitNormal[g] == glm::dvec3(0.0)) continue;
        if (g == f || glm::dot(unitNormal[g], unitNormal[f]) >= cosCrease) sum += unitNormal[g];
      }
      const double length = glm::length(sum);
      const glm::vec3 normal = length > 1e-12 ? glm::vec3(sum / length) : glm::vec3(0.0f);
      VertexKey key{classOf[original], {}};
      std::memcpy(key.normal.data(), &normal, sizeof(normal));
      auto [it, inserted] =
          vertices.emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
      if (inserted) {
        mesh.positions.push_back(positions[original]);
        mesh.normals.push_back(normal);
        copyAttributes(source, original, mesh);
      }
      mesh.indices.push_back(it->second);
    }
  }
  return mesh;
}

}  // namespace facet::geometry
