// SPDX-License-Identifier: MIT
// The draw list of one frame, as plain data: which objects are drawn, with
// which pipeline key, and in which order (opaque objects in scene order, then
// translucent ones back to front by the eye-space depth of their origin, ties
// in scene order). Pure CPU: recording the draws is the only step that needs a
// device (render/frame_recording.hpp), so a unit test can check the order
// against the CPU reference's own (facet_oracle/draw_order.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "facet/renderer.hpp"
#include "facet/scene.hpp"
#include "pipeline_key.hpp"
#include "render/light_packing.hpp"

namespace facet::render {

// What the culling of hidden back faces needs to know of a mesh, measured once
// per mesh.
struct MeshShape {
  bool closedOutward = false;  // isClosedOutward(mesh)
  glm::vec3 boundsCenter{0.0f};
  float boundsRadius = 0.0f;  // a sphere around every position
};
MeshShape measureMesh(const Mesh& mesh);

// True when none of the object's back faces can be seen, so culling them leaves
// every pixel as it is: the mesh is closed with outward winding, the object is
// opaque, and the whole bounding sphere lies beyond the near plane (so the
// camera is outside the mesh and nothing of it is clipped away). Every ray from
// the camera then meets a front face before any back face.
bool hiddenFacesCulled(const Object& object, const MeshShape& mesh, const glm::mat4& modelView,
                       const Camera& camera);

struct DrawListSettings {
  std::optional<ShadingMethod> method;  // overrides every object's (RenderSettings::method)
  VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
  pipeline::Samples samples = pipeline::Samples::One;
  FlatStrategy flatStrategy = FlatStrategy::VertexPulling;  // resolved: never Automatic
  bool cullHiddenFaces = true;                              // RenderSettings::cullHiddenFaces
};

struct Draw {
  std::uint32_t object = 0;  // index into Scene::objects
  glm::mat4 modelView{1.0f};
  float eyeDepth = 0.0f;  // eye-space z of the model's origin (the translucent sort key)
  bool hiddenFacesCulled = false;
  PipelineKey key;  // complete; key.translucent() says which pass
};

struct DrawList {
  std::vector<Draw> draws;  // one per drawn object, in scene order
  // Indices into `draws` in drawing order: opaque in scene order, then
  // translucent back to front.
  std::vector<std::uint32_t> order;
};

// The shape of an object's mesh; asked for every drawn object when hidden faces
// may be culled.
using MeshShapeOf = std::function<MeshShape(const Mesh&)>;

// `view` is scene.camera.view(). Objects without a mesh or without triangles
// are not drawn. Requires a valid scene.
DrawList buildDrawList(const Scene& scene, const glm::mat4& view, const LightBits& lights,
                       const DrawListSettings& settings, const MeshShapeOf& shapeOf);

}  // namespace facet::render
