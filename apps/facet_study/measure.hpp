// SPDX-License-Identifier: MIT
// One point of the study: a case rendered on the device with one method and tessellation, timed
// (median ms per frame after warm-up, pipeline creation apart) and measured against the oracle's
// ray cast of the true surface.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "auto/auto_features.hpp"
#include "facet/image.hpp"
#include "facet/renderer.hpp"
#include "facet/scene.hpp"
#include "facet_oracle/error_metrics.hpp"
#include "facet_oracle/ray_caster.hpp"
#include "scenes.hpp"

namespace facet::study {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start);
double median(std::vector<double> v);

struct Point {
  std::string set;  // train | size | heldout | map | peer
  Case c;
  ShadingMethod method = ShadingMethod::Phong;
  Shape shape;
  std::uint64_t triangles = 0;
  double ms = 0.0;          // median wall ms of renderOnly (record + submit + wait), after warm-up
  double gpuMs = 0.0;       // median submit-to-fence
  double pipelineMs = 0.0;  // pipeline creation paid by the first frame of this point
  oracle::ErrorStats error;
  AutoFeatures features;
  double z = 0.0;
  double peakTruth = 0.0, peakActual = 0.0;  // brightest blue over the object (highlight)
};

// The renderer and the caches of one run: meshes per tessellation, ray casts per case, features
// per case and tessellation.
struct Study {
  Renderer renderer;
  int frames = 7;
  std::map<std::string, oracle::RayCastImage> truths;
  std::map<std::string, std::shared_ptr<const Mesh>> meshes;
  std::map<std::string, AutoFeatures> featureCache;
  double rayCastMs = 0.0;

  std::shared_ptr<const Mesh> mesh(const Shape& shape);
  static std::string caseKey(const Case& c);
  // The model's features of one tessellation in one case (the same for every method).
  const AutoFeatures& features(const Case& c, const Scene& scene);
  const oracle::RayCastImage& truth(const Case& c, const Scene& scene);
  // The median ms per frame of two configurations of one case timed in alternation (`rounds`
  // rounds of `frames` frames each, after a warm-up of both), so that both see the same load on
  // the machine: the held-out comparison of auto against the cheapest swept configuration.
  std::pair<double, double> timePair(const Case& c, const Shape& shapeA, ShadingMethod methodA,
                                     const Shape& shapeB, ShadingMethod methodB, int rounds);
  // Renders, times (when `timed`) and measures one configuration; `keep` receives the image.
  Point measure(const std::string& set, const Case& c, const Shape& shape, ShadingMethod method,
                bool timed, Image* keep = nullptr);
};

}  // namespace facet::study
