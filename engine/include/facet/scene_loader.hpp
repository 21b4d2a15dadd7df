// Scene files: JSON, documented in docs/SCENE_FORMAT.md. Anything omitted takes its default, so
// a minimal scene is a few lines; anything present is checked, and a bad value throws
// InputError naming the file, the field and the value. Unknown fields are errors too (a typo
// must not be silently ignored).
#pragma once

#include <filesystem>
#include <string>

#include "facet/scene.hpp"

namespace facet {

Scene loadSceneFile(const std::filesystem::path& path);
// `source` names the text in messages (a file name, or "<default scene>").
Scene parseScene(const std::string& jsonText, const std::string& source);
// The embedded default scene: the three methods side by side on the teapot and spheres.
Scene defaultScene();
const std::string& defaultSceneJson();

}  // namespace facet
