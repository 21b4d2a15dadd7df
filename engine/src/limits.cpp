#include "facet/limits.hpp"

#include <set>

namespace facet {

std::uint64_t imageMemoryBytes(int width, int height, OutputFormat format, int samples) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(width < 0 ? 0 : width) *
                               static_cast<std::uint64_t>(height < 0 ? 0 : height);
  const bool isFloat = format == OutputFormat::Rgba32F;
  const std::uint64_t multisampled =
      samples > 1 ? static_cast<std::uint64_t>(samples) * ((isFloat ? 16u : 4u) + 4u) : 0u;
  return pixels * ((isFloat ? 68u : 20u) + multisampled);
}

std::uint64_t meshMemoryBytes(std::uint64_t vertices, std::uint64_t indices) {
  return vertices * 56u + indices * 8u;
}

std::uint64_t meshMemoryBytes(const Mesh& mesh) {
  return meshMemoryBytes(mesh.positions.size(), mesh.indices.size());
}

std::uint64_t shapeMemoryBytes(const Shape& s) {
  const auto u = [](int n) { return static_cast<std::uint64_t>(n < 0 ? 0 : n); };
  switch (s.kind) {
    case ShapeKind::Sphere:
      return meshMemoryBytes((u(s.segments) + 1) * (u(s.rings) + 1),
                             u(s.segments) * u(s.rings) * 6);
    case ShapeKind::Plane:
      return meshMemoryBytes((u(s.divisions) + 1) * (u(s.divisions) + 1),
                             u(s.divisions) * u(s.divisions) * 6);
    case ShapeKind::Cube:
      return meshMemoryBytes(24, 36);
    case ShapeKind::Torus:
      return meshMemoryBytes((u(s.majorSegments) + 1) * (u(s.minorSegments) + 1),
                             u(s.majorSegments) * u(s.minorSegments) * 6);
    case ShapeKind::Teapot: {
      const std::uint64_t patches = utahTeapotPatches().patches.size();
      return meshMemoryBytes(patches * (u(s.level) + 1) * (u(s.level) + 1),
                             patches * u(s.level) * u(s.level) * 6);
    }
    case ShapeKind::Mesh:
      return 0;
  }
  return 0;
}

std::uint64_t sceneMeshMemoryBytes(const Scene& scene) {
  std::set<const Mesh*> seen;
  std::uint64_t bytes = 0;
  for (const Object& object : scene.objects)
    if (object.mesh && seen.insert(object.mesh.get()).second)
      bytes += meshMemoryBytes(*object.mesh);
  return bytes;
}

std::string mebibytes(std::uint64_t bytes) {
  return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

}  // namespace facet
