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
#include "outline_measure.hpp"
#include "scenes.hpp"

namespace facet::study {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start);
double median(std::vector<double> v);

// How a configuration is drawn beyond its method and tessellation.
struct Variant {
  int samples = 1;                              // RenderSettings::samples: 1 or 4
  GouraudClamp clamp = GouraudClamp::Fragment;  // Scene::gouraudClamp
  int edgeSupersampling = 0;  // > 0: also measure the outline pixels against a ray cast of
                              // this many x this many rays a pixel (Point::edge*)
};

// The error over the pixels that the true outline crosses, against a supersampled ray cast: the
// figure multisampling improves (the interior figures are against one ray a pixel centre, where
// the device shades either way).
struct EdgeError {
  long pixels = 0;  // pixels whose true coverage is strictly between 0 and 1
  double mean = -1.0, p99 = -1.0, max = -1.0;  // largest channel difference, 1/255
};

struct Point {
  std::string set;  // train | size | heldout | heldout-auto | map | peer | samples | clamp
  Case c;
  ShadingMethod method = ShadingMethod::Phong;
  Shape shape;
  Variant variant;
  std::uint64_t triangles = 0;
  double ms = 0.0;           // median wall ms of renderOnly (record + submit + wait), after warm-up
  double gpuMs = 0.0;        // median submit-to-fence
  double pipelineMs = 0.0;   // pipeline creation paid by the first frame of this point
  oracle::ErrorStats error;  // interior, silhouette, and every covered pixel (coveredP99)
  // The geometric outline: how far the mesh's projected outline lies inside the true one, in
  // pixels (outline_measure.hpp), and what auto's estimate predicts (AutoFeatures::outlinePx).
  OutlineMeasure outline;
  EdgeError edge;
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
  std::map<std::string, OutlineMeasure> outlines;
  std::map<std::string, std::vector<double>> truthOutlines;  // per placement (measureOutline)
  struct EdgeTruth {
    std::vector<glm::dvec3> color;  // the mean of the sub-pixel rays' colours (background where
                                    // a ray misses), linear
    std::vector<float> coverage;    // the share of the sub-pixel rays that hit an object
  };
  std::map<std::string, EdgeTruth> edgeTruths;
  double rayCastMs = 0.0, outlineMs = 0.0;

  std::shared_ptr<const Mesh> mesh(const Shape& shape);
  static std::string caseKey(const Case& c);
  // The model's features of one tessellation in one case (the same for every method).
  const AutoFeatures& features(const Case& c, const Scene& scene);
  const oracle::RayCastImage& truth(const Case& c, const Scene& scene);
  // The measured outline of the object of a case at its tessellation: it depends on where the
  // object is on screen, not on the light or the material, so it is cached by geometry.
  const OutlineMeasure& outline(const Case& c, const Scene& scene);
  const EdgeTruth& edgeTruth(const Case& c, const Scene& scene, int supersampling);
  // The median ms per frame of two configurations of one case timed in alternation (`rounds`
  // rounds of `frames` frames each, after a warm-up of both), so that both see the same load on
  // the machine: the held-out comparison of auto against the cheapest swept configuration.
  std::pair<double, double> timePair(const Case& c, const Shape& shapeA, ShadingMethod methodA,
                                     const Shape& shapeB, ShadingMethod methodB, int rounds);
  // The same for any two scenes and settings (the mesh cases).
  std::pair<double, double> timeScenes(const Scene& a, const RenderSettings& settingsA,
                                       const Scene& b, const RenderSettings& settingsB, int rounds);
  // Renders, times (when `timed`) and measures one configuration; `keep` receives the image.
  Point measure(const std::string& set, const Case& c, const Shape& shape, ShadingMethod method,
                bool timed, Image* keep = nullptr, const Variant& variant = {});
};

}  // namespace facet::study
