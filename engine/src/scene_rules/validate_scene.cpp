// validateScene and the per-part checkers: every rule of SHADING_MODEL.md that a scene could
// break, reported with the field name the scene file uses. Values are rejected, never clamped.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "facet/errors.hpp"
#include "facet/scene.hpp"
#include "geometry/number_text.hpp"
#include "geometry/shape_limits.hpp"
#include "scene_rules/scene_checks.hpp"

namespace facet::detail {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
// A coordinate beyond this would overflow float in a squared length (|v|^2 of a vector with
// components up to 1e18 is at most 3e36, under FLT_MAX = 3.4e38): refused, not rendered wrong.
constexpr float kMaxCoordinate = 1e18f;
bool withinCoordinateBound(const glm::vec3& v) {
  return std::abs(v.x) <= kMaxCoordinate && std::abs(v.y) <= kMaxCoordinate &&
         std::abs(v.z) <= kMaxCoordinate;
}
const char* const kCoordinateBoundText =
    "each coordinate must be at most 1e18 in magnitude (its squared length would overflow "
    "float)";

bool finite(const glm::vec4& v) {
  return finite(glm::vec3(v)) && std::isfinite(v.w);
}

std::string join(const std::string& prefix, const char* field) {
  return prefix.empty() ? std::string(field) : prefix + "." + field;
}

void checkFiniteAtLeast(float value, float minimum, const std::string& source,
                        const std::string& field) {
  if (!std::isfinite(value) || value < minimum) {
    throw InputError(source, field, numberText(value),
                     "must be a finite number >= " + numberText(minimum));
  }
}

void checkNonZeroVector(const glm::vec3& v, const std::string& source, const std::string& field,
                        const char* what) {
  if (!finite(v)) throw InputError(source, field, vectorText(v), "must be finite");
  if (v == glm::vec3(0.0f)) {
    throw InputError(source, field, vectorText(v), std::string("must be non-zero: ") + what);
  }
}

}  // namespace

std::string numberText(double value) {
  return geometry::numberText(value);
}
std::string numberText(float value) {
  return geometry::numberText(value);
}

std::string vectorText(const float* values, int count) {
  std::string text = "[";
  for (int i = 0; i < count; ++i) {
    if (i > 0) text += ", ";
    text += geometry::numberText(values[i]);
  }
  return text + "]";
}
std::string vectorText(const glm::vec3& v) {
  const float values[3] = {v.x, v.y, v.z};
  return vectorText(values, 3);
}
std::string vectorText(const glm::vec4& v) {
  const float values[4] = {v.x, v.y, v.z, v.w};
  return vectorText(values, 4);
}

void checkColor(const glm::vec4& color, const std::string& source, const std::string& field) {
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(color[i]) || color[i] < 0.0f || color[i] > 1.0f) {
      throw InputError(source, field, vectorText(color),
                       "every component must be in [0, 1] (colours are not clamped)");
    }
  }
}

void checkMaterial(const Material& material, const std::string& source, const std::string& prefix) {
  checkColor(material.ambient, source, join(prefix, "ambient"));
  checkColor(material.diffuse, source, join(prefix, "diffuse"));
  checkColor(material.specular, source, join(prefix, "specular"));
  checkColor(material.emission, source, join(prefix, "emission"));
  checkFiniteAtLeast(material.shininess, 0.0f, source, join(prefix, "shininess"));
}

void checkShape(const Shape& shape, const std::string& source, const std::string& prefix) {
  using namespace geometry;
  switch (shape.kind) {
    case ShapeKind::Sphere:
      requireInRange(shape.segments, kSphereSegments, source, join(prefix, "segments"));
      requireInRange(shape.rings, kSphereRings, source, join(prefix, "rings"));
      requirePositive(shape.radius, source, join(prefix, "radius"));
      return;
    case ShapeKind::Plane:
      requirePositive(shape.size, source, join(prefix, "size"));
      requireInRange(shape.divisions, kPlaneDivisions, source, join(prefix, "divisions"));
      return;
    case ShapeKind::Cube:
      requirePositive(shape.size, source, join(prefix, "size"));
      return;
    case ShapeKind::Torus:
      requirePositive(shape.majorRadius, source, join(prefix, "major_radius"));
      requirePositive(shape.minorRadius, source, join(prefix, "minor_radius"));
      if (!(shape.minorRadius < shape.majorRadius)) {
        throw InputError(source, join(prefix, "minor_radius"), numberText(shape.minorRadius),
                         "must be less than major_radius (" + numberText(shape.majorRadius) +
                             "): a spindle torus intersects itself");
      }
      requireInRange(shape.majorSegments, kTorusMajorSegments, source,
                     join(prefix, "major_segments"));
      requireInRange(shape.minorSegments, kTorusMinorSegments, source,
                     join(prefix, "minor_segments"));
      return;
    case ShapeKind::Teapot:
      requireInRange(shape.level, kBezierLevel, source, join(prefix, "level"));
      return;
    case ShapeKind::Mesh:
      return;
  }
  throw InputError(source, join(prefix, "shape"), std::to_string(static_cast<int>(shape.kind)),
                   "not a ShapeKind");
}

