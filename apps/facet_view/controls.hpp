// What the viewer's keys and mouse change, without any window: the live scene (camera, lights,
// object transforms, materials, tessellation) and the switches drawn over it (method, culling,
// two-sided lighting, translucency). drawnScene() is exactly what is rendered, and what a
// screenshot records beside its image.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "facet/scene.hpp"

namespace facet::view {

// What dragging, the arrow keys and the wheel move.
enum class MoveTarget { Camera, Light, Object };
const char* toString(MoveTarget target);

enum class Action {
  MethodFlat,
  MethodGouraud,
  MethodPhong,
  MethodScene,      // each object's own method, as in the scene file
  CycleMoveTarget,  // camera -> light -> object
  CycleAttachment,  // the selected light: world -> camera -> the selected object
  NextObject,
  NextLight,
  ToggleCulling,      // every object culls back faces / as in the scene
  ToggleTwoSided,     // every object lit on both sides / as in the scene
  ToggleTranslucent,  // the selected object at alpha 0.5 / as in the scene
  TessellationUp,     // every procedural shape twice as fine
  TessellationDown,
  ShininessUp,  // the selected object's shininess doubled
  ShininessDown,
  StepLeft,  // arrow keys: a step of the drag
  StepRight,
  StepUp,
  StepDown,
  Nearer,  // wheel / Page Up: camera zoom, light or object towards the camera's target
  Farther,
  Reset,
};

class Controls {
 public:
  explicit Controls(Scene scene);

  void apply(Action action);
  // A left-button drag of (dx, dy) pixels (x right, y down): orbits the camera, swings the light
  // around the camera's target, or turns the object about its origin.
  void drag(double dx, double dy);
  // A right-button drag: moves the camera (with its target), the light or the object in the
  // view plane, one pixel per pixel at the depth of the camera's target.
  void pan(double dx, double dy, int viewportHeight);
  // Wheel steps, positive towards the scene: each step 10% nearer.
  void scroll(double steps);

  Scene drawnScene() const;
  // The method of every object, or empty for "as the scene says".
  std::optional<ShadingMethod> methodOverride() const { return method_; }
  MoveTarget moveTarget() const { return moveTarget_; }
  int tessellationLevel() const { return tessellation_; }
  int selectedObject() const { return selectedObject_; }
  int selectedLight() const { return selectedLight_; }
  // "phong | moves camera | light 1/2 world | object teapot (shininess 100) | tess +0 (x1)"
  std::string status() const;
  std::uint64_t triangleCount() const;

  static constexpr int kMinTessellation = -4;
  static constexpr int kMaxTessellation = 4;

 private:
  void rebuildMeshes();
  void changeAttachment();
  glm::vec3 pivot() const;
  void rotateLight(const glm::mat4& worldRotation);
  void moveLight(const glm::vec3& worldOffset, float towardsPivot);

  Scene initial_;
  Scene scene_;  // camera, lights, object models, materials and meshes as changed so far
  std::optional<ShadingMethod> method_;
  MoveTarget moveTarget_ = MoveTarget::Camera;
  int selectedObject_ = 0;
  int selectedLight_ = 0;
  int tessellation_ = 0;
  bool cullBack_ = false;
  bool twoSided_ = false;
  std::vector<bool> translucent_;
};

// The shape with its tessellation parameters scaled by 2^level, within the shape's limits.
Shape tessellated(const Shape& shape, int level);

}  // namespace facet::view
