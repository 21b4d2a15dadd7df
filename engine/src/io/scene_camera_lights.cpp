// SPDX-License-Identifier: MIT
#include "facet/limits.hpp"
#include "io/scene_reader.hpp"
#include "scene_rules/scene_checks.hpp"

namespace facet::io {

namespace {

const Words kCameraKeys = {"position", "target",       "up",   "projection",
                           "fov_y",    "ortho_height", "near", "far"};
const Words kLightKeys = {"type",           "position",    "direction",    "attach",
                          "ambient",        "diffuse",     "specular",     "attenuation",
                          "spot_direction", "spot_cutoff", "spot_exponent"};

}  // namespace

Camera SceneReader::camera(const Json& value, const std::string& prefix) const {
  requireObject(value, prefix);
  checkKeys(value, prefix, kCameraKeys);  // in the order written
  return readCamera(*this, membersOf(value, prefix), prefix);
}

Camera readCamera(const JsonFields& fields, const Members& members, const std::string& prefix,
                  const Camera& start) {
  fields.checkKeys(members, kCameraKeys);
  Camera c = start;
  // In a fixed order, so that of two bad fields the same one is reported whatever the layering.
  for (std::string_view key : kCameraKeys) {
    const auto it = members.find(key);
    if (it == members.end()) continue;
    const Json& v = *it->second.value;
    const std::string& field = it->second.path;
    if (key == "position") {
      c.position = fields.vec3(v, field);
    } else if (key == "target") {
      c.target = fields.vec3(v, field);
    } else if (key == "up") {
      c.up = fields.vec3(v, field);
    } else if (key == "projection") {
      c.projection =
          fields.keyword<Camera::Projection>(v, field,
                                             {{"perspective", Camera::Projection::Perspective},
                                              {"orthographic", Camera::Projection::Orthographic}});
    } else if (key == "fov_y") {
      c.fovYDegrees = fields.floatNumber(v, field);
    } else if (key == "ortho_height") {
      c.orthoHeight = fields.floatNumber(v, field);
    } else if (key == "near") {
      c.nearPlane = fields.floatNumber(v, field);
    } else {
      c.farPlane = fields.floatNumber(v, field);
    }
  }
  // Each field named where it was written; a field not given, as a field of the camera.
  detail::checkCamera(c, fields.source(), [&](std::string_view key) {
    const auto it = members.find(key);
    return it != members.end() ? it->second.path : jsonMember(prefix, key);
  });
  return c;
}

std::vector<Light> SceneReader::lights(const Json& value, const std::string& field,
                                       const std::vector<Object>& objects) {
  requireArray(value, field);
  if (value.size() > static_cast<std::size_t>(kMaxLights)) {
    fail(field, value,
         std::to_string(value.size()) + " lights; at most " + std::to_string(kMaxLights) +
             " are supported");
  }
  std::vector<Light> result;
  for (std::size_t i = 0; i < value.size(); ++i) {
    result.push_back(light(value[i], jsonElement(field, i), objects));
  }
  return result;
}

std::vector<Light> SceneReader::lightOverrides(const Json& value, const std::string& field,
                                               const Scene& scene) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const std::string& name = scene.objects[i].name;
    if (!name.empty() && !objectIndices_.emplace(name, i).second) ambiguousNames_.insert(name);
  }
  return lights(value, field, scene.objects);
}

std::vector<Light> readLights(const std::string& source, const Json& value,
                              const std::string& field, const Scene& scene) {
  return SceneReader(source).lightOverrides(value, field, scene);
}

// Which of point / directional / spot a light is: "type", or inferred from the fields given.
SceneReader::LightType SceneReader::lightType(const Json& value, const std::string& prefix) const {
  if (const Json* v = find(value, "type")) {
    return keyword<LightType>(*v, jsonMember(prefix, "type"),
                              {{"point", LightType::Point},
                               {"directional", LightType::Directional},
                               {"spot", LightType::Spot}});
  }
  if (find(value, "spot_cutoff") || find(value, "spot_direction") || find(value, "spot_exponent")) {
    return LightType::Spot;
  }
  if (find(value, "direction")) return LightType::Directional;
  if (const Json* position = find(value, "position")) {
    const bool homogeneous = position->is_array() && position->size() == 4;
    if (homogeneous && (*position)[3].is_number() && (*position)[3].get<double>() == 0.0) {
      return LightType::Directional;
    }
    return LightType::Point;
  }
  return LightType::Directional;  // the default light: from +Z (OpenGL's light 0)
}

