// SPDX-License-Identifier: MIT
// The study's scenes: one object (sphere, torus, plane or teapot) under one light, in a placement
// of the study's own (docs/STUDY.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "facet/mesh.hpp"
#include "facet/scene.hpp"

namespace facet::study {

inline constexpr ShadingMethod kMethods[] = {ShadingMethod::Flat, ShadingMethod::Gouraud,
                                             ShadingMethod::Phong};
// Alpha 0: uncovered pixels are known.
inline const glm::vec4 kBackground{0.0f, 0.0f, 0.0f, 0.0f};

enum class LightPlacement { PointNear, PointFar, Directional, Spot };
const char* toString(LightPlacement p);
inline constexpr LightPlacement kPlacements[] = {LightPlacement::PointNear,
                                                 LightPlacement::PointFar,
                                                 LightPlacement::Directional, LightPlacement::Spot};

// One scene of the study: a single object (its shape, placement, material) under one light.
struct Case {
  std::string scene;  // sphere | torus | plane | teapot
  LightPlacement light = LightPlacement::PointNear;
  double lightDistance = 0.0;  // 0: the placement's default
  glm::dvec3 lightDirection{0.45, 0.55, 0.7};
  double shininess = 100.0;
  int size = 256;
  glm::dvec3 offset{0.0};       // object moved by this (held-out placements)
  double scale = 1.0;           // and scaled
  double cameraDistance = 0.0;  // 0: the scene's default
  bool lectureLight = false;    // the lecture's camera-attached light at (2, 2, 1)
};

// The study's scenes, in the order they are swept.
inline const char* const kScenes[] = {"sphere", "torus", "plane", "teapot"};

Material studyMaterial(float shininess);
// The scene's shape at its default tessellation.
Shape baseShape(const std::string& scene);
// The swept tessellations of a scene's shape, coarse to fine (the first five with --quick).
std::vector<Shape> studyLadder(const std::string& scene, bool quick);
// The scene of a case with the object at the given tessellation (mesh built by the caller).
Scene buildScene(const Case& c, const Shape& shape, std::shared_ptr<const Mesh> mesh);

}  // namespace facet::study
