// Writing a Scene back out as a scene file (docs/SCENE_FORMAT.md), for tools that change a scene
// and need to record what they drew (the window's screenshots write one beside each image).
// parseScene(sceneToJson(s)) gives back `s`: every number is written so that it reads back as
// the same float, the object transform as its `matrix`, materials inline. With SceneModels the
// file also places glTF models ("models"), which loadSceneFile reads back from the file's folder.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "facet/scene.hpp"

namespace facet {

// One entry of a scene file's "models" (docs/SCENE_FORMAT.md): a glTF file placed in the scene,
// as a writer records it. Its objects are not in the Scene that is written; the reader adds them.
struct SceneModel {
  std::string file;        // as the reader resolves it: relative to the scene file's folder
  std::string name;        // its nodes are "name/node"; empty: the reader's default, the stem
  glm::mat4 matrix{1.0f};  // the placement on top of the file's node transforms (identity: none)
  std::optional<ShadingMethod> method;                              // for every object of the model
  std::vector<std::pair<std::string, Material>> overrideMaterials;  // by glTF material name
  bool lights = true;  // the file's own KHR_lights_punctual lights
};

// What a scene file holds beyond a Scene: models placed after the scene's own objects, and the
// lights that attach to a node of one of them.
struct SceneModels {
  std::vector<SceneModel> models;
  // Per light of the scene (or empty for none): the model node it is attached to, written as
  // {"node": "model/node"}; an empty entry keeps the light's own attachment.
  std::vector<std::string> lightNodes;
};

// Throws InputError for what the format cannot describe: an object whose mesh is not one of the
// procedural shapes (ShapeKind::Mesh).
std::string sceneToJson(const Scene& scene);
std::string sceneToJson(const Scene& scene, const SceneModels& models);
// The same, written to a temporary file beside `path` and renamed into place.
void writeSceneFile(const std::filesystem::path& path, const Scene& scene);
void writeSceneFile(const std::filesystem::path& path, const Scene& scene,
                    const SceneModels& models);

}  // namespace facet
