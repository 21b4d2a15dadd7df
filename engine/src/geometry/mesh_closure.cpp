// isClosedOutward: the topology check behind the automatic culling of hidden back faces.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "facet/mesh.hpp"

namespace facet {
namespace {

struct PositionKey {
  std::array<std::int64_t, 3> cell;
  bool operator==(const PositionKey& other) const { return cell == other.cell; }
};
struct PositionHash {
  std::size_t operator()(const PositionKey& key) const noexcept {
    std::size_t hash = 1469598103934665603ull;
    for (std::int64_t c : key.cell) hash = (hash ^ static_cast<std::size_t>(c)) * 1099511628211ull;
    return hash;
  }
};

}  // namespace

bool isClosedOutward(const Mesh& mesh) {
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) return false;
  // Welded on a grid of 2^-20 of the mesh's extent: generated shapes repeat their seam and pole
  // vertices with rounding differences (sin(2 pi) is not 0), which the rasterizer's sub-pixel
  // grid cannot tell apart at any image size Facet renders.
  glm::dvec3 low(mesh.positions.empty() ? glm::vec3(0.0f) : mesh.positions[0]);
  glm::dvec3 high = low;
  for (const glm::vec3& p : mesh.positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    low = glm::min(low, glm::dvec3(p));
    high = glm::max(high, glm::dvec3(p));
  }
  const glm::dvec3 size = high - low;
  const double cell = std::max({size.x, size.y, size.z}) * 0x1p-20;
  if (!(cell > 0.0)) return false;
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> welded;
  welded.reserve(mesh.positions.size());
  std::vector<std::uint32_t> id(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::dvec3 q = (glm::dvec3(mesh.positions[i]) - low) / cell;
    const PositionKey key{{std::llround(q.x), std::llround(q.y), std::llround(q.z)}};
    id[i] = welded.emplace(key, static_cast<std::uint32_t>(welded.size())).first->second;
  }

  std::unordered_set<std::uint64_t> edges;
  edges.reserve(mesh.indices.size());
  double volume = 0.0;  // six times the signed volume
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t];
    const std::uint32_t i1 = mesh.indices[t + 1];
    const std::uint32_t i2 = mesh.indices[t + 2];
    if (i0 >= id.size() || i1 >= id.size() || i2 >= id.size()) return false;
    const std::array<std::uint32_t, 3> c = {id[i0], id[i1], id[i2]};
    if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0]) continue;  // covers no pixel
    for (int e = 0; e < 3; ++e) {
      const std::uint64_t edge = (std::uint64_t{c[e]} << 32) | c[(e + 1) % 3];
      if (!edges.insert(edge).second) return false;  // two faces wound the same way: not closed
    }
    const glm::dvec3 p0(mesh.positions[i0]);
    const glm::dvec3 p1(mesh.positions[i1]);
    const glm::dvec3 p2(mesh.positions[i2]);
    volume += glm::dot(p0, glm::cross(p1, p2));
  }
  if (edges.empty()) return false;
  for (std::uint64_t edge : edges)
    if (edges.count((edge << 32) | (edge >> 32)) == 0) return false;  // a boundary edge
  return volume > 0.0;
}

}  // namespace facet
