// SPDX-License-Identifier: MIT
#include "measure.hpp"

#include <algorithm>
#include <cstdio>

#include "auto/tessellation_ladder.hpp"

namespace facet::study {

namespace {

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

std::pair<double, double> Study::timePair(const Case& c, const Shape& shapeA, ShadingMethod methodA,
                                          const Shape& shapeB, ShadingMethod methodB, int rounds) {
  const Scene a = buildScene(c, shapeA, mesh(shapeA));
  const Scene b = buildScene(c, shapeB, mesh(shapeB));
  RenderSettings settingsA;
  settingsA.width = settingsA.height = c.size;
  settingsA.method = methodA;
  RenderSettings settingsB = settingsA;
  settingsB.method = methodB;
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
                     ShadingMethod method, bool timed, Image* keep) {
  const Scene scene = buildScene(c, shape, mesh(shape));
  Point point;
  point.set = set;
  point.c = c;
  point.method = method;
  point.shape = shape;
  RenderSettings settings;
  settings.width = settings.height = c.size;
  settings.method = method;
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
  point.features = features(c, scene);
  point.peakActual = peakBlue(image);
  for (std::size_t p = 0; p < t.color.size(); ++p) {
    if (t.objectId[p] == 0) point.peakTruth = std::max(point.peakTruth, t.color[p].b * 255.0);
  }
  if (keep) *keep = image;
  return point;
}

}  // namespace facet::study
