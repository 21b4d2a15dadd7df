// SPDX-License-Identifier: MIT
#include "io/scene_reader.hpp"

#include "facet/limits.hpp"

namespace facet::io {

namespace {

const Words kSceneKeys = {"method", "background", "ambient", "camera",        "materials",
                          "lights", "objects",    "models",  "gouraud_clamp", "samples"};

}  // namespace

Scene SceneReader::read(const Json& root) {
  if (!root.is_object()) {
    fail("(document)", root, "a scene file is one JSON object: {\"objects\": [...], ...}");
  }
  checkKeys(root, "", kSceneKeys);
  Scene scene;
  if (const Json* v = find(root, "method")) scene.method = method(*v, "method");
  if (const Json* v = find(root, "background")) scene.background = color(*v, "background");
  if (const Json* v = find(root, "samples")) {
    const double n = number(*v, "samples");
    if (n != 1.0 && n != 4.0) fail("samples", *v, "must be 1 or 4");
    scene.samples = static_cast<int>(n);
  }
  if (const Json* v = find(root, "gouraud_clamp")) {
    scene.gouraudClamp = keyword<GouraudClamp>(
        *v, "gouraud_clamp",
        {{"fragment", GouraudClamp::Fragment}, {"vertex", GouraudClamp::Vertex}});
  }
  if (const Json* v = find(root, "ambient")) scene.globalAmbient = color(*v, "ambient");
  if (const Json* v = find(root, "camera")) scene.camera = camera(*v, "camera");
  if (const Json* v = find(root, "materials")) readMaterials(*v, "materials");
  // Objects before lights, so that a light can attach to an object written after it.
  if (const Json* v = find(root, "objects")) {
    requireArray(*v, "objects");
    for (std::size_t i = 0; i < v->size(); ++i) {
      scene.objects.push_back(object((*v)[i], jsonElement("objects", i), scene.objects.size()));
    }
    buildMeshes(scene.objects);
  }
  if (const Json* v = find(root, "models")) {
    requireArray(*v, "models");
    for (std::size_t i = 0; i < v->size(); ++i) model((*v)[i], jsonElement("models", i), scene);
  }
  // After the models' own lights (scene_models.cpp).
  if (const Json* v = find(root, "lights")) {
    for (Light& l : lights(*v, "lights", scene.objects)) scene.lights.push_back(l);
  }
  validateScene(scene, source());
  return scene;
}

}  // namespace facet::io
