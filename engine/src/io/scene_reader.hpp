// SPDX-License-Identifier: MIT
// The JSON scene file's reader (format: docs/SCENE_FORMAT.md), used by scene_loader.cpp. Strict
// by design: every field is optional, but every field present is type- and range-checked,
// unknown and duplicate keys are errors, and each message names the file, the field path and
// the value as written. The field readers are io/json_fields.hpp's; each section of the file
// has its own source: scene_reader.cpp (the document), scene_camera_lights.cpp,
// scene_materials.cpp, scene_objects.cpp (shapes, transforms, objects) and scene_models.cpp (glTF
// models).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "facet/scene.hpp"
#include "facet/strict_json.hpp"
#include "io/json_fields.hpp"

namespace facet::io {

class SceneReader : private JsonFields {
 public:
  explicit SceneReader(const std::string& source, const std::filesystem::path* baseDir = nullptr,
                       const GltfOptions* gltf = nullptr)
      : JsonFields(source), baseDir_(baseDir), gltf_(gltf) {}

  Scene read(const Json& root);

  // A "lights" array that overrides `scene`'s lights (io/json_fields.hpp, readLights).
  std::vector<Light> lightOverrides(const Json& value, const std::string& field,
                                    const Scene& scene);

 private:
  // ---- Scene parts ------------------------------------------------------------------------

  // The camera and lights (scene_camera_lights.cpp).
  Camera camera(const Json& value, const std::string& prefix) const;
  enum class LightType { Point, Directional, Spot };
  LightType lightType(const Json& value, const std::string& prefix) const;
  std::vector<Light> lights(const Json& value, const std::string& field,
                            const std::vector<Object>& objects);
  Light light(const Json& value, const std::string& prefix, const std::vector<Object>& objects);
  void attach(const Json& value, const std::string& field, const std::vector<Object>& objects,
              Light& l) const;

  // Materials (scene_materials.cpp).
  Material material(const Json& value, const std::string& prefix) const;
  void readMaterials(const Json& value, const std::string& prefix);
  Material materialReference(const Json& value, const std::string& field) const;

  // Shapes, transforms and objects (scene_objects.cpp).
  Shape shape(const Json& value, const std::string& prefix) const;
  glm::mat4 transform(const Json& value, const std::string& prefix) const;
  Object object(const Json& value, const std::string& prefix, std::size_t index);
  void buildMeshes(std::vector<Object>& objects);

  // glTF models (scene_models.cpp; docs/SCENE_FORMAT.md, "models").
  void attachToModelNode(const Json& node, const std::string& field, Light& l) const;
  std::filesystem::path modelPath(const Json& value, const std::string& field) const;
  void model(const Json& value, const std::string& prefix, Scene& scene);

  struct ModelNode {
    int object;        // index in scene.objects, or -1: a node without a drawn mesh
    glm::dmat4 world;  // node -> world, placement included
    bool ambiguous;
  };

  const std::filesystem::path* baseDir_;
  const GltfOptions* gltf_;
  std::set<std::string> modelNames_;
  std::map<std::string, ModelNode> modelNodes_;
  std::map<std::string, Material> materials_;
  std::map<std::string, std::size_t> objectIndices_;
  std::set<std::string> ambiguousNames_;  // names of more than one object (light overrides)
  std::uint64_t meshBytes_ = 0;           // of every mesh so far (facet/limits.hpp)
};

}  // namespace facet::io
