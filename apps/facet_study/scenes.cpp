// SPDX-License-Identifier: MIT
#include "scenes.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "auto/tessellation_ladder.hpp"

namespace facet::study {

const char* toString(LightPlacement p) {
  switch (p) {
    case LightPlacement::PointNear:
      return "point-near";
    case LightPlacement::PointFar:
      return "point-far";
    case LightPlacement::Directional:
      return "directional";
    case LightPlacement::Spot:
      return "spot";
  }
  return "?";
}

Material studyMaterial(float shininess) {
  Material m;
  m.ambient = {0.1f, 0.1f, 0.1f, 1.0f};
  m.diffuse = {0.8f, 0.3f, 0.2f, 1.0f};
  m.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  m.shininess = shininess;
  return m;
}

Shape baseShape(const std::string& scene) {
  Shape shape;
  if (scene == "sphere") {
    shape.kind = ShapeKind::Sphere;
  } else if (scene == "torus") {
    shape.kind = ShapeKind::Torus;
    shape.majorRadius = 1.0f;
    shape.minorRadius = 0.4f;
  } else if (scene == "plane") {
    shape.kind = ShapeKind::Plane;
    shape.size = 3.0f;
  } else {
    shape.kind = ShapeKind::Teapot;
  }
  return shape;
}

std::vector<Shape> studyLadder(const std::string& scene, bool quick) {
  std::vector<Shape> l = tessellationLadder(baseShape(scene));
  if (quick && l.size() > 5) l.resize(5);
  return l;
}

Scene buildScene(const Case& c, const Shape& shape, std::shared_ptr<const Mesh> mesh) {
  Scene scene;
  scene.background = kBackground;
  Object object;
  object.name = c.scene;
  object.shape = shape;
  object.mesh = std::move(mesh);
  object.material = studyMaterial(static_cast<float>(c.shininess));
  glm::mat4 model(1.0f);
  float distance = 3.0f;
  glm::vec3 eyeDirection{0.0f, 0.0f, 1.0f};
  if (c.scene == "torus") {
    model = glm::rotate(model, glm::radians(55.0f), glm::vec3(1, 0, 0));
    distance = 3.6f;
  } else if (c.scene == "plane") {
    eyeDirection = glm::normalize(glm::vec3(0.0f, 0.62f, 0.78f));
    distance = 3.6f;
  } else if (c.scene == "teapot") {
    model = glm::scale(glm::translate(model, glm::vec3(0.0f, -0.75f, 0.0f)), glm::vec3(0.5f));
    eyeDirection = glm::normalize(glm::vec3(0.0f, 0.25f, 1.0f));
    distance = 4.2f;
  }
  if (c.cameraDistance > 0.0) distance = static_cast<float>(c.cameraDistance);
  object.model = glm::translate(glm::mat4(1.0f), glm::vec3(c.offset)) *
                 glm::scale(glm::mat4(1.0f), glm::vec3(static_cast<float>(c.scale))) * model;
  scene.camera.position = eyeDirection * distance;
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  scene.objects.push_back(object);

  Light light;
  light.ambient = light.diffuse = light.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  const glm::vec3 centre(c.offset);
  const glm::vec3 dir(glm::normalize(c.lightDirection));
  const float size = static_cast<float>(c.scale) * (c.scene == "plane" ? 1.5f : 1.0f);
  if (c.lectureLight) {
    light.position = {2.0f, 2.0f, 1.0f, 1.0f};
    light.attachment = LightAttachment::Camera;
  } else {
    switch (c.light) {
      case LightPlacement::PointNear:
      case LightPlacement::PointFar: {
        const double d = c.lightDistance > 0.0
                             ? c.lightDistance
                             : (c.light == LightPlacement::PointNear ? 2.5 : 25.0);
        light.position = glm::vec4(centre + dir * static_cast<float>(d) * size, 1.0f);
        break;
      }
      case LightPlacement::Directional:
        light.position = glm::vec4(dir, 0.0f);
        break;
      case LightPlacement::Spot: {
        const double d = c.lightDistance > 0.0 ? c.lightDistance : 3.0;
        light.position = glm::vec4(centre + dir * static_cast<float>(d) * size, 1.0f);
        light.spotDirection = -dir;
        light.spotCutoffDegrees = 25.0f;
        light.spotExponent = 8.0f;
        break;
      }
    }
  }
  scene.lights.push_back(light);
  validateScene(scene, "facet_study");
  return scene;
}

}  // namespace facet::study
