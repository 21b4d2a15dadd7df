// What one glTF load did, counted step by step for the tests that prove the loader linear in its
// input (tests/unit/gltf_limits_test.cpp) and that its limits are checked before the work they
// bound. The public entry points (facet/gltf.hpp) call parseGltfCounted with no counter.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "facet/gltf.hpp"

namespace facet::gltf {

struct LoadWork {
  std::size_t jsonValues = 0;           // values the precheck's JSON reader built
  std::size_t nodesVisited = 0;         // nodes the scene's tree walk visited (once each)
  std::size_t primitivesCounted = 0;    // primitives of those nodes' meshes, instances included
  std::size_t primitivesConverted = 0;  // distinct primitives converted to meshes
  std::size_t objectsMade = 0;          // objects added to the scene
};

// parseGltf (facet/gltf.hpp), adding its work to `work` when set.
GltfModel parseGltfCounted(const std::uint8_t* bytes, std::size_t size, const std::string& source,
                           const std::filesystem::path& baseDir, const GltfOptions& options,
                           LoadWork* work);

}  // namespace facet::gltf
