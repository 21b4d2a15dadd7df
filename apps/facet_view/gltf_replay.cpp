#include "gltf_replay.hpp"

#include <algorithm>
#include <cmath>
#include <system_error>

namespace facet::view {
namespace {

bool sameMaterial(const Material& a, const Material& b) {
  return a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular &&
         a.emission == b.emission && a.shininess == b.shininess && a.surface == b.surface;
}

bool sameMaterial(const std::optional<Material>& a, const std::optional<Material>& b) {
  return a.has_value() == b.has_value() && (!a || sameMaterial(*a, *b));
}

std::string objectLabel(const Scene& scene, std::size_t i) {
  const std::string& name = scene.objects[i].name;
  return "objects[" + std::to_string(i) + "]" + (name.empty() ? "" : " \"" + name + "\"");
}

// The one change of placement that every object shares, or nothing when they moved apart. The
// scene file places the model as a whole: placement * (the node's world transform).
std::optional<glm::mat4> commonPlacement(const Scene& initial, const Scene& drawn) {
  bool moved = false;
  for (std::size_t i = 0; i < drawn.objects.size(); ++i)
    moved = moved || drawn.objects[i].model != initial.objects[i].model;
  if (!moved) return glm::mat4(1.0f);
  std::optional<glm::dmat4> common;
  for (std::size_t i = 0; i < drawn.objects.size(); ++i) {
    const glm::dmat4 placement =
        glm::dmat4(drawn.objects[i].model) * glm::inverse(glm::dmat4(initial.objects[i].model));
    if (!common) {
      common = placement;
      continue;
    }
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (std::abs(placement[c][r] - (*common)[c][r]) > 1e-5 * (1.0 + std::abs((*common)[c][r])))
          return std::nullopt;
  }
  glm::mat4 placement(*common);
  // Affine, as the reader requires exactly; the rounding of the inverse is not a projection.
  placement[0][3] = placement[1][3] = placement[2][3] = 0.0f;
  placement[3][3] = 1.0f;
  return placement;
}

// The name by which a scene file attaches a light to object `i` ("node" of "model/node"), or
// empty when the reader would not find that object under it: an unnamed node, a name that two
// nodes share, a mirroring node, or an object that is not the node's first primitive.
std::string nodeNameOf(const GltfModel& loaded, std::size_t i) {
  if (i >= loaded.objectNodes.size()) return {};
  const int index = loaded.objectNodes[i];
  if (index < 0 || static_cast<std::size_t>(index) >= loaded.nodes.size()) return {};
  const GltfNode& node = loaded.nodes[static_cast<std::size_t>(index)];
  if (node.name.empty() || node.object != static_cast<int>(i)) return {};
  if (glm::determinant(glm::dmat3(node.world)) < 0.0) return {};
  for (std::size_t n = 0; n < loaded.nodes.size(); ++n)
    if (static_cast<int>(n) != index && loaded.nodes[n].inScene &&
        loaded.nodes[n].name == node.name)
      return {};
  return node.name;
}

// The light carried into the world: what a light on an object is at this frame.
Light inWorld(const Scene& scene, Light light) {
  const glm::dmat4 model(scene.objects.at(static_cast<std::size_t>(light.node)).model);
  glm::dvec4 p = model * glm::dvec4(light.position);
  if (!light.directional()) p /= p.w;
  light.position = glm::vec4(p);
  const glm::dvec3 axis = glm::dmat3(model) * glm::dvec3(light.spotDirection);
  if (glm::length(axis) > 1e-12) light.spotDirection = glm::vec3(glm::normalize(axis));
  light.attachment = LightAttachment::World;
  light.node = -1;
  return light;
}

void describeModelPath(const std::filesystem::path& modelFile,
                       const std::filesystem::path& outputDir, SceneModel& model,
                       GltfReplay& replay) {
  std::error_code error;
  const std::filesystem::path file = std::filesystem::weakly_canonical(modelFile, error);
  const std::filesystem::path folder =
      error ? std::filesystem::path() : std::filesystem::weakly_canonical(outputDir, error);
  const std::filesystem::path relative =
      error ? std::filesystem::path() : file.lexically_relative(folder);
  const std::string text = relative.generic_string();
  if (relative.empty()) {
    replay.problems.push_back("the model's path " + modelFile.string() +
                              " has no path relative to the output folder");
    return;
  }
  // A scene file's model path is a relative URI: no scheme, no backslash, no control character.
  const bool plain = std::none_of(text.begin(), text.end(), [](char c) {
    return c == '\\' || c == ':' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  });
  if (!plain) {
    replay.problems.push_back("the model's path " + text +
                              " has a ':', a '\\' or a control character, which a scene "
                              "file's \"models\" path may not");
    return;
  }
  model.file = text;
  if (*relative.begin() == "..") replay.allowRoot = file.parent_path();
}

void describeMaterials(const GltfModel& loaded, const Scene& drawn, SceneModel& model,
                       GltfReplay& replay) {
  const Scene& initial = loaded.scene;
  // glTF material index -> the material every object made of it is drawn with now.
  std::vector<std::optional<Material>> replaced(loaded.materialNames.size());
  for (std::size_t i = 0; i < drawn.objects.size(); ++i) {
    const Object& now = drawn.objects[i];
    const Object& before = initial.objects[i];
    if (!sameMaterial(now.backMaterial, before.backMaterial)) {
      replay.problems.push_back(objectLabel(drawn, i) +
                                ": its back material changed, which a \"models\" entry cannot "
                                "state");
      continue;
    }
    if (sameMaterial(now.material, before.material)) continue;
    const int index = i < loaded.objectMaterials.size() ? loaded.objectMaterials[i] : -1;
    const std::string why =
        objectLabel(drawn, i) + ": its material changed (shininess or " + "translucency), but ";
    if (before.material.surface) {
      replay.problems.push_back(why + "it is a glTF material (evaluated per fragment), which a " +
                                "scene file's material cannot state");
    } else if (index < 0 || static_cast<std::size_t>(index) >= loaded.materialNames.size()) {
      replay.problems.push_back(
          why + "it is glTF's default material, which \"override_materials\" " + "cannot name");
    } else if (loaded.materialNames[static_cast<std::size_t>(index)].empty() ||
               std::count(loaded.materialNames.begin(), loaded.materialNames.end(),
                          loaded.materialNames[static_cast<std::size_t>(index)]) > 1) {
      replay.problems.push_back(why + "its glTF material has no name of its own, which " +
                                "\"override_materials\" needs");
    } else {
      replaced[static_cast<std::size_t>(index)] = now.material;
    }
  }
  if (!replay.problems.empty()) return;
  // An override replaces the material of every object made of it, so all must agree.
  for (std::size_t i = 0; i < drawn.objects.size(); ++i) {
    const int index = i < loaded.objectMaterials.size() ? loaded.objectMaterials[i] : -1;
    if (index < 0 || !replaced[static_cast<std::size_t>(index)]) continue;
    if (!sameMaterial(drawn.objects[i].material, *replaced[static_cast<std::size_t>(index)]))
      replay.problems.push_back(
          objectLabel(drawn, i) + " shares the glTF material \"" +
          loaded.materialNames[static_cast<std::size_t>(index)] +
          "\" with an object whose material changed: \"override_materials\" replaces it on both");
  }
  for (std::size_t m = 0; m < replaced.size(); ++m)
    if (replaced[m]) model.overrideMaterials.emplace_back(loaded.materialNames[m], *replaced[m]);
}

}  // namespace

GltfReplay describeGltfFrame(const GltfModel& loaded, const std::filesystem::path& modelFile,
                             const Scene& drawn, const std::filesystem::path& outputDir) {
  GltfReplay replay;
  const Scene& initial = loaded.scene;
  if (drawn.objects.size() != initial.objects.size()) {
    replay.problems.push_back("the frame has other objects than the model");
    return replay;
  }
  SceneModel model;
  const std::string stem = modelFile.stem().string();
  model.name = stem.empty() ? "model" : stem;
  describeModelPath(modelFile, outputDir, model, replay);

  // The frame's globals and camera as they are; the model's objects come from the file.
  replay.scene = drawn;
  replay.scene.objects.clear();

  for (std::size_t i = 0; i < drawn.objects.size(); ++i) {
    const Object& now = drawn.objects[i];
    const Object& before = initial.objects[i];
    if (now.mesh != before.mesh)
      replay.problems.push_back(objectLabel(drawn, i) + ": its mesh was rebuilt");
    if (now.cull != before.cull)
      replay.problems.push_back(objectLabel(drawn, i) +
                                ": back-face culling switched (b); a \"models\" entry culls as "
                                "each glTF material's doubleSided says");
    if (now.twoSided != before.twoSided)
      replay.problems.push_back(objectLabel(drawn, i) +
                                ": two-sided lighting switched (t); a \"models\" entry lights as "
                                "each glTF material's doubleSided says");
  }

  if (const auto placement = commonPlacement(initial, drawn))
    model.matrix = *placement;
  else
    replay.problems.push_back(
        "an object of the model moved on its own; a \"models\" entry places the model as a whole");

  // One method for every object (the viewer's override), or each as loaded.
  bool unchanged = true;
  bool uniform = true;
  for (std::size_t i = 0; i < drawn.objects.size(); ++i) {
    unchanged = unchanged && drawn.objects[i].method == initial.objects[i].method;
    uniform = uniform && drawn.objects[i].method == drawn.objects.front().method;
  }
  if (!unchanged) {
    if (uniform && drawn.objects.front().method)
      model.method = drawn.objects.front().method;
    else
      replay.problems.push_back("the objects' methods changed one by one");
  }

  describeMaterials(loaded, drawn, model, replay);

  // The lights as drawn, each in its frame; the file's own are not added again. A light on an
  // object is attached to its node by name where the reader can find it, else written where it
  // is in this frame.
  model.lights = false;
  for (std::size_t l = 0; l < drawn.lights.size(); ++l) {
    const Light& light = drawn.lights[l];
    std::string node;
    if (light.falloff != LightFalloff::Lecture)
      replay.problems.push_back("lights[" + std::to_string(l) +
                                "] falls off as glTF says, which a scene file's light cannot "
                                "state (only a model's own lights can)");
    if (light.attachment == LightAttachment::Node) {
      const std::string name = nodeNameOf(loaded, static_cast<std::size_t>(light.node));
      if (name.empty())
        replay.scene.lights[l] = inWorld(drawn, light);
      else
        node = model.name + "/" + name;
    }
    replay.models.lightNodes.push_back(node);
  }
  replay.models.models.push_back(std::move(model));
  return replay;
}

}  // namespace facet::view
