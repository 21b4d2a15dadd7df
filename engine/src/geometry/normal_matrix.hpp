// SPDX-License-Identifier: MIT
// The matrix that carries normals to eye space, as the renderer, the auto estimate and the auto
// features use it: the inverse transpose of ModelView's 3x3, times cbrt |det|. The factor makes
// it the same for every uniform scale of the scene, so that the zero-normal test in shade() does
// not depend on the scene's size (a scale of 1e6 would otherwise shrink every normal below it).
// The CPU reference (oracle transforms.cpp) applies the same rule with its own code.
#pragma once

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_inverse.hpp>

namespace facet::geometry {

inline glm::dmat3 normalMatrix(const glm::dmat3& linear) {
  return glm::inverseTranspose(linear) * std::cbrt(std::abs(glm::determinant(linear)));
}

}  // namespace facet::geometry
