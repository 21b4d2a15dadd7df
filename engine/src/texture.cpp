// SPDX-License-Identifier: MIT
#include "facet/texture.hpp"

#include <cmath>

namespace facet {

void TextureTransform::rows(glm::vec3& row0, glm::vec3& row1) const {
  // T * R * S as the extension's GLSL writes it: R = mat3(cos, sin, 0, -sin, cos, 0, 0, 0, 1),
  // column-major, so its rows are (cos, -sin) and (sin, cos).
  const float c = std::cos(rotation);
  const float s = std::sin(rotation);
  row0 = glm::vec3(c * scale.x, -s * scale.y, offset.x);
  row1 = glm::vec3(s * scale.x, c * scale.y, offset.y);
}

}  // namespace facet
