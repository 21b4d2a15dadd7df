#include "controls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <tuple>

#include <glm/gtc/matrix_transform.hpp>

namespace facet::view {
namespace {

constexpr float kDegreesPerPixel = 0.5f;
constexpr double kStepPixels = 20.0;  // an arrow key turns as far as a 20-pixel drag
constexpr float kNearerPerStep = 0.9f;

// The procedural shapes' parameter ranges (docs/SCENE_FORMAT.md).
int scaled(int value, int level, int minimum, int maximum) {
  const double factor = std::ldexp(1.0, level);
  const long long v = std::llround(value * factor);
  return static_cast<int>(std::clamp<long long>(v, minimum, maximum));
}

// What a light is in world space: its homogeneous position and its spot axis as a direction.
struct WorldLight {
  glm::dvec4 position;
  glm::dvec4 spotDirection;
};

glm::dmat4 frameToWorld(const Scene& scene, LightAttachment attachment, int node) {
  switch (attachment) {
    case LightAttachment::World:
      return glm::dmat4(1.0);
    case LightAttachment::Camera:
      return glm::inverse(glm::dmat4(scene.camera.view()));
    case LightAttachment::Node:
      return glm::dmat4(scene.objects.at(static_cast<std::size_t>(node)).model);
  }
  return glm::dmat4(1.0);
}

WorldLight toWorld(const Scene& scene, const Light& light) {
  const glm::dmat4 m = frameToWorld(scene, light.attachment, light.node);
  return {m * glm::dvec4(light.position), m * glm::dvec4(glm::dvec3(light.spotDirection), 0.0)};
}

void fromWorld(const Scene& scene, const WorldLight& world, Light& light) {
  const glm::dmat4 m = glm::inverse(frameToWorld(scene, light.attachment, light.node));
  glm::dvec4 p = m * world.position;
  if (light.directional()) {
    p.w = 0.0;
  } else {
    p /= p.w;
    p.w = 1.0;
  }
  light.position = glm::vec4(p);
  const glm::dvec3 axis = glm::dvec3(m * world.spotDirection);
  if (glm::length(axis) > 1e-12) light.spotDirection = glm::vec3(glm::normalize(axis));
}

glm::vec3 cameraRight(const Camera& camera) {
  return glm::normalize(glm::cross(camera.target - camera.position, camera.up));
}

glm::vec3 cameraUp(const Camera& camera) {
  return glm::normalize(glm::cross(cameraRight(camera), camera.target - camera.position));
}

}  // namespace

const char* toString(MoveTarget target) {
  switch (target) {
    case MoveTarget::Camera:
      return "camera";
    case MoveTarget::Light:
      return "light";
    case MoveTarget::Object:
      return "object";
  }
  return "?";
}

Shape tessellated(const Shape& shape, int level) {
  Shape s = shape;
  switch (shape.kind) {
    case ShapeKind::Sphere:
      s.segments = scaled(shape.segments, level, 3, 4096);
      s.rings = scaled(shape.rings, level, 2, 2048);
      break;
    case ShapeKind::Plane:
      s.divisions = scaled(shape.divisions, level, 1, 2048);
      break;
    case ShapeKind::Torus:
      s.majorSegments = scaled(shape.majorSegments, level, 3, 4096);
      s.minorSegments = scaled(shape.minorSegments, level, 3, 2048);
      break;
    case ShapeKind::Teapot:
      s.level = scaled(shape.level, level, 1, 256);
      break;
    case ShapeKind::Cube:  // already exact: six flat faces
    case ShapeKind::Mesh:  // no recipe to refine
      break;
  }
  return s;
}

Controls::Controls(Scene scene) : initial_(std::move(scene)) {
  apply(Action::Reset);
}

glm::vec3 Controls::pivot() const {
  return scene_.camera.target;
}

void Controls::rebuildMeshes() {
  // Objects with the same shape share one mesh, as the loader does.
  std::map<ShapeKey, std::shared_ptr<const Mesh>> built;
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    const Shape& original = initial_.objects[i].shape;
    Object& object = scene_.objects[i];
    if (original.kind == ShapeKind::Mesh) continue;
    if (tessellation_ == 0) {
      object.shape = original;
      object.mesh = initial_.objects[i].mesh;
      continue;
    }
    const Shape s = tessellated(original, tessellation_);
    const ShapeKey key = shapeKey(s);
    auto found = built.find(key);
    if (found == built.end()) found = built.emplace(key, buildMesh(s)).first;
    object.shape = s;
    object.mesh = found->second;
  }
}

