// Writing a Scene back out as a scene file (docs/SCENE_FORMAT.md), for tools that change a scene
// and need to record what they drew (the window's screenshots write one beside each image).
// parseScene(sceneToJson(s)) gives back `s`: every number is written so that it reads back as
// the same float, the object transform as its `matrix`, materials inline.
#pragma once

#include <filesystem>
#include <string>

#include "facet/scene.hpp"

namespace facet {

// Throws InputError for what the format cannot describe: an object whose mesh is not one of the
// procedural shapes (ShapeKind::Mesh).
std::string sceneToJson(const Scene& scene);
// The same, written to a temporary file beside `path` and renamed into place.
void writeSceneFile(const std::filesystem::path& path, const Scene& scene);

}  // namespace facet