void checkModelMatrix(const glm::mat4& model, const std::string& source, const std::string& field) {
  for (int column = 0; column < 4; ++column) {
    if (!finite(model[column])) {
      throw InputError(source, field,
                       "column " + std::to_string(column) + " = " + vectorText(model[column]),
                       "must be finite");
    }
  }
  if (!withinCoordinateBound(glm::vec3(model[3])))
    throw InputError(source, field, "translation " + vectorText(glm::vec3(model[3])),
                     kCoordinateBoundText);
  if (model[0][3] != 0.0f || model[1][3] != 0.0f || model[2][3] != 0.0f || model[3][3] != 1.0f) {
    throw InputError(
        source, field,
        "bottom row " + vectorText(glm::vec4(model[0][3], model[1][3], model[2][3], model[3][3])),
        "must be (0, 0, 0, 1): projective model transforms are not supported");
  }
  const glm::dmat3 linear = glm::dmat3(glm::dmat4(model));
  const double determinant = glm::determinant(linear);
  if (!(determinant > 0.0)) {
    throw InputError(source, field, "determinant " + numberText(determinant),
                     determinant == 0.0
                         ? "the linear part must be invertible (a scale of 0 flattens the "
                           "object and leaves its normals undefined)"
                         : "mirroring transforms (negative determinant, e.g. a negative "
                           "scale) are not supported: they turn the winding inside out");
  }
  const glm::dmat3 inverse = glm::inverse(linear);
  for (int column = 0; column < 3; ++column) {
    for (int row = 0; row < 3; ++row) {
      if (!(std::abs(inverse[column][row]) <
            static_cast<double>(std::numeric_limits<float>::max()))) {
        throw InputError(source, field, "determinant " + numberText(determinant),
                         "the linear part is too close to singular for a float normal matrix");
      }
    }
  }
}

void checkCamera(const Camera& camera, const std::string& source, const FieldOf& fieldOf) {
  if (!finite(camera.position)) {
    throw InputError(source, fieldOf("position"), vectorText(camera.position), "must be finite");
  }
  if (!finite(camera.target)) {
    throw InputError(source, fieldOf("target"), vectorText(camera.target), "must be finite");
  }
  if (!withinCoordinateBound(camera.position))
    throw InputError(source, fieldOf("position"), vectorText(camera.position),
                     kCoordinateBoundText);
  if (!withinCoordinateBound(camera.target))
    throw InputError(source, fieldOf("target"), vectorText(camera.target), kCoordinateBoundText);
  // Relative to the scene's own size (the camera's distance from the origin), so that a scene
  // of a few nanometres is as good as one of a few metres; the difference must only survive
  // float precision, and a camera at the origin looking at the origin is refused.
  const glm::dvec3 forward = glm::dvec3(camera.target) - glm::dvec3(camera.position);
  const double scale =
      std::max(glm::length(glm::dvec3(camera.position)), glm::length(glm::dvec3(camera.target)));
  if (!(glm::length(forward) > 1e-6 * scale) || !(glm::length(forward) > 0.0)) {
    throw InputError(source, fieldOf("target"), vectorText(camera.target),
                     "must differ from the camera position " + vectorText(camera.position));
  }
  checkNonZeroVector(camera.up, source, fieldOf("up"), "it gives the camera's roll");
  const double sine =
      glm::length(glm::cross(glm::normalize(forward), glm::normalize(glm::dvec3(camera.up))));
  if (!(sine > 1e-6)) {
    throw InputError(
        source, fieldOf("up"), vectorText(camera.up),
        "must not be parallel to the view direction " + vectorText(glm::vec3(forward)));
  }
  if (camera.projection != Camera::Projection::Perspective &&
      camera.projection != Camera::Projection::Orthographic) {
    throw InputError(source, fieldOf("projection"),
                     std::to_string(static_cast<int>(camera.projection)),
                     "must be perspective or orthographic");
  }
  if (!std::isfinite(camera.fovYDegrees) || !(camera.fovYDegrees > 0.0f) ||
      !(camera.fovYDegrees < 180.0f)) {
    throw InputError(source, fieldOf("fov_y"), numberText(camera.fovYDegrees),
                     "must be in (0, 180) degrees");
  }
  geometry::requirePositive(camera.orthoHeight, source, fieldOf("ortho_height"));
  geometry::requirePositive(camera.nearPlane, source, fieldOf("near"));
  if (!std::isfinite(camera.farPlane) || !(camera.farPlane > camera.nearPlane)) {
    throw InputError(source, fieldOf("far"), numberText(camera.farPlane),
                     "must be finite and greater than near (" + numberText(camera.nearPlane) + ")");
  }
}

