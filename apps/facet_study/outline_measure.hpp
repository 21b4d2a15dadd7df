// The outline's measured error (docs/STUDY.md): how far the polygonal outline that the mesh
// projects lies from the true surface's outline, in pixels, with the oracle's analytic ray cast
// for the truth. Seen from the projected centre of the object, along `directions` screen rays
// evenly spaced in angle: the mesh's outer outline is the farthest point of the ray inside a
// projected triangle (exact, in the renderer's continuous screen coordinates), the truth's the
// farthest point whose pixel ray meets the true surface (oracle::intersectShape; a scan inwards
// from beyond the mesh's by whole pixels, then by 1/4 pixel within the last one, then bisection
// to 1e-4 pixel). The gap is the distance between the two points times |cos| of the angle
// between the ray and the true outline's normal there (from the neighbouring directions'
// points): the distance across the outline, not along the ray, which on a spout or a handle,
// whose outline runs nearly along the ray, would be many times the distance across it. (On a
// circle seen from its centre the factor is 1.) The outer outline only: a torus's hole, or a
// teapot's handle seen through, are not measured.
//
// Header-only so that tests/unit/auto_outline_test.cpp measures with the same code as the study.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <glm/glm.hpp>

#include "facet/scene.hpp"
#include "facet_oracle/ray_caster.hpp"

namespace facet::study {

struct OutlineMeasure {
  double maxPx = 0.0;   // the largest |gap| over the directions
  double p99Px = 0.0;   // its 99th percentile
  double meanPx = 0.0;  // signed mean: positive where the mesh lies inside the truth
  int directions = 0;
};

// `truthCache` (optional): per direction, the true outline's distance and the distance its
// search began at, for this object where it lies on screen. The truth does not depend on the
// mesh, so the study measures every tessellation of one placement against searches made once: a
// direction is searched again only where this mesh asks to begin farther out (a finer spout can
// reach beyond where a coarse one began the search), and the farther start's result is kept.
inline OutlineMeasure measureOutline(const Scene& scene, std::size_t objectIndex, int width,
                                     int height, int directions = 2048,
                                     std::vector<double>* truthCache = nullptr) {
  OutlineMeasure out;
  const Object& object = scene.objects.at(objectIndex);
  if (!object.mesh || object.mesh->indices.size() < 3) return out;
  const Mesh& mesh = *object.mesh;
  const glm::dmat4 model(object.model);
  const glm::dmat4 viewProjection = glm::dmat4(scene.camera.projectionZeroToOne(
                                        static_cast<float>(width) / static_cast<float>(height))) *
                                    glm::dmat4(scene.camera.view());
  const glm::dmat4 toClip = viewProjection * model;
  const auto toScreen = [&](const glm::dvec4& clip) {
    return glm::dvec2((clip.x / clip.w * 0.5 + 0.5) * width,
                      (clip.y / clip.w * 0.5 + 0.5) * height);
  };
  std::vector<glm::dvec2> screen(mesh.positions.size());
  std::vector<char> usable(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::dvec4 clip = toClip * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0);
    usable[v] = clip.w > 0.0 && clip.z >= 0.0 && clip.z <= clip.w;
    screen[v] = toScreen(clip);
  }
  const glm::dvec2 centre = toScreen(toClip * glm::dvec4(0.0, 0.0, 0.0, 1.0));

  // The truth: does the ray through screen point q meet the true surface (in object space)?
  const glm::dmat4 screenToObject = glm::inverse(toClip);
  const auto hits = [&](const glm::dvec2& q) {
    const double x = q.x / width * 2.0 - 1.0, y = q.y / height * 2.0 - 1.0;
    glm::dvec4 a = screenToObject * glm::dvec4(x, y, 0.0, 1.0);
    glm::dvec4 b = screenToObject * glm::dvec4(x, y, 1.0, 1.0);
    const glm::dvec3 origin = glm::dvec3(a) / a.w, end = glm::dvec3(b) / b.w;
    return !oracle::intersectShape(object.shape, origin, end - origin, 0.0, 1.0).empty();
  };

  if (truthCache && truthCache->size() != 2 * static_cast<std::size_t>(directions))
    truthCache->assign(2 * static_cast<std::size_t>(directions), -1.0);

