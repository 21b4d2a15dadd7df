// SPDX-License-Identifier: MIT
// An object's features in one view (auto_features.hpp): its size and edges on screen, the turns
// of its normals and of the directions to its lights and the eye, and the two estimates.
#include "auto/auto_features.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/gtc/matrix_access.hpp>

#include "auto/error_estimate.hpp"
#include "auto/outline_estimate.hpp"
#include "geometry/normal_matrix.hpp"

namespace facet {

namespace {

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The largest specular term k_s I_s (N.H)^beta (max over channels) at the front-facing vertices
// lit from the front, in eye space; attenuation and spot cones are ignored (they only lower it).
double specularPeak(const Scene& scene, const Object& object, const Mesh& mesh) {
  const glm::dmat4 modelView = glm::dmat4(scene.camera.view()) * glm::dmat4(object.model);
  const glm::dmat3 normalMatrix = geometry::normalMatrix(glm::dmat3(modelView));
  const Material& m = object.material;
  double peak = 0.0;
  for (const Light& light : scene.lights) {
    const double ks = std::max({m.specular.r * light.specular.r, m.specular.g * light.specular.g,
                                m.specular.b * light.specular.b});
    if (ks <= 0.0) continue;
    const EyeSpaceLight eye = toEyeSpace(scene, light);
    double best = 0.0;
    for (std::size_t v = 0; v < mesh.positions.size() && v < mesh.normals.size(); ++v) {
      const glm::dvec3 p = glm::dvec3(modelView * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0));
      glm::dvec3 n = normalMatrix * glm::dvec3(mesh.normals[v]);
      if (glm::dot(n, n) < 1e-12) continue;
      n = glm::normalize(n);
      const glm::dvec3 toEye = glm::normalize(-p);
      if (object.twoSided && glm::dot(n, toEye) < 0.0) n = -n;
      if (glm::dot(n, toEye) <= 0.0) continue;
      const glm::dvec3 l = light.directional()
                               ? glm::normalize(glm::dvec3(eye.position))
                               : glm::normalize(glm::dvec3(eye.position) / eye.position.w - p);
      if (glm::dot(n, l) <= 0.0) continue;
      const glm::dvec3 h = l + toEye;
      if (glm::dot(h, h) < 1e-12) continue;
      best = std::max(best, std::pow(std::max(glm::dot(n, glm::normalize(h)), 0.0),
                                     static_cast<double>(m.shininess)));
    }
    peak = std::max(peak, ks * best);
  }
  return peak;
}

}  // namespace

AutoFeatures measureFeatures(const Scene& scene, const Object& object, const Mesh& mesh, int width,
                             int height) {
  AutoFeatures f;
  f.triangles = mesh.triangleCount();
  f.kind = object.shape.kind;
  if (mesh.positions.empty()) return f;
  const glm::dmat4 modelView = glm::dmat4(scene.camera.view()) * glm::dmat4(object.model);
  const glm::dmat3 linear(modelView);
  const double scale =
      std::max({glm::length(glm::column(linear, 0)), glm::length(glm::column(linear, 1)),
                glm::length(glm::column(linear, 2))});

  glm::dvec3 low(mesh.positions[0]), high(mesh.positions[0]);
  for (const glm::vec3& p : mesh.positions) {
    low = glm::min(low, glm::dvec3(p));
    high = glm::max(high, glm::dvec3(p));
  }
  const glm::dvec3 centre = 0.5 * (low + high);
  double radius = 0.0;
  for (const glm::vec3& p : mesh.positions)
    radius = std::max(radius, glm::length(glm::dvec3(p) - centre));
  radius *= scale;
  const glm::dvec3 centreEye = glm::dvec3(modelView * glm::dvec4(centre, 1.0));

  std::vector<double> turns, lengths;
  turns.reserve(mesh.indices.size());
  lengths.reserve(mesh.indices.size());
  const bool hasNormals = mesh.normals.size() == mesh.positions.size();
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = mesh.indices[t + static_cast<std::size_t>(e)];
      const std::uint32_t b = mesh.indices[t + static_cast<std::size_t>((e + 1) % 3)];
      if (a >= mesh.positions.size() || b >= mesh.positions.size()) continue;
      const double length =
          glm::length(glm::dvec3(mesh.positions[a]) - glm::dvec3(mesh.positions[b])) * scale;
      if (length <= 0.0) continue;  // a collapsed edge (a pole or a patch's degenerate corner)
      lengths.push_back(length);
      if (hasNormals) {
        const glm::dvec3 na(mesh.normals[a]), nb(mesh.normals[b]);
        if (glm::dot(na, na) > 1e-12 && glm::dot(nb, nb) > 1e-12)
          turns.push_back(angleBetween(na, nb));
      }
    }
  }
  f.normalTurn = percentile(turns, 0.99);
  const double edge = percentile(lengths, 0.95);
  const double nearDistance = 0.25 * std::max(radius, 1e-9);

  const bool specular =
      object.material.hasSpecular() && specularPeak(scene, object, mesh) >= 0.5 / 255.0;
  if (specular) f.shininess = object.material.shininess;
  for (const Light& light : scene.lights) {
    if (light.directional()) continue;
    const EyeSpaceLight eye = toEyeSpace(scene, light);
    const glm::dvec3 position = glm::dvec3(eye.position) / eye.position.w;
    const double distance = std::max(glm::length(position - centreEye) - radius, nearDistance);
    f.lightTurn = std::max(f.lightTurn, edge / distance);
    if (light.spot()) {
      f.spotSharpness = std::max({f.spotSharpness, double(light.spotExponent), kSpotEdgeSharpness});
    }
  }
  const bool perspective = scene.camera.projection == Camera::Projection::Perspective;
  if (perspective && specular) {
    f.viewTurn = edge / std::max(glm::length(centreEye) - radius, nearDistance);
  }

  // On screen: pixels per unit length at the object's depth.
  double pixelsPerUnit = 0.0;
  if (perspective) {
    const double depth = -centreEye.z;
    const double halfHeight = std::tan(glm::radians(double(scene.camera.fovYDegrees)) / 2.0);
    pixelsPerUnit = depth > radius ? 0.5 * height / (depth * halfHeight)
                                   : 0.5 * height / (std::max(radius, 1e-9) * halfHeight);
  } else {
    pixelsPerUnit = height / std::max(double(scene.camera.orthoHeight), 1e-9);
  }
  f.screenRadiusPx = radius * pixelsPerUnit;
  f.edgePx = edge * pixelsPerUnit;
  f.coveredPixels = std::min(std::numbers::pi * f.screenRadiusPx * f.screenRadiusPx,
                             static_cast<double>(width) * static_cast<double>(height));
  const detail::ErrorEstimate estimate = detail::estimateErrors(scene, object, mesh, width, height);
  f.estimatedP99 = estimate.p99;
  f.estimatedInterior = estimate.interiorPixels;
  const detail::OutlineEstimate outline =
      detail::estimateOutline(scene, object, mesh, width, height);
  f.outlinePx = outline.maxPx;
  f.outlineP99Px = outline.p99Px;
  return f;
}

}  // namespace facet