void checkCamera(const Camera& camera, const std::string& source, const std::string& prefix) {
  checkCamera(camera, source,
              [&](std::string_view key) { return join(prefix, std::string(key).c_str()); });
}

void checkLight(const Light& light, std::size_t objectCount, const std::string& source,
                const std::string& prefix) {
  checkColor(light.ambient, source, join(prefix, "ambient"));
  checkColor(light.diffuse, source, join(prefix, "diffuse"));
  checkColor(light.specular, source, join(prefix, "specular"));

  if (!finite(light.position)) {
    throw InputError(source, join(prefix, "position"), vectorText(light.position),
                     "must be finite");
  }
  if (!withinCoordinateBound(glm::vec3(light.position)))
    throw InputError(source, join(prefix, "position"), vectorText(light.position),
                     kCoordinateBoundText);
  if (light.position.w != 0.0f && light.position.w != 1.0f) {
    throw InputError(source, join(prefix, "position"), vectorText(light.position),
                     "w must be 1 (a point or spot light) or 0 (a directional light)");
  }
  if (light.directional()) {
    checkNonZeroVector(glm::vec3(light.position), source, join(prefix, "direction"),
                       "it is the direction the light comes from");
  }

  const glm::vec3& att = light.attenuation;
  if (!finite(att) || att.x < 0.0f || att.y < 0.0f || att.z < 0.0f) {
    throw InputError(source, join(prefix, "attenuation"), vectorText(att),
                     "a, b and c of 1 / (a + b d + c d^2) must be finite and >= 0");
  }
  if (att == glm::vec3(0.0f)) {
    throw InputError(source, join(prefix, "attenuation"), vectorText(att),
                     "a, b and c must not all be zero");
  }

  const float cutoff = light.spotCutoffDegrees;
  if (!std::isfinite(cutoff) || (cutoff != 180.0f && (cutoff < 0.0f || cutoff > 90.0f))) {
    throw InputError(source, join(prefix, "spot_cutoff"), numberText(cutoff),
                     "must be in [0, 90] degrees, or exactly 180 (no cone)");
  }
  if (light.directional() && cutoff != 180.0f) {
    throw InputError(source, join(prefix, "spot_cutoff"), numberText(cutoff),
                     "a directional light has no cone (must be 180)");
  }
  checkFiniteAtLeast(light.spotExponent, 0.0f, source, join(prefix, "spot_exponent"));
  checkNonZeroVector(light.spotDirection, source, join(prefix, "spot_direction"),
                     "it is the axis of the cone");
  if (light.falloff != LightFalloff::Lecture && light.falloff != LightFalloff::Gltf) {
    throw InputError(source, join(prefix, "falloff"),
                     std::to_string(static_cast<int>(light.falloff)), "not a LightFalloff");
  }
  checkFiniteAtLeast(light.range, 0.0f, source, join(prefix, "range"));
  if (light.falloff == LightFalloff::Gltf && light.spot() &&
      !(light.spotInnerDegrees >= 0.0f && light.spotInnerDegrees <= cutoff)) {
    throw InputError(source, join(prefix, "spot_inner"), numberText(light.spotInnerDegrees),
                     "must be in [0, spot_cutoff] (" + numberText(cutoff) + ") degrees");
  }

  switch (light.attachment) {
    case LightAttachment::World:
    case LightAttachment::Camera:
      return;
    case LightAttachment::Node:
      if (light.node < 0 || static_cast<std::size_t>(light.node) >= objectCount) {
        throw InputError(source, join(prefix, "attach"), "node " + std::to_string(light.node),
                         "must name one of the " + std::to_string(objectCount) + " objects");
      }
      return;
  }
  throw InputError(source, join(prefix, "attach"),
                   std::to_string(static_cast<int>(light.attachment)), "not a LightAttachment");
}

}  // namespace facet::detail

