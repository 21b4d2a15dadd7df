// Memory budgets (docs/LIMITS.md, "Memory"): what one image and one run may use, estimated from
// the sizes asked for before anything is allocated, so that a request too large is refused
// with a message naming the figure instead of ending in std::bad_alloc or the OOM killer.
#pragma once

#include <cstdint>
#include <string>

#include "facet/image.hpp"
#include "facet/mesh.hpp"
#include "facet/scene.hpp"

namespace facet {

// One image: its pixels while rendered, read back and encoded, and its scene's meshes.
inline constexpr std::uint64_t kImageMemoryBudget = 4ull << 30;
// One facet_batch run: every scene it loaded (their meshes) and the frames in flight.
inline constexpr std::uint64_t kRunMemoryBudget = 8ull << 30;

// The estimates: 20 bytes a pixel for 8-bit images (colour and depth attachments, the read-back
// copy, the host image, the encoder's buffer), 68 for float; 56 bytes a vertex and 8 an index
// (position and normal on the CPU and in the device's memory, which on lavapipe is the host's,
// and what normals and culling need while the mesh is built). With `samples` 4 the multisampled
// colour and depth attachments add 4 x (4 + 4) bytes a pixel (4 x (16 + 4) for float).
std::uint64_t imageMemoryBytes(int width, int height, OutputFormat format, int samples = 1);
std::uint64_t meshMemoryBytes(std::uint64_t vertices, std::uint64_t indices);
std::uint64_t meshMemoryBytes(const Mesh& mesh);
// Vertices and indices of a procedural shape's mesh, from its parameters (nothing is built).
std::uint64_t shapeMemoryBytes(const Shape& shape);
// Every distinct mesh of the scene, once.
std::uint64_t sceneMeshMemoryBytes(const Scene& scene);
// "4096 MiB".
std::string mebibytes(std::uint64_t bytes);

}  // namespace facet
