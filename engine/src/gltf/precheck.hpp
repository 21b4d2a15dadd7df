// The checks made before tinygltf sees a byte: the GLB container's layout, the JSON's nesting,
// the sizes of every top-level array, every index that names another entry, every byte range of
// a buffer view, every buffer URI, and the validation rules of docs/GLTF.md that need only the
// JSON (required members, dependencies, empty entities, misplaced extensions, integers written
// 1.0). tinygltf 2.7 trusts several of these (an image's buffer view offset, the BIN chunk's
// header, deeply nested "extras"), so they are settled here first, and each failure names the
// glTF field as a JSON path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "facet/gltf.hpp"

namespace facet::gltf {

struct GlbLayout {
  std::size_t length = 0;      // the GLB's own length (the bytes to hand to tinygltf)
  std::size_t jsonOffset = 0;  // of the JSON chunk's data
  std::size_t jsonLength = 0;
  std::size_t binLength = 0;  // 0: no BIN chunk
};

bool looksLikeGlb(const std::uint8_t* bytes, std::size_t size);
GlbLayout checkGlb(const std::uint8_t* bytes, std::size_t size, const std::string& source);

// The document to hand to tinygltf instead of the file's JSON (precheckDocument).
struct AmendedDocument {
  std::string json;
  // Accessors that primitives read as indices and that have no bufferView (all zeros, but for
  // their sparse elements): tinygltf 2.7 refuses such a primitive, so `json` points them at a
  // buffer view over a one-byte buffer, both added at the end of their arrays, which the loader
  // removes again (and the accessors' bufferView with them) once tinygltf has read the file.
  std::vector<std::size_t> viewlessIndices;
};

// Throws InputError for the first problem; appends what Facet will ignore to `warnings`. The
// JSON is read in one pass (parseJsonDocument: linear in its length, a key given twice in one
// object refused); when `jsonValues` is set, the number of values built is added there.
// Returns the document to hand to tinygltf instead of `json` when valid glTF had to be amended
// for it (docs/GLTF.md, "Validation rules": integers written 1.0, a buffer without a uri that
// nothing uses, a data URI without ";base64", an accessor type nothing reads, indices without
// a buffer view); the values that Facet draws from are never changed.
std::optional<AmendedDocument> precheckDocument(const char* json, std::size_t length,
                                                const std::string& source, const GltfLimits& limits,
                                                bool binary, std::size_t binLength,
                                                bool allowParentSegments,
                                                std::vector<std::string>& warnings,
                                                std::size_t* jsonValues = nullptr);

// The GLB with its JSON chunk replaced by `json` (the BIN chunk copied as it is).
std::vector<std::uint8_t> rebuildGlb(const std::uint8_t* bytes, const GlbLayout& layout,
                                     const std::string& json);

}  // namespace facet::gltf
