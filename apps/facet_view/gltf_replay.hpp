// What a screenshot of a glTF model shown directly (`facet_view model.glb`) records beside its
// image: a scene file that places the model through "models" (docs/SCENE_FORMAT.md) with the
// frame's camera, lights and switches, so that `facet NAME.json` draws the same picture. The
// model's meshes cannot be written into a scene file; a reference to the file can. Some changes
// the viewer can make have no words in a "models" entry (one object of several moved, culling
// switched on for every object); for those the description lists what it cannot say, and no
// scene file is written rather than one that draws something else.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "facet/gltf.hpp"
#include "facet/scene.hpp"
#include "facet/scene_writer.hpp"

namespace facet::view {

struct GltfReplay {
  Scene scene;  // the frame's globals, camera and lights; no objects of its own
  SceneModels models;
  // Set when the model lies outside the output folder: the file is written with "..", which
  // the replay accepts only with `facet NAME.json --allow-root <this folder>`.
  std::optional<std::filesystem::path> allowRoot;
  // What the scene format cannot say about the frame; when any, nothing is to be written.
  std::vector<std::string> problems;
};

// `loaded`: the model as the viewer loaded it from `modelFile` (its scene is where the viewer
// started); `drawn`: the frame as drawn (Controls::drawnScene()); `outputDir`: where the scene
// file goes, which the model's path is written relative to.
GltfReplay describeGltfFrame(const GltfModel& loaded, const std::filesystem::path& modelFile,
                             const Scene& drawn, const std::filesystem::path& outputDir);

}  // namespace facet::view
