// SPDX-License-Identifier: MIT
#include "gltf/lights_cameras.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "geometry/number_text.hpp"
#include "scene_rules/scene_checks.hpp"

namespace facet::gltf {

void LightsAndCameras::addNodeLight(int nodeIndex) {
  const auto i = static_cast<std::size_t>(nodeIndex);
  const auto extension = model_.nodes[i].extensions.find("KHR_lights_punctual");
  if (extension == model_.nodes[i].extensions.end()) return;
  const std::string field = at(std::string("nodes"), i) + ".extensions.KHR_lights_punctual.light";
  const tg::Value& value = extension->second;
  if (!value.IsObject() || !value.Has("light") || !value.Get("light").IsInt())
    fail(field, "(missing)", "expected the index of a light");
  const int lightIndex = value.Get("light").GetNumberAsInt();
  if (lightIndex < 0 || static_cast<std::size_t>(lightIndex) >= model_.lights.size())
    fail(field, std::to_string(lightIndex), "no such light in KHR_lights_punctual.lights");
  if (out_.scene.lights.size() >= static_cast<std::size_t>(kMaxLights))
    fail(field, std::to_string(lightIndex),
         "more than " + std::to_string(kMaxLights) + " lights in the scene (Facet's limit)");
  Light light = mapLight(static_cast<std::size_t>(lightIndex));
  const GltfNode& node = out_.nodes[i];
  // The light sits at the node's origin and shines down its -Z.
  if (node.object >= 0) {
    // Attached to the node's first object, whose model is the node's world transform (times
    // diag(-1, 1, 1) for a mirroring one, which leaves the origin and the Z axis as they are).
    light.attachment = LightAttachment::Node;
    light.node = node.object;
    light.spotDirection = glm::vec3(0.0f, 0.0f, -1.0f);
    if (light.directional()) light.position = glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
  } else {
    const glm::dvec3 origin = glm::dvec3(node.world[3]);
    const glm::dvec3 axis = glm::dmat3(node.world) * glm::dvec3(0.0, 0.0, -1.0);
    const double length = glm::length(axis);
    if (!(length > 0.0) || !std::isfinite(length))
      fail(at(std::string("nodes"), i), "(world transform)",
           "the light's direction is undefined (zero scale)");
    light.attachment = LightAttachment::World;
    light.spotDirection = glm::vec3(axis / length);
    light.position = light.directional() ? glm::vec4(glm::vec3(-axis / length), 0.0f)
                                         : glm::vec4(glm::vec3(origin), 1.0f);
  }
  out_.scene.lights.push_back(light);
}

Light LightsAndCameras::mapLight(std::size_t index) {
  const tg::Light& l = model_.lights[index];
  const std::string field = at(std::string("extensions.KHR_lights_punctual.lights"), index);
  Light light;
  glm::dvec3 colour(1.0);
  if (!l.color.empty()) {
    if (l.color.size() != 3)
      fail(at(field, "color"), std::to_string(l.color.size()) + " numbers", "expected 3");
    for (int c = 0; c < 3; ++c) {
      colour[c] = l.color[static_cast<std::size_t>(c)];
      if (!std::isfinite(colour[c]) || colour[c] < 0.0 || colour[c] > 1.0)
        fail(at(field, "color"), geometry::numberText(colour[c]),
             "every component must be in [0, 1]");
    }
  }
  const double intensity = l.intensity;
  if (!std::isfinite(intensity) || intensity < 0.0 || intensity > 1e30)
    fail(at(field, "intensity"), geometry::numberText(intensity), "must be in [0, 1e30]");
  if (!std::isfinite(l.range) || l.range < 0.0 || l.range > 1e30)
    fail(at(field, "range"), geometry::numberText(l.range), "must be > 0 (or absent)");
  light.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  if (l.type == "directional") {
    glm::dvec3 radiance = colour * intensity;
    if (glm::any(glm::greaterThan(radiance, glm::dvec3(1.0)))) {
      warn(field + ": a directional light's colour x intensity over 1 is clamped to 1");
      radiance = glm::min(radiance, glm::dvec3(1.0));
    }
    light.diffuse = light.specular = glm::vec4(glm::vec3(radiance), 1.0f);
    light.position = glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
    return light;
  }
  if (l.type != "point" && l.type != "spot")
    fail(at(field, "type"), "\"" + l.type + "\"", "expected directional, point or spot");
  light.position = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  // Inverse-square with the intensity (candela) folded in: I / d^2 = 1 / ((1 / I) d^2).
  const float c = intensity > 0.0 ? static_cast<float>(1.0 / intensity) : 0.0f;
  if (c > 0.0f && std::isfinite(c)) {
    light.diffuse = light.specular = glm::vec4(glm::vec3(colour), 1.0f);
    light.attenuation = glm::vec3(0.0f, 0.0f, c);
  } else {
    light.diffuse = light.specular = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  }
  light.falloff = options_.lightFalloff;
  light.range = options_.lightFalloff == LightFalloff::Gltf ? static_cast<float>(l.range) : 0.0f;
  if (l.type == "spot") {
    const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
    if (!std::isfinite(outer) || !(outer > 0.0) || outer > std::numbers::pi / 2)
      fail(at(field, "spot.outerConeAngle"), geometry::numberText(outer), "must be in (0, pi/2]");
    if (!std::isfinite(inner) || inner < 0.0 || !(inner < outer))
      fail(at(field, "spot.innerConeAngle"), geometry::numberText(inner),
           "must be in [0, outerConeAngle)");
    light.spotCutoffDegrees = std::min(static_cast<float>(outer * 180.0 / std::numbers::pi), 90.0f);
    if (options_.lightFalloff == LightFalloff::Gltf) {
      light.spotInnerDegrees =
          std::min(static_cast<float>(inner * 180.0 / std::numbers::pi), light.spotCutoffDegrees);
    } else {
      light.spotExponent =
          spotExponentFromCone(static_cast<float>(inner), static_cast<float>(outer));
    }
  }
  return light;
}

void LightsAndCameras::chooseCamera(const std::vector<int>& order) {
  int cameraNode = -1;
  const std::string& wanted = options_.camera;
  if (!wanted.empty()) {
    int camera = -1;
    const bool digits = std::all_of(wanted.begin(), wanted.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c));
    });
    if (digits && wanted.size() < 10) {
      camera = std::stoi(wanted);
      if (static_cast<std::size_t>(camera) >= model_.cameras.size())
        fail("cameras", "\"" + wanted + "\"",
             "no such camera (the file has " + std::to_string(model_.cameras.size()) + ")");
    } else {
      for (std::size_t i = 0; i < model_.cameras.size(); ++i) {
        if (model_.cameras[i].name != wanted) continue;
        if (camera >= 0)
          fail("cameras", "\"" + wanted + "\"", "more than one camera has this name");
        camera = static_cast<int>(i);
      }
      if (camera < 0) fail("cameras", "\"" + wanted + "\"", "no camera has this name");
    }
    for (int node : order) {
      if (model_.nodes[static_cast<std::size_t>(node)].camera == camera) {
        cameraNode = node;
        break;
      }
    }
    if (cameraNode < 0)
      fail(at(std::string("cameras"), static_cast<std::size_t>(camera)), "\"" + wanted + "\"",
           "no node of the scene carries this camera");
  } else {
    for (int node : order) {
      if (model_.nodes[static_cast<std::size_t>(node)].camera >= 0) {
        cameraNode = node;
        break;
      }
    }
  }
  const auto [low, high] = bounds();
  if (cameraNode < 0) {
    frameBounds(low, high);
    return;
  }
  const auto n = static_cast<std::size_t>(cameraNode);
  const int cameraIndex = model_.nodes[n].camera;
  if (static_cast<std::size_t>(cameraIndex) >= model_.cameras.size())
    fail(at(at(std::string("nodes"), n), "camera"), std::to_string(cameraIndex), "no such camera");
  const tg::Camera& camera = model_.cameras[static_cast<std::size_t>(cameraIndex)];
  const std::string field = at(std::string("cameras"), static_cast<std::size_t>(cameraIndex));
  const glm::dmat4& world = out_.nodes[n].world;
  const glm::dvec3 eye(world[3]);
  const glm::dvec3 forward = glm::dmat3(world) * glm::dvec3(0.0, 0.0, -1.0);
  const glm::dvec3 up = glm::dmat3(world) * glm::dvec3(0.0, 1.0, 0.0);
  if (!(glm::length(forward) > 0.0) || !(glm::length(up) > 0.0))
    fail(at(std::string("nodes"), n), "(world transform)", "the camera's orientation is undefined");
  Camera& c = out_.scene.camera;
  c.position = glm::vec3(eye);
  c.target = glm::vec3(eye + glm::normalize(forward));
  c.up = glm::vec3(glm::normalize(up));
  // How far the scene reaches from the eye: a far plane for glTF's infinite projection.
  double reach = 0.0;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner((k & 1) ? high.x : low.x, (k & 2) ? high.y : low.y,
                            (k & 4) ? high.z : low.z);
    reach = std::max(reach, glm::length(corner - eye));
  }
  if (camera.type == "perspective") {
    const tg::PerspectiveCamera& p = camera.perspective;
    const double fov = p.yfov * 180.0 / std::numbers::pi;
    if (!std::isfinite(fov) || !(fov > 0.0) || !(fov < 180.0))
      fail(at(field, "perspective.yfov"), geometry::numberText(p.yfov),
           "must be in (0, pi) radians");
    if (!std::isfinite(p.znear) || !(p.znear > 0.0))
      fail(at(field, "perspective.znear"), geometry::numberText(p.znear), "must be > 0");
    c.projection = Camera::Projection::Perspective;
    c.fovYDegrees = static_cast<float>(fov);
    c.nearPlane = static_cast<float>(p.znear);
    if (p.zfar > 0.0) {
      if (!std::isfinite(p.zfar) || !(p.zfar > p.znear))
        fail(at(field, "perspective.zfar"), geometry::numberText(p.zfar),
             "must be greater than znear");
      c.farPlane = static_cast<float>(p.zfar);
    } else {
      c.farPlane = static_cast<float>(std::max(2.0 * reach, 2.0 * p.znear));
    }
  } else if (camera.type == "orthographic") {
    const tg::OrthographicCamera& o = camera.orthographic;
    if (!std::isfinite(o.ymag) || o.ymag == 0.0)
      fail(at(field, "orthographic.ymag"), geometry::numberText(o.ymag), "must be non-zero");
    if (!std::isfinite(o.znear) || o.znear < 0.0)
      fail(at(field, "orthographic.znear"), geometry::numberText(o.znear), "must be >= 0");
    if (!std::isfinite(o.zfar) || !(o.zfar > o.znear))
      fail(at(field, "orthographic.zfar"), geometry::numberText(o.zfar),
           "must be greater than znear");
    c.projection = Camera::Projection::Orthographic;
    c.orthoHeight = static_cast<float>(2.0 * std::abs(o.ymag));
    // Facet's near plane must be positive; glTF allows 0.
    c.nearPlane = static_cast<float>(o.znear > 0.0 ? o.znear : o.zfar * 1e-6);
    c.farPlane = static_cast<float>(o.zfar);
  } else {
    fail(at(field, "type"), "\"" + camera.type + "\"", "expected perspective or orthographic");
  }
  out_.cameraFromFile = true;
  detail::checkCamera(c, source_, field);
}

