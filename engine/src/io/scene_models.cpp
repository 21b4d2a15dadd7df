// SPDX-License-Identifier: MIT
#include <optional>
#include <system_error>

#include "facet/limits.hpp"
#include "gltf/uri_rules.hpp"
#include "io/scene_reader.hpp"
#include "scene_rules/scene_checks.hpp"

namespace facet::io {

namespace {

const Words kModelKeys = {"name",          "file",     "scene",
                          "translate",     "rotate",   "scale",
                          "matrix",        "material", "override_materials",
                          "method",        "normals",  "crease_angle",
                          "light_falloff", "lights"};

}  // namespace

// A light on "model/node": moves with the node's object, or, for a node that draws nothing
// (or mirrors), is placed where the node is.
void SceneReader::attachToModelNode(const Json& node, const std::string& field, Light& l) const {
  const std::string& name = node.get_ref<const std::string&>();
  const auto it = modelNodes_.find(name);
  if (it == modelNodes_.end()) {
    fail(field, node,
         "no object has this name, and no model node either (a model's node is "
         "\"model name/node name\")");
  }
  if (it->second.ambiguous) {
    fail(field, node, "more than one node of the model has this name");
  }
  if (it->second.object >= 0) {
    l.attachment = LightAttachment::Node;
    l.node = it->second.object;
    return;
  }
  const glm::dmat4& world = it->second.world;
  l.attachment = LightAttachment::World;
  l.position = glm::vec4(world * glm::dvec4(l.position));
  l.spotDirection = glm::vec3(glm::dmat3(world) * glm::dvec3(l.spotDirection));
}

std::filesystem::path SceneReader::modelPath(const Json& value, const std::string& field) const {
  const std::string& file = string(value, field);
  if (!baseDir_ || !gltf_) {
    fail(field, value, "models are loaded only from a scene file (loadSceneFile)");
  }
  if (!isGltfPath(file)) fail(field, value, "expected a .gltf or .glb file");
  if (const auto problem = gltf::uriProblem(file, !gltf_->allowedRoots.empty())) {
    fail(field, value, *problem);
  }
  const std::filesystem::path path = *baseDir_ / file;
  std::error_code error;
  const auto resolved = std::filesystem::weakly_canonical(path, error);
  bool inside = false;
  std::vector<std::filesystem::path> roots{*baseDir_};
  roots.insert(roots.end(), gltf_->allowedRoots.begin(), gltf_->allowedRoots.end());
  for (const auto& root : roots) {
    const auto canonicalRoot = std::filesystem::weakly_canonical(root, error);
    const auto relative = resolved.lexically_relative(canonicalRoot);
    if (!relative.empty() && *relative.begin() != "..") inside = true;
  }
  if (!inside)
    fail(field, value, "resolves outside the scene file's folder and every allowed root");
  if (const auto problem = specialFileProblem(path, "glTF file")) fail(field, value, *problem);
  return path;
}

void SceneReader::model(const Json& value, const std::string& prefix, Scene& scene) {
  requireObject(value, prefix);
  checkKeys(value, prefix, kModelKeys);
  const Json* file = find(value, "file");
  if (!file) {
    throw InputError(source(), jsonMember(prefix, "file"), "(missing)",
                     "a model needs its glTF file, relative to the scene file");
  }
  const std::filesystem::path path = modelPath(*file, jsonMember(prefix, "file"));
  std::string name = path.stem().string();
  if (const Json* v = find(value, "name")) {
    name = string(*v, jsonMember(prefix, "name"));
    if (name.empty()) fail(jsonMember(prefix, "name"), *v, "a model name must not be empty");
  }
  if (!modelNames_.insert(name).second || objectIndices_.count(name)) {
    fail(jsonMember(prefix, find(value, "name") ? "name" : "file"),
         find(value, "name") ? *find(value, "name") : *file,
         "another model or object already has the name \"" + name + "\"");
  }

  GltfOptions options = *gltf_;
  options.headlightWhenUnlit = false;
  options.root = *baseDir_;
  if (const Json* v = find(value, "scene")) {
    const std::string field = jsonMember(prefix, "scene");
    options.scene = v->is_number_integer() ? std::to_string(integer(*v, field)) : string(*v, field);
  }
  if (const Json* v = find(value, "normals")) {
    options.missingNormals =
        keyword<GltfNormals>(*v, jsonMember(prefix, "normals"),
                             {{"flat", GltfNormals::Flat}, {"smooth", GltfNormals::Smooth}});
  }
  if (const Json* v = find(value, "crease_angle")) {
    const std::string field = jsonMember(prefix, "crease_angle");
    options.creaseAngleDegrees = floatNumber(*v, field);
    if (options.creaseAngleDegrees < 0.0f || options.creaseAngleDegrees > 180.0f)
      fail(field, *v, "must be in [0, 180] degrees");
  }
  if (const Json* v = find(value, "light_falloff")) {
    options.lightFalloff =
        keyword<LightFalloff>(*v, jsonMember(prefix, "light_falloff"),
                              {{"lecture", LightFalloff::Lecture}, {"gltf", LightFalloff::Gltf}});
  }
  bool withLights = true;
  if (const Json* v = find(value, "lights")) withLights = boolean(*v, jsonMember(prefix, "lights"));
  const glm::mat4 placement = transform(value, prefix);
  std::optional<Material> everything;
  if (const Json* v = find(value, "material"))
    everything = materialReference(*v, jsonMember(prefix, "material"));
  std::optional<ShadingMethod> objectMethod;
  if (const Json* v = find(value, "method"))
    objectMethod = method(*v, jsonMember(prefix, "method"));

  GltfModel loaded = loadGltf(path, options);
  const std::uint64_t modelBytes = sceneMeshMemoryBytes(loaded.scene);
  if (meshBytes_ + modelBytes > kImageMemoryBudget) {
    fail(jsonMember(prefix, "file"), *file,
         "its meshes need about " + mebibytes(modelBytes) + ", and the scene's meshes before " +
             "it " + mebibytes(meshBytes_) + "; one image may use at most " +
             mebibytes(kImageMemoryBudget) + " (docs/LIMITS.md)");
  }
  meshBytes_ += modelBytes;

  std::map<std::string, Material> overrides;
  if (const Json* v = find(value, "override_materials")) {
    const std::string field = jsonMember(prefix, "override_materials");
    requireObject(*v, field);
    for (const auto& [gltfName, reference] : v->items()) {
      const auto known =
          std::find(loaded.materialNames.begin(), loaded.materialNames.end(), gltfName);
      if (known == loaded.materialNames.end()) {
        std::string names;
        for (const std::string& n : loaded.materialNames) names += (names.empty() ? "" : ", ") + n;
        fail(jsonMember(field, gltfName), reference,
             "the model has no material of this name (its materials: " +
                 (names.empty() ? "none" : names) + ")");
      }
      overrides.emplace(gltfName, materialReference(reference, jsonMember(field, gltfName)));
    }
  }

  const std::size_t offset = scene.objects.size();
  const glm::dmat4 place(placement);
  for (std::size_t i = 0; i < loaded.scene.objects.size(); ++i) {
    Object object = std::move(loaded.scene.objects[i]);
    object.model = glm::mat4(place * glm::dmat4(object.model));
    detail::checkModelMatrix(object.model, source(), jsonMember(prefix, "matrix"));
    const int gltfMaterial = loaded.objectMaterials[i];
    if (gltfMaterial >= 0) {
      const auto it = overrides.find(loaded.materialNames[static_cast<std::size_t>(gltfMaterial)]);
      if (it != overrides.end()) object.material = it->second;
    }
    if (everything) object.material = *everything;
    if (objectMethod) object.method = objectMethod;
    object.name = name + "/" + object.name;
    scene.objects.push_back(std::move(object));
  }
  for (const GltfNode& node : loaded.nodes) {
    if (!node.inScene || node.name.empty()) continue;
    const std::string key = name + "/" + node.name;
    const glm::dmat4 world = place * node.world;
    const bool mirrored = glm::determinant(glm::dmat3(node.world)) < 0.0;
    ModelNode entry{node.object >= 0 && !mirrored ? static_cast<int>(offset) + node.object : -1,
                    world, false};
    const auto [it, inserted] = modelNodes_.emplace(key, entry);
    if (!inserted) it->second.ambiguous = true;
  }
  if (withLights) {
    for (Light light : loaded.scene.lights) {
      if (light.attachment == LightAttachment::Node) {
        light.node += static_cast<int>(offset);
      } else if (light.attachment == LightAttachment::World) {
        light.position = glm::vec4(place * glm::dvec4(light.position));
        light.spotDirection = glm::vec3(glm::dmat3(place) * glm::dvec3(light.spotDirection));
      }
      scene.lights.push_back(light);
    }
  }
}

}  // namespace facet::io
