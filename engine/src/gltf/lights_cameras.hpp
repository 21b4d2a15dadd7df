// SPDX-License-Identifier: MIT
// KHR_lights_punctual and glTF's cameras onto the scene (docs/GLTF.md, "Lights", "Cameras"):
// each light at its node (attached to the node's object where it has one), glTF's intensity and
// range and cone onto the lecture's light (or glTF's own falloff), the camera chosen by option
// or met first in the tree, else one that frames the scene's bounds, and the headlight a model
// without lights gets.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "facet/scene.hpp"
#include "gltf/convert_context.hpp"

namespace facet::gltf {

class LightsAndCameras : ConvertPart {
 public:
  explicit LightsAndCameras(const ConvertContext& context) : ConvertPart(context) {}

  // The node's KHR_lights_punctual light, if it has one, as a light of the scene.
  void addNodeLight(int nodeIndex);
  // The scene's camera from the nodes in `order` (the tree walk's), else the framing one.
  void chooseCamera(const std::vector<int>& order);
  void addHeadlight();

 private:
  Light mapLight(std::size_t index);
  std::pair<glm::dvec3, glm::dvec3> bounds() const;
  void frameBounds(const glm::dvec3& low, const glm::dvec3& high);
};

}  // namespace facet::gltf
