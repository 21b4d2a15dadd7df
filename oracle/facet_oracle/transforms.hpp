// The oracle's own camera and normal transforms, in double precision, built from the raw Camera
// and Object fields. Deliberately not glm::lookAt / glm::perspective or facet::Camera::view():
// the point of the oracle is to re-derive the conventions, so a shared mistake cannot hide.
//
// Conventions (the GPU renderer follows the same):
//  - view: right-handed look-at, the eye looks down -Z of eye space;
//  - projection: clip-space depth in [0, 1] (0 at the near plane), NDC +Y up;
//  - framebuffer: x_fb = (x_ndc + 1) / 2 * W, y_fb = (1 - y_ndc) / 2 * H, row 0 at the top.
#pragma once

#include <glm/glm.hpp>

#include "facet/scene.hpp"

namespace facet::oracle {

glm::dvec3 toDouble(const glm::vec3& v);
glm::dvec4 toDouble(const glm::vec4& v);
glm::dmat4 toDouble(const glm::mat4& m);

// World -> eye: lookAt(camera.position, camera.target, camera.up), right-handed.
glm::dmat4 viewMatrix(const facet::Camera& camera);

// Eye -> clip. Perspective: vertical fovYDegrees, `aspect` = width / height. Orthographic: a
// volume orthoHeight high and orthoHeight * aspect wide, centred on the view axis. Depth in [0, 1].
glm::dmat4 projectionMatrix(const facet::Camera& camera, double aspect);

// View * object.model.
glm::dmat4 modelViewMatrix(const facet::Scene& scene, const facet::Object& object);

// Inverse transpose of the upper-left 3x3 of `modelView`, times cbrt |det|: carries normals to
// eye space. Differs from the upper 3x3 of `modelView` itself as soon as the scale is
// non-uniform. The factor makes it independent of a uniform scale (a unit normal stays unit
// under rotation and uniform scale), so that the zero-normal test of the equation means the
// same at every scene size, as the renderer does it.
glm::dmat3 normalMatrix(const glm::dmat4& modelView);

// NDC x/y -> framebuffer pixel coordinates (y down, pixel (i, j) covers [i, i+1) x [j, j+1)).
glm::dvec2 ndcToFramebuffer(const glm::dvec2& ndc, int width, int height);

}  // namespace facet::oracle
