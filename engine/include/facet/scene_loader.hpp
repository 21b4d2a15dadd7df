// Scene files: JSON, documented in docs/SCENE_FORMAT.md. Anything omitted takes its default, so
// a minimal scene is a few lines; anything present is checked, and a bad value throws
// InputError naming the file, the field and the value. Unknown fields are errors too (a typo
// must not be silently ignored).
#pragma once

#include <filesystem>
#include <string>

#include "facet/gltf.hpp"
#include "facet/scene.hpp"

namespace facet {

Scene loadSceneFile(const std::filesystem::path& path);
// `source` names the text in messages (a file name, or "<default scene>"). Without a folder to
// resolve them against, "models" (glTF files) are an error.
Scene parseScene(const std::string& jsonText, const std::string& source);
// The same, with glTF models ("models": [...], docs/SCENE_FORMAT.md) resolved against `baseDir`
// (a scene file's folder). Each model is loaded with `gltf` as its defaults; its files must lie
// inside `baseDir` or one of gltf.allowedRoots.
Scene loadSceneFile(const std::filesystem::path& path, const GltfOptions& gltf);
Scene parseScene(const std::string& jsonText, const std::string& source,
                 const std::filesystem::path& baseDir, const GltfOptions& gltf);
// The embedded default scene: the three methods side by side on the teapot and spheres.
Scene defaultScene();
const std::string& defaultSceneJson();

}  // namespace facet
