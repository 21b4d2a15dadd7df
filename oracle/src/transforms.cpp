#include "facet_oracle/transforms.hpp"

#include <cmath>
#include <numbers>

namespace facet::oracle {

glm::dvec3 toDouble(const glm::vec3& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}

glm::dvec4 toDouble(const glm::vec4& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z),
          static_cast<double>(v.w)};
}

glm::dmat4 toDouble(const glm::mat4& m) {
  glm::dmat4 out;
  for (int c = 0; c < 4; ++c) out[c] = toDouble(m[c]);
  return out;
}

glm::dmat4 viewMatrix(const facet::Camera& camera) {
  const glm::dvec3 eye = toDouble(camera.position);
  const glm::dvec3 forward = glm::normalize(toDouble(camera.target) - eye);
  const glm::dvec3 side = glm::normalize(glm::cross(forward, toDouble(camera.up)));
  const glm::dvec3 up = glm::cross(side, forward);
  // Rows side, up, -forward: eye space x right, y up, and the eye looking down -z.
  glm::dmat4 view(1.0);
  for (int i = 0; i < 3; ++i) {
    view[i][0] = side[i];
    view[i][1] = up[i];
    view[i][2] = -forward[i];
  }
  view[3][0] = -glm::dot(side, eye);
  view[3][1] = -glm::dot(up, eye);
  view[3][2] = glm::dot(forward, eye);
  return view;
}

glm::dmat4 projectionMatrix(const facet::Camera& camera, double aspect) {
  const double n = static_cast<double>(camera.nearPlane);
  const double f = static_cast<double>(camera.farPlane);
  glm::dmat4 p(0.0);
  if (camera.projection == facet::Camera::Projection::Perspective) {
    const double fovY = static_cast<double>(camera.fovYDegrees) * std::numbers::pi / 180.0;
    const double cot = 1.0 / std::tan(fovY / 2.0);
    p[0][0] = cot / aspect;
    p[1][1] = cot;
    // z_clip = (f z + f n) / (n - f), w = -z: z_ndc is 0 at z = -n and 1 at z = -f.
    p[2][2] = f / (n - f);
    p[2][3] = -1.0;
    p[3][2] = -(f * n) / (f - n);
  } else {
    const double h = static_cast<double>(camera.orthoHeight);
    const double w = h * aspect;
    p[0][0] = 2.0 / w;
    p[1][1] = 2.0 / h;
    p[2][2] = -1.0 / (f - n);
    p[3][2] = -n / (f - n);
    p[3][3] = 1.0;
  }
  return p;
}

glm::dmat4 modelViewMatrix(const facet::Scene& scene, const facet::Object& object) {
  return viewMatrix(scene.camera) * toDouble(object.model);
}

glm::dmat3 normalMatrix(const glm::dmat4& modelView) {
  const glm::dmat3 m(modelView);
  const double scale = std::cbrt(std::abs(glm::determinant(m)));
  return glm::transpose(glm::inverse(m)) * scale;
}

glm::dvec2 ndcToFramebuffer(const glm::dvec2& ndc, int width, int height) {
  return {(ndc.x + 1.0) * 0.5 * static_cast<double>(width),
          (1.0 - ndc.y) * 0.5 * static_cast<double>(height)};
}

}  // namespace facet::oracle
