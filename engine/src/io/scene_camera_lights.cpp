// SPDX-License-Identifier: MIT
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
  checkKeys(value, prefix, kCameraKeys);
  Camera c;
  if (const Json* v = find(value, "position"))
    c.position = vec3(*v, jsonMember(prefix, "position"));
  if (const Json* v = find(value, "target")) c.target = vec3(*v, jsonMember(prefix, "target"));
  if (const Json* v = find(value, "up")) c.up = vec3(*v, jsonMember(prefix, "up"));
  if (const Json* v = find(value, "projection")) {
    c.projection =
        keyword<Camera::Projection>(*v, jsonMember(prefix, "projection"),
                                    {{"perspective", Camera::Projection::Perspective},
                                     {"orthographic", Camera::Projection::Orthographic}});
  }
  if (const Json* v = find(value, "fov_y"))
    c.fovYDegrees = floatNumber(*v, jsonMember(prefix, "fov_y"));
  if (const Json* v = find(value, "ortho_height")) {
    c.orthoHeight = floatNumber(*v, jsonMember(prefix, "ortho_height"));
  }
  if (const Json* v = find(value, "near"))
    c.nearPlane = floatNumber(*v, jsonMember(prefix, "near"));
  if (const Json* v = find(value, "far")) c.farPlane = floatNumber(*v, jsonMember(prefix, "far"));
  detail::checkCamera(c, source_, prefix);
  return c;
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
      throw InputError(source_, jsonMember(prefix, "spot_cutoff"), "(missing)",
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
  detail::checkLight(l, objects.size(), source_, prefix);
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