std::pair<glm::dvec3, glm::dvec3> LightsAndCameras::bounds() const {
  glm::dvec3 low(std::numeric_limits<double>::max()), high(-std::numeric_limits<double>::max());
  for (const Object& object : out_.scene.objects) {
    const glm::dmat4 model(object.model);
    for (const glm::vec3& p : object.mesh->positions) {
      const glm::dvec3 w(model * glm::dvec4(glm::dvec3(p), 1.0));
      low = glm::min(low, w);
      high = glm::max(high, w);
    }
  }
  return {low, high};
}

// The default view: from the front (+Z), 30 degrees to the right and 25 above, at the distance
// where the bounding sphere fits the 45-degree field of view.
void LightsAndCameras::frameBounds(const glm::dvec3& low, const glm::dvec3& high) {
  const glm::dvec3 centre = (low + high) * 0.5;
  double radius = glm::length(high - low) * 0.5;
  if (!(radius > 1e-9) || !std::isfinite(radius)) radius = 1.0;
  const double degree = std::numbers::pi / 180.0;
  const double fov = 45.0;
  const double distance = radius / std::sin(fov * 0.5 * degree) * 1.05;
  const glm::dvec3 direction(std::sin(30.0 * degree) * std::cos(25.0 * degree),
                             std::sin(25.0 * degree),
                             std::cos(30.0 * degree) * std::cos(25.0 * degree));
  Camera& c = out_.scene.camera;
  c.projection = Camera::Projection::Perspective;
  c.fovYDegrees = static_cast<float>(fov);
  c.position = glm::vec3(centre + direction * distance);
  c.target = glm::vec3(centre);
  c.up = glm::vec3(0.0f, 1.0f, 0.0f);
  c.nearPlane = static_cast<float>(std::max(distance - 1.5 * radius, 0.01 * distance));
  c.farPlane = static_cast<float>(distance + 1.5 * radius);
  detail::checkCamera(c, source_, "(framing camera)");
}

void LightsAndCameras::addHeadlight() {
  // A key light beside the camera: a point light up and to the right of the eye, as far from
  // it as the eye is from the model's centre, so that flat faces shade across their width
  // (a directional light gives a plane one colour).
  Light light;
  light.attachment = LightAttachment::Camera;
  const auto [low, high] = bounds();
  double distance = glm::length(glm::dvec3(out_.scene.camera.position) - (low + high) * 0.5);
  if (!(distance > 0.0) || !std::isfinite(distance)) distance = 1.0;
  light.position = glm::vec4(glm::vec3(glm::normalize(glm::dvec3(0.3, 0.5, 1.0)) * distance), 1.0f);
  light.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  out_.scene.lights.push_back(light);
  out_.scene.globalAmbient = glm::vec4(0.1f, 0.1f, 0.1f, 1.0f);
  warn("the file has no lights: a headlight and a global ambient of 0.1 were added");
}

}  // namespace facet::gltf
