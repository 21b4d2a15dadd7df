// SPDX-License-Identifier: MIT
// The JSON scene loader (format: docs/SCENE_FORMAT.md). Strict by design: every field is
// optional, but every field present is type- and range-checked, unknown and duplicate keys are
// errors, and each message names the file, the field path and the value as written.
#include "facet/scene_loader.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

#include "facet/errors.hpp"
#include "facet/strict_json.hpp"
#include "io/scene_reader.hpp"

namespace facet {

namespace {

constexpr std::uintmax_t kMaxSceneFileBytes = 64u << 20;

}  // namespace

Scene parseScene(const std::string& jsonText, const std::string& source) {
  return parseScene(jsonText, source, {}, GltfOptions{});
}

Scene parseScene(const std::string& jsonText, const std::string& source,
                 const std::filesystem::path& baseDir, const GltfOptions& gltf) {
  const io::Json root = parseStrictJson(jsonText, source);
  try {
    return baseDir.empty() ? io::SceneReader(source).read(root)
                           : io::SceneReader(source, &baseDir, &gltf).read(root);
  } catch (const io::Json::exception& e) {
    // The reader checks every type before it reads a value; this is a safety net.
    throw InputError(source, "(document)", "", e.what());
  }
}

Scene loadSceneFile(const std::filesystem::path& path) {
  return loadSceneFile(path, GltfOptions{});
}

Scene loadSceneFile(const std::filesystem::path& path, const GltfOptions& gltf) {
  const std::string name = path.string();
  const std::string text = readInputFile(path, kMaxSceneFileBytes, "scene file");
  std::filesystem::path baseDir = path.parent_path();
  if (baseDir.empty()) baseDir = ".";
  return parseScene(text, name, baseDir, gltf);
}

Scene defaultScene() {
  return parseScene(defaultSceneJson(), "<default scene>");
}

}  // namespace facet
