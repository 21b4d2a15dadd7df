// isClosedOutward: the topology check behind the automatic culling of hidden back faces.
#include <array>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "facet/mesh.hpp"

namespace facet {
namespace {

struct PositionKey {
  std::array<std::uint32_t, 3> bits;
  bool operator==(const PositionKey& other) const { return bits == other.bits; }
};
struct PositionHash {
  std::size_t operator()(const PositionKey& key) const noexcept {
    std::size_t hash = 1469598103934665603ull;
    for (std::uint32_t b : key.bits) hash = (hash ^ b) * 1099511628211ull;
    return hash;
  }
};

PositionKey keyOf(const glm::vec3& p) {
  PositionKey key{};
  for (int i = 0; i < 3; ++i) {
    const float value = p[i] == 0.0f ? 0.0f : p[i];  // -0 and +0 are one position
    std::memcpy(&key.bits[static_cast<std::size_t>(i)], &value, sizeof(float));
  }
  return key;
}

}  // namespace

bool isClosedOutward(const Mesh& mesh) {
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) return false;
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> welded;
  welded.reserve(mesh.positions.size());
  std::vector<std::uint32_t> id(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!std::isfinite(mesh.positions[i].x) || !std::isfinite(mesh.positions[i].y) ||
        !std::isfinite(mesh.positions[i].z))
      return false;
    id[i] = welded.emplace(keyOf(mesh.positions[i]), static_cast<std::uint32_t>(welded.size()))
                .first->second;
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