  // Per direction: the mesh's outline (meshT) and the truth's (truthT), -1 where there is none.
  std::vector<double> meshTs(static_cast<std::size_t>(directions), -1.0);
  std::vector<double> truthTs(static_cast<std::size_t>(directions), -1.0);
  const auto direction = [&](int k) {
    const double angle = 2.0 * std::numbers::pi * (k + 0.5) / directions;
    return glm::dvec2(std::cos(angle), std::sin(angle));
  };
  for (int k = 0; k < directions; ++k) {
    const glm::dvec2 d = direction(k);
    // The mesh: the farthest t at which centre + t d lies in a projected triangle (Cyrus-Beck).
    double meshT = -1.0;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
      if (!usable[i0] || !usable[i1] || !usable[i2]) continue;
      const glm::dvec2 p[3] = {screen[i0], screen[i1], screen[i2]};
      const double area =
          (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
      if (std::abs(area) < 1e-12) continue;
      const double orient = area > 0.0 ? 1.0 : -1.0;
      double enter = 0.0, leave = 1e300;
      for (int e = 0; e < 3 && enter <= leave; ++e) {
        const glm::dvec2 a = p[e], b = p[(e + 1) % 3];
        // Inside: orient * cross(b - a, x - a) >= 0, linear in t along the ray.
        const double at0 =
            orient * ((b.x - a.x) * (centre.y - a.y) - (b.y - a.y) * (centre.x - a.x));
        const double slope = orient * ((b.x - a.x) * d.y - (b.y - a.y) * d.x);
        if (slope == 0.0) {
          if (at0 < 0.0) leave = -1.0;
        } else if (slope > 0.0) {
          enter = std::max(enter, -at0 / slope);
        } else {
          leave = std::min(leave, -at0 / slope);
        }
      }
      if (enter <= leave && leave < 1e300) meshT = std::max(meshT, leave);
    }
    if (meshT < 0.0) continue;
    // The truth: from beyond the mesh's outline inwards to the first hit, then
    // bisection between that hit and the miss before it (-1: the ray meets no surface).
    const double begin = meshT * 1.25 + 8.0;
    const std::size_t slot = 2 * static_cast<std::size_t>(k);
    double hit = -1.0;
    if (truthCache && (*truthCache)[slot + 1] >= begin) {
      hit = (*truthCache)[slot];
    } else {
      // A search that is kept begins farther out, so that finer meshes of the placement rarely
      // need another; the scan goes by whole pixels, then by quarters within the last one.
      const double start = truthCache ? meshT * 1.5 + 16.0 : begin;
      double miss = start;
      while (hits(centre + miss * d)) miss *= 1.5;
      hit = miss;
      while (hit > 0.0 && !hits(centre + hit * d)) hit -= 1.0;
      if (hit > 0.0) {
        const double coarse = hit;
        for (double fine = coarse + 0.75; fine > coarse; fine -= 0.25) {
          if (hits(centre + fine * d)) {
            hit = fine;
            break;
          }
        }
        double outside = hit + 0.25;
        for (int i = 0; i < 40 && outside - hit > 1e-4; ++i) {
          const double mid = 0.5 * (hit + outside);
          (hits(centre + mid * d) ? hit : outside) = mid;
        }
      } else {
        hit = -1.0;
      }
      if (truthCache) {
        (*truthCache)[slot] = hit;
        (*truthCache)[slot + 1] = start;
      }
    }
    if (hit <= 0.0) continue;
    meshTs[static_cast<std::size_t>(k)] = meshT;
    truthTs[static_cast<std::size_t>(k)] = hit;
  }
  std::vector<double> gaps;
  gaps.reserve(static_cast<std::size_t>(directions));
  double sum = 0.0;
  const auto truthPoint = [&](int k, glm::dvec2& q) {
    const int wrapped = (k + directions) % directions;
    const double t = truthTs[static_cast<std::size_t>(wrapped)];
    if (t <= 0.0) return false;
    q = centre + t * direction(wrapped);
    return true;
  };
  for (int k = 0; k < directions; ++k) {
    glm::dvec2 here, before, after;
    if (!truthPoint(k, here)) continue;
    const bool hasBefore = truthPoint(k - 1, before), hasAfter = truthPoint(k + 1, after);
    // The true outline's tangent from its neighbours (one-sided where one is missing).
    const glm::dvec2 tangent = (hasAfter ? after : here) - (hasBefore ? before : here);
    double across = 1.0;
    if (glm::length(tangent) > 0.0) {
      const glm::dvec2 normal = glm::normalize(glm::dvec2(-tangent.y, tangent.x));
      across = std::abs(glm::dot(normal, direction(k)));
    }
    const double gap =
        (truthTs[static_cast<std::size_t>(k)] - meshTs[static_cast<std::size_t>(k)]) * across;
    gaps.push_back(std::abs(gap));
    sum += gap;
  }
  if (gaps.empty()) return out;
  out.directions = static_cast<int>(gaps.size());
  out.meanPx = sum / static_cast<double>(gaps.size());
  std::sort(gaps.begin(), gaps.end());
  out.maxPx = gaps.back();
  out.p99Px = gaps[static_cast<std::size_t>(0.99 * static_cast<double>(gaps.size() - 1))];
  return out;
}

}  // namespace facet::study
