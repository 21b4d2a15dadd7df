// SPDX-License-Identifier: MIT
#include "facet/texture.hpp"

#include <cmath>

namespace facet {

void TextureTransform::rows(glm::vec3& row0, glm::vec3& row1) const {
  // T * R * S with R's rows (cos, sin) and (-sin, cos): counter-clockwise in glTF's v-down UV
  // space, as the extension's prose, its example JSON, its TextureTransformTest sample model and
  // the common viewers have it. (The GLSL listing in the extension's README has the transpose;
  // KhronosGroup/glTF issue 1563.)
  const float c = std::cos(rotation);
  const float s = std::sin(rotation);
  row0 = glm::vec3(c * scale.x, s * scale.y, offset.x);
  row1 = glm::vec3(-s * scale.x, c * scale.y, offset.y);
}

}  // namespace facet