namespace facet {
namespace {

void checkMesh(const std::shared_ptr<const Mesh>& mesh, const std::string& source,
               const std::string& field) {
  if (!mesh) throw InputError(source, field, "null", "every object needs a mesh (buildMesh)");
  const std::size_t vertexCount = mesh->positions.size();
  if (mesh->indices.size() % 3 != 0) {
    throw InputError(source, field, std::to_string(mesh->indices.size()) + " indices",
                     "a triangle list needs a multiple of 3 indices");
  }
  if (mesh->normals.size() != vertexCount) {
    throw InputError(source, field,
                     std::to_string(mesh->normals.size()) + " normals for " +
                         std::to_string(vertexCount) + " positions",
                     "needs one normal per position (computeVertexNormals)");
  }
  for (std::uint32_t index : mesh->indices) {
    if (index >= vertexCount) {
      throw InputError(source, field, "index " + std::to_string(index),
                       "out of range for " + std::to_string(vertexCount) + " positions");
    }
  }
  for (std::size_t v = 0; v < vertexCount; ++v) {
    const glm::vec3& p = mesh->positions[v];
    const glm::vec3& n = mesh->normals[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(n.x) ||
        !std::isfinite(n.y) || !std::isfinite(n.z)) {
      throw InputError(source, field, "vertex " + std::to_string(v),
                       "positions and normals must be finite");
    }
    if (!detail::withinCoordinateBound(p))
      throw InputError(source, field, "vertex " + std::to_string(v) + " = " + detail::vectorText(p),
                       detail::kCoordinateBoundText);
  }
}

bool validMethod(ShadingMethod method) {
  return method == ShadingMethod::Flat || method == ShadingMethod::Gouraud ||
         method == ShadingMethod::Phong;
}

}  // namespace

void validateScene(const Scene& scene, const std::string& source) {
  detail::validateScene(scene, source, detail::MeshKnownValid());
}

void detail::validateScene(const Scene& scene, const std::string& source,
                           const MeshKnownValid& knownValid) {
  if (!validMethod(scene.method)) {
    throw InputError(source, "method", std::to_string(static_cast<std::uint32_t>(scene.method)),
                     "must be flat, gouraud or phong");
  }
  checkColor(scene.globalAmbient, source, "ambient");
  checkColor(scene.background, source, "background");
  checkCamera(scene.camera, source, "camera");

  if (scene.lights.size() > static_cast<std::size_t>(kMaxLights)) {
    throw InputError(source, "lights", std::to_string(scene.lights.size()) + " lights",
                     "at most " + std::to_string(kMaxLights) + " lights are supported");
  }
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    checkLight(scene.lights[i], scene.objects.size(), source, "lights[" + std::to_string(i) + "]");
  }

  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    const std::string prefix = "objects[" + std::to_string(i) + "]";
    checkShape(object.shape, source, prefix);
    if (!knownValid || !knownValid(object.mesh.get()))
      checkMesh(object.mesh, source, prefix + ".mesh");
    checkModelMatrix(object.model, source, prefix + ".matrix");
    checkMaterial(object.material, source, prefix + ".material");
    if (object.backMaterial) checkMaterial(*object.backMaterial, source, prefix + ".back_material");
    if (object.method && !validMethod(*object.method)) {
      throw InputError(source, prefix + ".method",
                       std::to_string(static_cast<std::uint32_t>(*object.method)),
                       "must be flat, gouraud or phong");
    }
    if (object.cull != CullMode::None && object.cull != CullMode::Back &&
        object.cull != CullMode::Front) {
      throw InputError(source, prefix + ".cull", std::to_string(static_cast<int>(object.cull)),
                       "must be none, back or front");
    }
  }
}

}  // namespace facet