void Controls::changeAttachment() {
  if (scene_.lights.empty()) return;
  Light& light = scene_.lights[static_cast<std::size_t>(selectedLight_)];
  const WorldLight world = toWorld(scene_, light);
  switch (light.attachment) {
    case LightAttachment::World:
      light.attachment = LightAttachment::Camera;
      break;
    case LightAttachment::Camera:
      if (!scene_.objects.empty()) {
        light.attachment = LightAttachment::Node;
        light.node = selectedObject_;
      } else {
        light.attachment = LightAttachment::World;
      }
      break;
    case LightAttachment::Node:
      light.attachment = LightAttachment::World;
      light.node = -1;
      break;
  }
  // The light stays where it is at this moment; from now on it moves with its new frame.
  fromWorld(scene_, world, light);
}

void Controls::rotateLight(const glm::mat4& worldRotation) {
  if (scene_.lights.empty()) return;
  Light& light = scene_.lights[static_cast<std::size_t>(selectedLight_)];
  WorldLight world = toWorld(scene_, light);
  const glm::dmat4 r(worldRotation);
  const glm::dvec3 centre(pivot());
  if (light.directional()) {
    world.position = r * world.position;
  } else {
    const glm::dvec3 p = glm::dvec3(world.position) / world.position.w;
    world.position = glm::dvec4(centre + glm::dvec3(r * glm::dvec4(p - centre, 0.0)), 1.0);
  }
  world.spotDirection = r * world.spotDirection;
  fromWorld(scene_, world, light);
}

void Controls::moveLight(const glm::vec3& worldOffset, float towardsPivot) {
  if (scene_.lights.empty()) return;
  Light& light = scene_.lights[static_cast<std::size_t>(selectedLight_)];
  if (light.directional()) return;  // a direction has no place to move
  WorldLight world = toWorld(scene_, light);
  const glm::dvec3 centre(pivot());
  glm::dvec3 p = glm::dvec3(world.position) / world.position.w;
  p = centre + (p - centre) * static_cast<double>(towardsPivot) + glm::dvec3(worldOffset);
  world.position = glm::dvec4(p, 1.0);
  fromWorld(scene_, world, light);
}

void Controls::drag(double dx, double dy) {
  const Camera& camera = scene_.camera;
  const glm::vec3 up = glm::normalize(camera.up);
  const glm::vec3 right = cameraRight(camera);
  const float yaw = glm::radians(kDegreesPerPixel * static_cast<float>(dx));
  const float pitch = glm::radians(kDegreesPerPixel * static_cast<float>(dy));
  switch (moveTarget_) {
    case MoveTarget::Camera: {
      // The scene turns the way the mouse goes: the camera goes the other way round it.
      const glm::mat4 turn = glm::rotate(glm::rotate(glm::mat4(1.0f), -yaw, up), -pitch, right);
      const glm::vec3 offset = glm::vec3(turn * glm::vec4(camera.position - camera.target, 0.0f));
      // Stop short of the poles, where `up` would be parallel to the view direction.
      const float cosine = glm::dot(glm::normalize(offset), up);
      if (std::abs(cosine) > 0.998f) {
        const glm::mat4 yawOnly = glm::rotate(glm::mat4(1.0f), -yaw, up);
        scene_.camera.position =
            camera.target + glm::vec3(yawOnly * glm::vec4(camera.position - camera.target, 0.0f));
      } else {
        scene_.camera.position = camera.target + offset;
      }
      break;
    }
    case MoveTarget::Light:
      rotateLight(glm::rotate(glm::rotate(glm::mat4(1.0f), yaw, up), pitch, right));
      break;
    case MoveTarget::Object: {
      if (scene_.objects.empty()) break;
      Object& object = scene_.objects[static_cast<std::size_t>(selectedObject_)];
      const glm::vec3 origin(object.model[3]);
      const glm::mat4 turn = glm::rotate(glm::rotate(glm::mat4(1.0f), yaw, up), pitch, right);
      object.model = glm::translate(glm::mat4(1.0f), origin) * turn *
                     glm::translate(glm::mat4(1.0f), -origin) * object.model;
      break;
    }
  }
}

