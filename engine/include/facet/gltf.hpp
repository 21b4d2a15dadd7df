// glTF 2.0 input (.gltf with external or embedded buffers, and .glb), read through tinygltf and
// mapped onto Facet's scene: every triangle primitive becomes an Object (ShapeKind::Mesh, model =
// its node's world transform), KHR_lights_punctual lights become Lights, and a camera of the
// file (or one that frames the scene) becomes the Camera. The mapping of materials, lights and
// cameras, the path rules and the limits are in docs/GLTF.md.
//
// Hostile files are expected: the loader reads no file outside the model's folder (or a root
// named in GltfOptions::allowedRoots), checks every index and byte range before it reads, caps
// sizes and counts, and decodes only the PNG and JPEG images that drawn materials use, each
// after its header has been checked against the texture limits. Every problem is an InputError
// naming the file, the glTF field (as a JSON path: "accessors[3].count", "images[2].uri") and
// the value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "facet/scene.hpp"

namespace facet {

// Where a primitive without NORMAL gets its normals.
enum class GltfNormals {
  Flat,    // one normal per triangle, as the glTF specification requires
  Smooth,  // the lecture's averaging of the faces around a position, split at the crease angle
};

struct GltfLimits {
  std::uint64_t maxFileBytes = 256ull << 20;         // the .gltf / .glb and each external buffer
  std::uint64_t maxTotalBufferBytes = 512ull << 20;  // all buffers and image files together
  std::size_t maxJsonDepth = 64;                     // nesting of the JSON
  std::size_t maxElements = 100000;  // entries of any one top-level array (nodes, accessors, ...)
  std::uint64_t maxVertices = 16u << 20;   // after conversion, all primitives together
  std::uint64_t maxTriangles = 16u << 20;  // after conversion, all primitives together
  std::size_t maxObjects = 65536;          // primitives drawn (instances included)
  // Textures, checked on each image's header before any pixel is decoded.
  int maxTextureSide = 16384;                    // texels along either side of one image
  std::uint64_t maxTextureTexels = 64ull << 20;  // width * height of one image
  std::uint64_t maxTotalTexels = 256ull << 20;   // all images decoded for the model (1 GiB)
};

struct GltfOptions {
  // The glTF scene to load, by index ("1") or name; empty: the file's "scene", else scene 0,
  // else every root node.
  std::string scene;
  // The camera, by index ("0") or name; empty: the first camera met in the scene's node tree,
  // else one that frames the scene's bounds (docs/GLTF.md).
  std::string camera;
  GltfNormals missingNormals = GltfNormals::Flat;
  float creaseAngleDegrees = 45.0f;  // Smooth: faces meeting at a sharper angle keep an edge
  LightFalloff lightFalloff = LightFalloff::Lecture;
  // A headlight (and a little global ambient) when the file has no lights of its own, so that a
  // model without lights is visible. Scene files turn it off.
  bool headlightWhenUnlit = true;
  // External buffers must lie inside this folder (default: the glTF file's own folder) or one
  // of `allowedRoots`.
  std::optional<std::filesystem::path> root;
  std::vector<std::filesystem::path> allowedRoots;
  GltfLimits limits;
};

// A node of the file, for attaching lights and placing things (scene files use it).
struct GltfNode {
  std::string name;       // as in the file; may be empty or shared with other nodes
  bool inScene = false;   // reached from the loaded scene's roots
  glm::dmat4 world{1.0};  // node -> world (only meaningful when inScene)
  int object = -1;        // index in GltfModel::scene.objects of its first primitive, or -1
};

struct GltfModel {
  Scene scene;
  std::vector<GltfNode> nodes;             // indexed as the file's "nodes"
  std::vector<int> objectNodes;            // per scene.objects entry: its glTF node
  std::vector<int> objectMaterials;        // per scene.objects entry: its glTF material, -1 default
  std::vector<std::string> materialNames;  // the file's "materials", by index
  std::vector<std::string> warnings;       // what was not used: primitives, extensions, ...
  bool cameraFromFile = false;
};

// True for a path ending in .gltf or .glb (any case).
bool isGltfPath(const std::filesystem::path& path);

// Loads a .gltf or .glb file.
GltfModel loadGltf(const std::filesystem::path& path, const GltfOptions& options = {});

// Loads a glTF from memory (the .gltf text or the .glb bytes). `source` names it in messages;
// external buffers resolve against `baseDir` and must lie inside options.root (default
// `baseDir`) or options.allowedRoots. An empty `baseDir` allows no external files at all.
GltfModel parseGltf(const std::uint8_t* bytes, std::size_t size, const std::string& source,
                    const std::filesystem::path& baseDir, const GltfOptions& options = {});

// The lecture's mapping of glTF's roughness to Blinn-Phong's shininess (docs/GLTF.md):
// alpha = roughness^2, shininess = 2 / alpha^2 - 2, capped at kGltfMaxShininess.
inline constexpr float kGltfMaxShininess = 8192.0f;
float shininessFromRoughness(float roughness);

// The lecture's spot exponent for a glTF cone (docs/GLTF.md): the exponent e for which
// cos(theta)^e is 1/2 at the angle where glTF's smooth cone is 1/2.
float spotExponentFromCone(float innerRadians, float outerRadians);

}  // namespace facet
