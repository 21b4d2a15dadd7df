// SPDX-License-Identifier: MIT
#include "measure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "auto/tessellation_ladder.hpp"

namespace facet::study {

namespace {

// The p99 of a list of per-pixel errors (the 99th percentile, nearest rank), -1 when empty.
double percentile99(std::vector<double>& v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(v.size())) - 1.0)];
}

double eightBit(double linear) {
  return std::round(std::clamp(linear, 0.0, 1.0) * 255.0);
}

double peakBlue(const Image& image) {
  double peak = 0.0;
  for (std::size_t p = 0; p < image.bytes.size(); p += 4) {
    if (image.bytes[p + 3] != 0) peak = std::max(peak, double(image.bytes[p + 2]));
  }
  return peak;
}

}  // namespace

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::shared_ptr<const Mesh> Study::mesh(const Shape& shape) {
  const std::string key = std::string(toString(shape.kind)) + " " + tessellationText(shape);
  auto& slot = meshes[key];
  if (!slot) slot = buildMesh(shape);
  return slot;
}

std::string Study::caseKey(const Case& c) {
  char key[256];
  std::snprintf(key, sizeof key, "%s|%s|%g|%g,%g,%g|%g|%d|%g,%g,%g|%g|%g|%d", c.scene.c_str(),
                toString(c.light), c.lightDistance, c.lightDirection.x, c.lightDirection.y,
                c.lightDirection.z, c.shininess, c.size, c.offset.x, c.offset.y, c.offset.z,
                c.scale, c.cameraDistance, c.lectureLight ? 1 : 0);
  return key;
}

const AutoFeatures& Study::features(const Case& c, const Scene& scene) {
  const std::string key = caseKey(c) + "|" + tessellationText(scene.objects[0].shape);
  auto found = featureCache.find(key);
  if (found != featureCache.end()) return found->second;
  return featureCache[key] =
             measureFeatures(scene, scene.objects[0], *scene.objects[0].mesh, c.size, c.size);
}

const oracle::RayCastImage& Study::truth(const Case& c, const Scene& scene) {
  const std::string key = caseKey(c);
  auto found = truths.find(key);
  if (found != truths.end()) return found->second;
  const auto start = Clock::now();
  auto& image = truths[key] = oracle::rayCast(scene, c.size, c.size);
  rayCastMs += msSince(start);
  return image;
}

const OutlineMeasure& Study::outline(const Case& c, const Scene& scene) {
  char geometry[256];
  std::snprintf(geometry, sizeof geometry, "%s|%d|%g,%g,%g|%g|%g", c.scene.c_str(), c.size,
                c.offset.x, c.offset.y, c.offset.z, c.scale, c.cameraDistance);
  const std::string key = std::string(geometry) + "|" + tessellationText(scene.objects[0].shape);
  auto found = outlines.find(key);
  if (found != outlines.end()) return found->second;
  const auto start = Clock::now();
  // The teapot's truth is Newton on its patches: a quarter of the directions keeps the cost of a
  // measurement near the sphere's (the gap varies slowly along the outline).
  const int directions = c.scene == "teapot" ? 512 : 2048;
  const OutlineMeasure& measured = outlines[key] =
      measureOutline(scene, 0, c.size, c.size, directions, &truthOutlines[geometry]);
  outlineMs += msSince(start);
  return measured;
}

const Study::EdgeTruth& Study::edgeTruth(const Case& c, const Scene& scene, int supersampling) {
  const std::string key = caseKey(c) + "|x" + std::to_string(supersampling);
  auto found = edgeTruths.find(key);
  if (found != edgeTruths.end()) return found->second;
  const auto start = Clock::now();
  const int k = supersampling;
  EdgeTruth truth;
  {
    // Each pixel's k x k sub-pixel ray centres are those of the pixels of a k-times larger image.
    const oracle::RayCastImage fine = oracle::rayCast(scene, c.size * k, c.size * k);
    const std::size_t pixels = static_cast<std::size_t>(c.size) * static_cast<std::size_t>(c.size);
    truth.color.assign(pixels, glm::dvec3(0.0));
    truth.coverage.assign(pixels, 0.0f);
    for (int y = 0; y < fine.height; ++y) {
      for (int x = 0; x < fine.width; ++x) {
        const std::size_t from = fine.index(x, y);
        const std::size_t to = static_cast<std::size_t>(y / k) * static_cast<std::size_t>(c.size) +
                               static_cast<std::size_t>(x / k);
        truth.color[to] += glm::dvec3(fine.color[from]);
        if (fine.objectId[from] >= 0) truth.coverage[to] += 1.0f;
      }
    }
    for (std::size_t p = 0; p < pixels; ++p) {
      truth.color[p] /= double(k * k);
      truth.coverage[p] /= float(k * k);
    }
  }
  rayCastMs += msSince(start);
  return edgeTruths[key] = std::move(truth);
}

