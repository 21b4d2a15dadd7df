// Small scenes the tests are built from, each a few lines, so that a test reads like the rule it
// checks.
#pragma once

#include <ostream>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "facet/scene.hpp"

namespace facet {
// Test names and failure messages print the method by name.
inline void PrintTo(ShadingMethod method, std::ostream* out) {
  *out << toString(method);
}
}  // namespace facet

namespace facet::test {

inline const ShadingMethod kAllMethods[] = {ShadingMethod::Flat, ShadingMethod::Gouraud,
                                            ShadingMethod::Phong};

inline std::string methodName(const ::testing::TestParamInfo<ShadingMethod>& info) {
  return toString(info.param);
}

// The lecture's material: k_a*I_a = 0.1, k_d = (0.8, 0.3, 0.2), k_s = 1, shininess 100.
inline Material lectureMaterial() {
  Material m;
  m.ambient = {0.1f, 0.1f, 0.1f, 1.0f};
  m.diffuse = {0.8f, 0.3f, 0.2f, 1.0f};
  m.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  m.shininess = 100.0f;
  return m;
}

inline Light pointLight(glm::vec3 position, LightAttachment attachment = LightAttachment::World) {
  Light light;
  light.position = glm::vec4(position, 1.0f);
  light.ambient = {1.0f, 1.0f, 1.0f, 1.0f};
  light.attachment = attachment;
  return light;
}

inline Light directionalLight(glm::vec3 from) {
  Light light;
  light.position = glm::vec4(from, 0.0f);
  light.ambient = {1.0f, 1.0f, 1.0f, 1.0f};
  return light;
}

inline Object sphereObject(int segments, int rings, const Material& material = lectureMaterial(),
                           glm::mat4 model = glm::mat4(1.0f)) {
  Object object;
  object.name = "sphere";
  object.shape.kind = ShapeKind::Sphere;
  object.shape.segments = segments;
  object.shape.rings = rings;
  object.mesh = buildMesh(object.shape);
  object.material = material;
  object.model = model;
  return object;
}

inline Object planeObject(float size, int divisions, const Material& material,
                          glm::mat4 model = glm::mat4(1.0f)) {
  Object object;
  object.name = "plane";
  object.shape.kind = ShapeKind::Plane;
  object.shape.size = size;
  object.shape.divisions = divisions;
  object.mesh = buildMesh(object.shape);
  object.material = material;
  object.model = model;
  return object;
}

inline Object torusObject(float majorRadius, float minorRadius, int majorSegments,
                          int minorSegments, const Material& material = lectureMaterial(),
                          glm::mat4 model = glm::mat4(1.0f)) {
  Object object;
  object.name = "torus";
  object.shape.kind = ShapeKind::Torus;
  object.shape.majorRadius = majorRadius;
  object.shape.minorRadius = minorRadius;
  object.shape.majorSegments = majorSegments;
  object.shape.minorSegments = minorSegments;
  object.mesh = buildMesh(object.shape);
  object.material = material;
  object.model = model;
  return object;
}

inline Object teapotObject(int level, const Material& material = lectureMaterial(),
                           glm::mat4 model = glm::mat4(1.0f)) {
  Object object;
  object.name = "teapot";
  object.shape.kind = ShapeKind::Teapot;
  object.shape.level = level;
  object.mesh = buildMesh(object.shape);
  object.material = material;
  object.model = model;
  return object;
}

inline Object meshObject(Mesh mesh, const Material& material, glm::mat4 model = glm::mat4(1.0f)) {
  Object object;
  object.name = "mesh";
  object.shape.kind = ShapeKind::Mesh;
  object.mesh = std::make_shared<const Mesh>(std::move(mesh));
  object.material = material;
  object.model = model;
  return object;
}

// The lecture sphere of the peer benchmark: camera at (0, 0, 3), 45 degrees, one point light at
// (2, 2, 1) attached to the camera.
inline Scene lectureSphereScene(int segments) {
  Scene scene;
  scene.camera.position = {0.0f, 0.0f, 3.0f};
  scene.lights.push_back(pointLight({2.0f, 2.0f, 1.0f}, LightAttachment::Camera));
  scene.objects.push_back(sphereObject(segments, segments / 2));
  return scene;
}

}  // namespace facet::test
