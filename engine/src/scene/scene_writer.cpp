#include "facet/scene_writer.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "facet/errors.hpp"

namespace facet {
namespace {

using Json = nlohmann::ordered_json;

// A float widened to double prints with 17 significant digits, which read back as that float.
Json number(float value) {
  return static_cast<double>(value);
}

Json vec3(const glm::vec3& v) {
  return Json::array({number(v.x), number(v.y), number(v.z)});
}

Json vec4(const glm::vec4& v) {
  return Json::array({number(v.x), number(v.y), number(v.z), number(v.w)});
}

Json matrix(const glm::mat4& m) {
  Json out = Json::array();
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row) out.push_back(number(m[column][row]));
  return out;
}

Json material(const Material& m) {
  Json out = Json::object();
  out["ambient"] = vec4(m.ambient);
  out["diffuse"] = vec4(m.diffuse);
  out["specular"] = vec4(m.specular);
  out["emission"] = vec4(m.emission);
  out["shininess"] = number(m.shininess);
  return out;
}

void shape(const Shape& s, std::size_t index, Json& out) {
  out["shape"] = toString(s.kind);
  switch (s.kind) {
    case ShapeKind::Sphere:
      out["segments"] = s.segments;
      out["rings"] = s.rings;
      out["radius"] = number(s.radius);
      return;
    case ShapeKind::Plane:
      out["size"] = number(s.size);
      out["divisions"] = s.divisions;
      return;
    case ShapeKind::Cube:
      out["size"] = number(s.size);
      return;
    case ShapeKind::Torus:
      out["major_radius"] = number(s.majorRadius);
      out["minor_radius"] = number(s.minorRadius);
      out["major_segments"] = s.majorSegments;
      out["minor_segments"] = s.minorSegments;
      return;
    case ShapeKind::Teapot:
      out["level"] = s.level;
      return;
    case ShapeKind::Mesh:
      break;
  }
  throw InputError("<scene>", "objects[" + std::to_string(index) + "].shape", toString(s.kind),
                   "a mesh from a file cannot be written into a scene file");
}

Json object(const Object& o, std::size_t index) {
  Json out = Json::object();
  if (!o.name.empty()) out["name"] = o.name;
  shape(o.shape, index, out);
  out["material"] = material(o.material);
  if (o.method) out["method"] = toString(*o.method);
  out["cull"] = toString(o.cull);
  out["two_sided"] = o.twoSided;
  if (o.twoSided && o.backMaterial) out["back_material"] = material(*o.backMaterial);
  out["matrix"] = matrix(o.model);
  return out;
}

Json light(const Light& l, const std::string& modelNode) {
  Json out = Json::object();
  out["type"] = l.directional() ? "directional" : l.spot() ? "spot" : "point";
  if (l.directional())
    out["direction"] = vec3(glm::vec3(l.position));
  else
    out["position"] = vec3(glm::vec3(l.position) / l.position.w);
  switch (modelNode.empty() ? l.attachment : LightAttachment::Node) {
    case LightAttachment::World:
      out["attach"] = "world";
      break;
    case LightAttachment::Camera:
      out["attach"] = "camera";
      break;
    case LightAttachment::Node:
      out["attach"] = modelNode.empty() ? Json{{"node", l.node}} : Json{{"node", modelNode}};
      break;
  }
  out["ambient"] = vec4(l.ambient);
  out["diffuse"] = vec4(l.diffuse);
  out["specular"] = vec4(l.specular);
  if (!l.directional()) out["attenuation"] = vec3(l.attenuation);
  if (l.spot()) {
    out["spot_direction"] = vec3(l.spotDirection);
    out["spot_cutoff"] = number(l.spotCutoffDegrees);
    out["spot_exponent"] = number(l.spotExponent);
  }
  return out;
}

Json model(const SceneModel& m) {
  Json out = Json::object();
  if (!m.name.empty()) out["name"] = m.name;
  out["file"] = m.file;
  if (m.matrix != glm::mat4(1.0f)) out["matrix"] = matrix(m.matrix);
  if (m.method) out["method"] = toString(*m.method);
  if (!m.overrideMaterials.empty()) {
    Json overrides = Json::object();
    for (const auto& [name, replacement] : m.overrideMaterials)
      overrides[name] = material(replacement);
    out["override_materials"] = std::move(overrides);
  }
  out["lights"] = m.lights;
  return out;
}

}  // namespace

std::string sceneToJson(const Scene& scene) {
  return sceneToJson(scene, SceneModels{});
}

std::string sceneToJson(const Scene& scene, const SceneModels& models) {
  Json out = Json::object();
  out["method"] = toString(scene.method);
  if (scene.samples != 1) out["samples"] = scene.samples;
  if (scene.gouraudClamp != GouraudClamp::Fragment)
    out["gouraud_clamp"] = toString(scene.gouraudClamp);
  out["background"] = vec4(scene.background);
  out["ambient"] = vec4(scene.globalAmbient);
  const Camera& c = scene.camera;
  Json camera = Json::object();
  camera["position"] = vec3(c.position);
  camera["target"] = vec3(c.target);
  camera["up"] = vec3(c.up);
  camera["projection"] =
      c.projection == Camera::Projection::Orthographic ? "orthographic" : "perspective";
  camera["fov_y"] = number(c.fovYDegrees);
  camera["ortho_height"] = number(c.orthoHeight);
  camera["near"] = number(c.nearPlane);
  camera["far"] = number(c.farPlane);
  out["camera"] = std::move(camera);
  Json objects = Json::array();
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    objects.push_back(object(scene.objects[i], i));
  out["objects"] = std::move(objects);
  if (!models.models.empty()) {
    Json entries = Json::array();
    for (const SceneModel& m : models.models) entries.push_back(model(m));
    out["models"] = std::move(entries);
  }
  Json lights = Json::array();
  for (std::size_t i = 0; i < scene.lights.size(); ++i)
    lights.push_back(
        light(scene.lights[i], i < models.lightNodes.size() ? models.lightNodes[i] : ""));
  out["lights"] = std::move(lights);
  return out.dump(2) + "\n";
}

void writeSceneFile(const std::filesystem::path& path, const Scene& scene) {
  writeSceneFile(path, scene, SceneModels{});
}

void writeSceneFile(const std::filesystem::path& path, const Scene& scene,
                    const SceneModels& models) {
  const std::string text = sceneToJson(scene, models);
  const std::filesystem::path temporary =
      path.parent_path() / (".tmp-" + std::to_string(::getpid()) + "-" + path.filename().string());
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file)
      throw InputError(path.string(), "file", path.string(), "cannot be opened for writing");
    file.write(text.data(), static_cast<std::streamsize>(text.size()));
    file.close();
    if (!file) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw InputError(path.string(), "file", path.string(), "could not be written");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw InputError(path.string(), "file", path.string(),
                     "cannot be renamed into place: " + error.message());
  }
}

}  // namespace facet