Light SceneReader::light(const Json& value, const std::string& prefix,
                         const std::vector<Object>& objects) {
  requireObject(value, prefix);
  checkKeys(value, prefix, kLightKeys);
  const LightType type = lightType(value, prefix);
  const char* typeName = type == LightType::Point  ? "point"
                         : type == LightType::Spot ? "spot"
                                                   : "directional";
  auto forbid = [&](std::string_view key, const std::string& why) {
    if (const Json* v = find(value, key)) {
      fail(
          jsonMember(prefix, key), *v,
          "not a field of a " + std::string(typeName) + " light" + (why.empty() ? "" : ": ") + why);
    }
  };

  Light l;
  if (const Json* v = find(value, "ambient")) l.ambient = color(*v, jsonMember(prefix, "ambient"));
  if (const Json* v = find(value, "diffuse")) l.diffuse = color(*v, jsonMember(prefix, "diffuse"));
  if (const Json* v = find(value, "specular"))
    l.specular = color(*v, jsonMember(prefix, "specular"));

  const Json* position = find(value, "position");
  glm::vec4 homogeneous(0.0f, 0.0f, 1.0f, type == LightType::Directional ? 0.0f : 1.0f);
  if (position) {
    const std::string field = jsonMember(prefix, "position");
    const std::vector<float> p =
        numbers(*position, field, {3, 4}, "3 numbers [x, y, z] or 4 [x, y, z, w]");
    homogeneous = glm::vec4(p[0], p[1], p[2], p.size() == 4 ? p[3] : 1.0f);
    if (homogeneous.w != 0.0f && homogeneous.w != 1.0f) {
      fail(field, *position, "w must be 1 (a point or spot light) or 0 (a directional light)");
    }
    if (type == LightType::Directional && homogeneous.w != 0.0f) {
      fail(field, *position,
           "a directional light has a direction, not a position: give \"direction\" (or "
           "[x, y, z, 0])");
    }
    if (type != LightType::Directional && homogeneous.w == 0.0f) {
      fail(field, *position,
           "w = 0 is a directional light; a " + std::string(typeName) + " light needs w = 1");
    }
  }
  if (const Json* v = find(value, "direction")) {
    const std::string field = jsonMember(prefix, "direction");
    if (type != LightType::Directional) {
      fail(field, *v,
           "not a field of a " + std::string(typeName) +
               " light (a point or spot light has a \"position\"; the cone's axis is "
               "\"spot_direction\")");
    }
    if (position) fail(field, *v, "give either direction or position [x, y, z, 0], not both");
    homogeneous = glm::vec4(vec3(*v, field), 0.0f);
  }
  l.position = homogeneous;

  if (type == LightType::Directional) {
    forbid("attenuation", "a directional light is not attenuated");
  } else if (const Json* v = find(value, "attenuation")) {
    l.attenuation = vec3(*v, jsonMember(prefix, "attenuation"));
  }

  if (type == LightType::Spot) {
    const Json* cutoff = find(value, "spot_cutoff");
    if (!cutoff) {
      throw InputError(source(), jsonMember(prefix, "spot_cutoff"), "(missing)",
                       "a spot light needs the half-angle of its cone, in [0, 90] degrees");
    }
    const std::string field = jsonMember(prefix, "spot_cutoff");
    l.spotCutoffDegrees = floatNumber(*cutoff, field);
    if (l.spotCutoffDegrees < 0.0f || l.spotCutoffDegrees > 90.0f) {
      fail(field, *cutoff,
           "a spot light's cutoff must be in [0, 90] degrees (for no cone use type point)");
    }
    if (const Json* v = find(value, "spot_direction")) {
      l.spotDirection = vec3(*v, jsonMember(prefix, "spot_direction"));
    }
    if (const Json* v = find(value, "spot_exponent")) {
      l.spotExponent = floatNumber(*v, jsonMember(prefix, "spot_exponent"));
    }
  } else {
    forbid("spot_cutoff", "only spot lights have a cone");
    forbid("spot_direction", "only spot lights have a cone");
    forbid("spot_exponent", "only spot lights have a cone");
  }

  if (const Json* v = find(value, "attach")) attach(*v, jsonMember(prefix, "attach"), objects, l);
  detail::checkLight(l, objects.size(), source(), prefix);
  return l;
}

void SceneReader::attach(const Json& value, const std::string& field,
                         const std::vector<Object>& objects, Light& l) const {
  if (value.is_string()) {
    const std::string& word = value.get_ref<const std::string&>();
    if (word == "world") {
      l.attachment = LightAttachment::World;
      return;
    }
    if (word == "camera") {
      l.attachment = LightAttachment::Camera;
      return;
    }
  }
  if (value.is_object() && value.size() == 1 && value.contains("node")) {
    const Json& node = value.at("node");
    const std::string nodeField = field + ".node";
    l.attachment = LightAttachment::Node;
    if (node.is_string()) {
      if (ambiguousNames_.count(node.get_ref<const std::string&>())) {
        fail(nodeField, node, "more than one object has this name; attach by index instead");
      }
      const auto it = objectIndices_.find(node.get_ref<const std::string&>());
      if (it == objectIndices_.end()) {
        attachToModelNode(node, nodeField, l);
        return;
      }
      l.node = static_cast<int>(it->second);
      return;
    }
    if (node.is_number_integer()) {
      const int index = integer(node, nodeField);
      if (index < 0 || static_cast<std::size_t>(index) >= objects.size()) {
        fail(nodeField, node,
             "object index out of range (" + std::to_string(objects.size()) + " objects)");
      }
      l.node = index;
      return;
    }
    fail(nodeField, node, "expected an object's name or its index in \"objects\"");
  }
  fail(field, value, "expected \"world\", \"camera\" or {\"node\": \"object name\"}");
}

}  // namespace facet::io