void Controls::pan(double dx, double dy, int viewportHeight) {
  const Camera& camera = scene_.camera;
  const float distance = glm::length(camera.target - camera.position);
  const float worldPerPixel =
      camera.projection == Camera::Projection::Orthographic
          ? camera.orthoHeight / static_cast<float>(std::max(viewportHeight, 1))
          : 2.0f * distance * std::tan(glm::radians(camera.fovYDegrees) * 0.5f) /
                static_cast<float>(std::max(viewportHeight, 1));
  const glm::vec3 offset =
      (cameraRight(camera) * static_cast<float>(dx) - cameraUp(camera) * static_cast<float>(dy)) *
      worldPerPixel;
  switch (moveTarget_) {
    case MoveTarget::Camera:  // the scene follows the mouse
      scene_.camera.position -= offset;
      scene_.camera.target -= offset;
      break;
    case MoveTarget::Light:
      moveLight(offset, 1.0f);
      break;
    case MoveTarget::Object:
      if (scene_.objects.empty()) break;
      scene_.objects[static_cast<std::size_t>(selectedObject_)].model =
          glm::translate(glm::mat4(1.0f), offset) *
          scene_.objects[static_cast<std::size_t>(selectedObject_)].model;
      break;
  }
}

void Controls::scroll(double steps) {
  const float factor = std::pow(kNearerPerStep, static_cast<float>(steps));
  Camera& camera = scene_.camera;
  switch (moveTarget_) {
    case MoveTarget::Camera: {
      const glm::vec3 offset = (camera.position - camera.target) * factor;
      if (glm::length(offset) > 2.0f * camera.nearPlane) camera.position = camera.target + offset;
      break;
    }
    case MoveTarget::Light:
      moveLight(glm::vec3(0.0f), factor);
      break;
    case MoveTarget::Object: {
      if (scene_.objects.empty()) break;
      Object& object = scene_.objects[static_cast<std::size_t>(selectedObject_)];
      const glm::vec3 origin(object.model[3]);
      const glm::vec3 towardsCamera = (camera.position - origin) * (1.0f - factor);
      object.model = glm::translate(glm::mat4(1.0f), towardsCamera) * object.model;
      break;
    }
  }
}

void Controls::apply(Action action) {
  const auto objectCount = static_cast<int>(scene_.objects.size());
  const auto lightCount = static_cast<int>(scene_.lights.size());
  switch (action) {
    case Action::MethodFlat:
      method_ = ShadingMethod::Flat;
      break;
    case Action::MethodGouraud:
      method_ = ShadingMethod::Gouraud;
      break;
    case Action::MethodPhong:
      method_ = ShadingMethod::Phong;
      break;
    case Action::MethodScene:
      method_.reset();
      break;
    case Action::CycleMoveTarget:
      moveTarget_ = moveTarget_ == MoveTarget::Camera  ? MoveTarget::Light
                    : moveTarget_ == MoveTarget::Light ? MoveTarget::Object
                                                       : MoveTarget::Camera;
      break;
    case Action::CycleAttachment:
      changeAttachment();
      break;
    case Action::NextObject:
      if (objectCount > 0) selectedObject_ = (selectedObject_ + 1) % objectCount;
      break;
    case Action::NextLight:
      if (lightCount > 0) selectedLight_ = (selectedLight_ + 1) % lightCount;
      break;
    case Action::ToggleCulling:
      cullBack_ = !cullBack_;
      break;
    case Action::ToggleTwoSided:
      twoSided_ = !twoSided_;
      break;
    case Action::ToggleTranslucent:
      if (objectCount > 0)
        translucent_[static_cast<std::size_t>(selectedObject_)] =
            !translucent_[static_cast<std::size_t>(selectedObject_)];
      break;
    case Action::TessellationUp:
    case Action::TessellationDown: {
      const int next = std::clamp(tessellation_ + (action == Action::TessellationUp ? 1 : -1),
                                  kMinTessellation, kMaxTessellation);
      if (next != tessellation_) {
        tessellation_ = next;
        rebuildMeshes();
      }
      break;
    }
    case Action::ShininessUp:
    case Action::ShininessDown: {
      if (objectCount == 0) break;
      Object& object = scene_.objects[static_cast<std::size_t>(selectedObject_)];
      auto change = [&](Material& m) {
        if (action == Action::ShininessUp)
          m.shininess = m.shininess < 1.0f ? 1.0f : std::min(m.shininess * 2.0f, 8192.0f);
        else
          m.shininess = m.shininess <= 1.0f ? 0.0f : m.shininess * 0.5f;
        if (m.surface) {
          // A glTF material's shininess is its roughness (docs/GLTF.md): the roughness that
          // gives the new shininess, shininess = 2 / r^4 - 2.
          auto surface = std::make_shared<SurfaceMaterial>(*m.surface);
          surface->roughnessFactor =
              static_cast<float>(std::pow(2.0 / (static_cast<double>(m.shininess) + 2.0), 0.25));
          m.surface = std::move(surface);
        }
      };
      change(object.material);
      if (object.backMaterial) change(*object.backMaterial);
      break;
    }
    case Action::StepLeft:
      drag(-kStepPixels, 0.0);
      break;
    case Action::StepRight:
      drag(kStepPixels, 0.0);
      break;
    case Action::StepUp:
      drag(0.0, -kStepPixels);
      break;
    case Action::StepDown:
      drag(0.0, kStepPixels);
      break;
    case Action::Nearer:
      scroll(1.0);
      break;
    case Action::Farther:
      scroll(-1.0);
      break;
    case Action::Reset: {
      scene_ = initial_;
      method_.reset();
      moveTarget_ = MoveTarget::Camera;
      tessellation_ = 0;
      cullBack_ = false;
      twoSided_ = false;
      translucent_.assign(scene_.objects.size(), false);
      selectedLight_ = 0;
      // The first object that is not a floor: what one wants to turn and light.
      selectedObject_ = 0;
      for (int i = 0; i < static_cast<int>(scene_.objects.size()); ++i)
        if (scene_.objects[static_cast<std::size_t>(i)].shape.kind != ShapeKind::Plane) {
          selectedObject_ = i;
          break;
        }
      break;
    }
  }
}