std::pair<double, double> Study::timePair(const Case& c, const Shape& shapeA, ShadingMethod methodA,
                                          const Shape& shapeB, ShadingMethod methodB, int rounds) {
  RenderSettings settingsA;
  settingsA.width = settingsA.height = c.size;
  settingsA.method = methodA;
  RenderSettings settingsB = settingsA;
  settingsB.method = methodB;
  return timeScenes(buildScene(c, shapeA, mesh(shapeA)), settingsA,
                    buildScene(c, shapeB, mesh(shapeB)), settingsB, rounds);
}

std::pair<double, double> Study::timeScenes(const Scene& a, const RenderSettings& settingsA,
                                            const Scene& b, const RenderSettings& settingsB,
                                            int rounds) {
  renderer.renderOnly(a, settingsA);
  renderer.renderOnly(b, settingsB);
  std::vector<double> timesA, timesB;
  for (int round = 0; round < rounds; ++round) {
    for (int f = 0; f < frames; ++f) {
      const auto start = Clock::now();
      renderer.renderOnly(a, settingsA);
      timesA.push_back(msSince(start));
    }
    for (int f = 0; f < frames; ++f) {
      const auto start = Clock::now();
      renderer.renderOnly(b, settingsB);
      timesB.push_back(msSince(start));
    }
  }
  return {median(timesA), median(timesB)};
}

Point Study::measure(const std::string& set, const Case& c, const Shape& shape,
                     ShadingMethod method, bool timed, Image* keep, const Variant& variant) {
  Scene scene = buildScene(c, shape, mesh(shape));
  scene.gouraudClamp = variant.clamp;
  Point point;
  point.set = set;
  point.c = c;
  point.method = method;
  point.shape = shape;
  point.variant = variant;
  RenderSettings settings;
  settings.width = settings.height = c.size;
  settings.method = method;
  settings.samples = variant.samples;
  const Image image = renderer.render(scene, settings);
  point.pipelineMs = renderer.lastFrameStats().pipelineCreationMs;
  point.triangles = renderer.lastFrameStats().triangles;
  if (timed) {
    renderer.renderOnly(scene, settings);  // warm-up (the render above was the first)
    std::vector<double> wall, gpu;
    for (int f = 0; f < frames; ++f) {
      const auto start = Clock::now();
      const FrameStats stats = renderer.renderOnly(scene, settings);
      wall.push_back(msSince(start));
      gpu.push_back(stats.gpuMs);
    }
    point.ms = median(wall);
    point.gpuMs = median(gpu);
  }
  const oracle::RayCastImage& t = truth(c, scene);
  point.error = oracle::measureError(image, t, kBackground, 0);
  point.outline = outline(c, scene);
  if (variant.edgeSupersampling > 0) {
    const EdgeTruth& fine = edgeTruth(c, scene, variant.edgeSupersampling);
    std::vector<double> errors;
    double sum = 0.0;
    for (std::size_t p = 0; p < fine.coverage.size(); ++p) {
      if (fine.coverage[p] <= 0.0f || fine.coverage[p] >= 1.0f) continue;
      double worst = 0.0;
      for (int ch = 0; ch < 3; ++ch) {
        worst = std::max(worst, std::abs(double(image.bytes[4 * p + static_cast<std::size_t>(ch)]) -
                                         eightBit(fine.color[p][ch])));
      }
      errors.push_back(worst);
      sum += worst;
    }
    point.edge.pixels = static_cast<long>(errors.size());
    if (!errors.empty()) {
      point.edge.mean = sum / static_cast<double>(errors.size());
      point.edge.max = *std::max_element(errors.begin(), errors.end());
      point.edge.p99 = percentile99(errors);
    }
  }
  point.features = features(c, scene);
  point.peakActual = peakBlue(image);
  for (std::size_t p = 0; p < t.color.size(); ++p) {
    if (t.objectId[p] == 0) point.peakTruth = std::max(point.peakTruth, t.color[p].b * 255.0);
  }
  if (keep) *keep = image;
  return point;
}

}  // namespace facet::study
