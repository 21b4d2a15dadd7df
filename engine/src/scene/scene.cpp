// The scene's small behaviours: names of the enums (the same words the scene file uses), the
// camera's matrices, building a shape's mesh, and carrying a light into eye space.
#include <cassert>
#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "facet/errors.hpp"
#include "facet/scene.hpp"

namespace facet {

const char* toString(ShadingMethod method) {
  switch (method) {
    case ShadingMethod::Flat:
      return "flat";
    case ShadingMethod::Gouraud:
      return "gouraud";
    case ShadingMethod::Phong:
      return "phong";
  }
  return "<invalid ShadingMethod>";
}

std::optional<ShadingMethod> parseShadingMethod(std::string_view name) {
  for (ShadingMethod method : {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong})
    if (name == toString(method)) return method;
  return std::nullopt;
}

const char* toString(LightAttachment attachment) {
  switch (attachment) {
    case LightAttachment::World:
      return "world";
    case LightAttachment::Camera:
      return "camera";
    case LightAttachment::Node:
      return "node";
  }
  return "<invalid LightAttachment>";
}

const char* toString(GouraudClamp clamp) {
  return clamp == GouraudClamp::Vertex ? "vertex" : "fragment";
}

const char* toString(CullMode mode) {
  switch (mode) {
    case CullMode::None:
      return "none";
    case CullMode::Back:
      return "back";
    case CullMode::Front:
      return "front";
  }
  return "<invalid CullMode>";
}

const char* toString(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Sphere:
      return "sphere";
    case ShapeKind::Plane:
      return "plane";
    case ShapeKind::Cube:
      return "cube";
    case ShapeKind::Torus:
      return "torus";
    case ShapeKind::Teapot:
      return "teapot";
    case ShapeKind::Mesh:
      return "mesh";
  }
  return "<invalid ShapeKind>";
}

glm::mat4 Camera::view() const {
  return glm::lookAtRH(position, target, up);
}

// Vulkan clip space has depth in [0, 1]; Y is left as OpenGL has it (+Y up in NDC) because the
// renderer flips Y with a negative viewport height, which keeps counter-clockwise front faces.
glm::mat4 Camera::projectionZeroToOne(float aspect) const {
  assert(std::isfinite(aspect) && aspect > 0.0f);
  if (projection == Projection::Orthographic) {
    const float halfHeight = 0.5f * orthoHeight;
    const float halfWidth = halfHeight * aspect;
    return glm::orthoRH_ZO(-halfWidth, halfWidth, -halfHeight, halfHeight, nearPlane, farPlane);
  }
  return glm::perspectiveRH_ZO(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
}

std::shared_ptr<const Mesh> buildMesh(const Shape& shape) {
  switch (shape.kind) {
    case ShapeKind::Sphere:
      return std::make_shared<const Mesh>(makeUvSphere(shape.segments, shape.rings, shape.radius));
    case ShapeKind::Plane:
      return std::make_shared<const Mesh>(makePlane(shape.size, shape.divisions));
    case ShapeKind::Cube:
      return std::make_shared<const Mesh>(makeCube(shape.size));
    case ShapeKind::Torus:
      return std::make_shared<const Mesh>(makeTorus(shape.majorRadius, shape.minorRadius,
                                                    shape.majorSegments, shape.minorSegments));
    case ShapeKind::Teapot:
      return std::make_shared<const Mesh>(
          tessellateBezierPatches(utahTeapotPatches(), shape.level, /*zUpToYUp=*/true));
    case ShapeKind::Mesh:
      break;
  }
  throw InputError("buildMesh", "shape", toString(shape.kind),
                   "has no procedural recipe (a mesh comes from a file)");
}

EyeSpaceLight toEyeSpace(const Scene& scene, const Light& light) {
  // In double, like the CPU reference: the eye-space light is the input to every shading test.
  const Camera& camera = scene.camera;
  const glm::dmat4 view =
      glm::lookAtRH(glm::dvec3(camera.position), glm::dvec3(camera.target), glm::dvec3(camera.up));
  glm::dmat4 toEye(1.0);
  switch (light.attachment) {
    case LightAttachment::World:
      toEye = view;
      break;
    case LightAttachment::Camera:
      break;
    case LightAttachment::Node:
      toEye = view * glm::dmat4(scene.objects.at(static_cast<std::size_t>(light.node)).model);
      break;
  }
  EyeSpaceLight eye;
  // A directional light (w = 0) is carried as a direction: the translation drops out.
  eye.position = toEye * glm::dvec4(light.position);
  // The spot axis is a direction too (OpenGL transforms it by the upper 3x3 of ModelView).
  const glm::dvec3 axis = glm::dmat3(toEye) * glm::dvec3(light.spotDirection);
  const double length = glm::length(axis);
  eye.spotDirection = length > 0.0 ? axis / length : glm::dvec3(0.0);
  return eye;
}

}  // namespace facet