Scene Controls::drawnScene() const {
  Scene drawn = scene_;
  for (std::size_t i = 0; i < drawn.objects.size(); ++i) {
    Object& object = drawn.objects[i];
    if (method_) object.method = *method_;
    if (cullBack_) object.cull = CullMode::Back;
    if (twoSided_) object.twoSided = true;
    if (translucent_[i]) {
      object.material.diffuse.a = 0.5f;
      if (object.backMaterial) object.backMaterial->diffuse.a = 0.5f;
      if (object.material.surface) {
        // A glTF material: blended, at half its base colour's alpha.
        auto surface = std::make_shared<SurfaceMaterial>(*object.material.surface);
        surface->alphaMode = AlphaMode::Blend;
        surface->baseColorFactor.a *= 0.5f;
        object.material.surface = std::move(surface);
      }
    }
  }
  return drawn;
}

std::uint64_t Controls::triangleCount() const {
  std::uint64_t count = 0;
  for (const Object& object : scene_.objects)
    if (object.mesh) count += object.mesh->triangleCount();
  return count;
}

std::string Controls::status() const {
  std::string text = method_ ? toString(*method_) : "scene's methods";
  text += std::string(" | moves ") + toString(moveTarget_);
  if (!scene_.lights.empty()) {
    const Light& light = scene_.lights[static_cast<std::size_t>(selectedLight_)];
    text += " | light " + std::to_string(selectedLight_ + 1) + "/" +
            std::to_string(scene_.lights.size()) + " ";
    text += light.attachment == LightAttachment::Node
                ? "on " + (scene_.objects[static_cast<std::size_t>(light.node)].name.empty()
                               ? "object " + std::to_string(light.node)
                               : scene_.objects[static_cast<std::size_t>(light.node)].name)
                : std::string(toString(light.attachment));
  }
  if (!scene_.objects.empty()) {
    const Object& object = scene_.objects[static_cast<std::size_t>(selectedObject_)];
    char shininess[32];
    std::snprintf(shininess, sizeof shininess, "%g",
                  static_cast<double>(object.material.shininess));
    text += " | object " + (object.name.empty() ? std::to_string(selectedObject_) : object.name) +
            " (shininess " + shininess +
            (translucent_[static_cast<std::size_t>(selectedObject_)] ? ", translucent)" : ")");
  }
  if (cullBack_) text += " | cull back";
  if (twoSided_) text += " | two-sided";
  char tess[48];
  if (tessellation_ >= 0)
    std::snprintf(tess, sizeof tess, " | tess %+d (x%d)", tessellation_, 1 << tessellation_);
  else
    std::snprintf(tess, sizeof tess, " | tess %+d (x1/%d)", tessellation_, 1 << -tessellation_);
  return text + tess;
}

}  // namespace facet::view
