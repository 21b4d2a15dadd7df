// SPDX-License-Identifier: MIT
// The automatic choice's candidates and its rule (auto_candidates.hpp): every tessellation of an
// object measured in the view, and the cheapest predicted within the tolerances.
#include "auto/auto_candidates.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <string>
#include <thread>

#include "auto/tessellation_ladder.hpp"
#include "facet/errors.hpp"

namespace facet {

namespace {

constexpr ShadingMethod kMethods[] = {ShadingMethod::Flat, ShadingMethod::Gouraud,
                                      ShadingMethod::Phong};
constexpr double kFinestEdgePx = 0.5;  // finer tessellations than this on screen are not tried

AutoCandidate measureCandidate(const Scene& scene, const Object& object, const Shape& shape,
                               std::shared_ptr<const Mesh> mesh, int width, int height) {
  AutoCandidate c{shape, std::move(mesh), {}, false};
  Object candidate = object;  // the estimate reads the tessellation from the shape
  candidate.shape = shape;
  candidate.mesh = c.mesh;
  c.features = measureFeatures(scene, candidate, *c.mesh, width, height);
  return c;
}

// Measures candidates [first, first + count) of `shapes` at once, one thread per core; the
// results are the same as one after the other (each measurement reads only const data).
std::vector<AutoCandidate> measureBatch(const Scene& scene, const Object& object,
                                        const std::vector<Shape>& shapes, std::size_t first,
                                        std::size_t count, int width, int height) {
  std::vector<AutoCandidate> batch(count);
  std::vector<std::exception_ptr> failures(count);
  std::atomic<std::size_t> next{0};
  const auto work = [&]() {
    for (std::size_t k = next++; k < count; k = next++) {
      try {
        const Shape& shape = shapes[first + k];
        batch[k] = measureCandidate(scene, object, shape, buildMesh(shape), width, height);
      } catch (...) {
        failures[k] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  for (std::size_t t = 1; t < count; ++t) helpers.emplace_back(work);
  work();
  for (std::thread& helper : helpers) helper.join();
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
  return batch;
}

std::size_t measuringThreads() {
  return std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 8);
}

bool isSwept(const std::vector<Shape>& ladder, const Shape& shape) {
  const std::string text = tessellationText(shape);
  return std::any_of(ladder.begin(), ladder.end(),
                     [&](const Shape& rung) { return tessellationText(rung) == text; });
}

void checkTolerances(const AutoTolerances& tolerances) {
  if (!(tolerances.interiorP99 > 0.0) || !std::isfinite(tolerances.interiorP99)) {
    throw InputError("<command line>", "--tolerance", std::to_string(tolerances.interiorP99),
                     "must be a positive number (in 1/255)");
  }
  if (!(tolerances.outlinePx > 0.0)) {  // kOutlineIgnored (infinity) is allowed
    throw InputError("<command line>", "--outline-tolerance", std::to_string(tolerances.outlinePx),
                     "must be a positive number (in pixels)");
  }
}

// Whether `a` is more accurate than `b` (the fallback where nothing meets both tolerances):
// within the outline tolerance first, then the lesser p99 (within it) or the lesser outline gap
// (outside it), then the lesser ms.
bool moreAccurate(const AutoChoice& a, const AutoChoice& b) {
  if (a.meetsOutline != b.meetsOutline) return a.meetsOutline;
  if (!a.meetsOutline && a.predictedOutlinePx != b.predictedOutlinePx)
    return a.predictedOutlinePx < b.predictedOutlinePx;
  if (a.predictedError != b.predictedError) return a.predictedError < b.predictedError;
  return a.predictedMs < b.predictedMs;
}

}  // namespace

std::vector<AutoCandidate> autoCandidates(const Scene& scene, std::size_t index, int width,
                                          int height) {
  const Object& object = scene.objects.at(index);
  std::vector<AutoCandidate> candidates;
  const std::vector<Shape> ladder = tessellationLadder(object.shape);
  if (ladder.empty()) {
    if (object.mesh) {
      candidates.push_back(
          measureCandidate(scene, object, object.shape, object.mesh, width, height));
      candidates.back().swept = true;
    }
    return candidates;
  }
  const std::vector<Shape> shapes = autoTessellationCandidates(object.shape);
  for (std::size_t first = 0; first < shapes.size();) {
    const std::size_t count = std::min(measuringThreads(), shapes.size() - first);
    for (AutoCandidate& c : measureBatch(scene, object, shapes, first, count, width, height)) {
      c.swept = isSwept(ladder, c.shape);
      candidates.push_back(std::move(c));
      // Finer than half a pixel per edge draws the same image at a higher cost.
      if (candidates.back().features.edgePx < kFinestEdgePx) return candidates;
    }
    first += count;
  }
  return candidates;
}

AutoChoice chooseAmong(std::size_t object, const std::vector<AutoCandidate>& candidates,
                       const AutoTolerances& tolerances, const AutoModel& model) {
  checkTolerances(tolerances);
  AutoChoice best, accurate;
  bool haveBest = false, haveAccurate = false;
  for (const AutoCandidate& candidate : candidates) {
    if (!model.betweenRungs && !candidate.swept) continue;
    for (ShadingMethod method : kMethods) {
      AutoChoice c;
      c.object = object;
      c.method = method;
      c.shape = candidate.shape;
      c.mesh = candidate.mesh;
      c.triangles = candidate.features.triangles;
      c.predictedError = model.predictError(method, candidate.features);
      c.predictedMs = model.predictMs(method, candidate.features);
      c.errorIndex = model.errorIndex(method, candidate.features);
      c.predictedOutlinePx = candidate.features.outlinePx;
      c.predictedOutlineP99Px = candidate.features.outlineP99Px;
      c.meetsOutline = c.predictedOutlinePx <= tolerances.outlinePx;
      if (c.predictedError <= tolerances.interiorP99 && c.meetsOutline &&
          (!haveBest || c.predictedMs < best.predictedMs)) {
        best = c;
        best.meetsTolerance = true;
        haveBest = true;
      }
      if (!haveAccurate || moreAccurate(c, accurate)) {
        accurate = c;
        haveAccurate = true;
      }
    }
  }
  return haveBest ? best : accurate;
}

AutoChoice chooseAmong(std::size_t object, const std::vector<AutoCandidate>& candidates,
                       double tolerance, const AutoModel& model) {
  return chooseAmong(object, candidates, AutoTolerances{tolerance, kDefaultOutlineTolerancePx},
                     model);
}

std::vector<AutoChoice> chooseAutomatically(const Scene& scene, int width, int height,
                                            const AutoTolerances& tolerances,
                                            const AutoModel& model) {
  checkTolerances(tolerances);
  std::vector<AutoChoice> choices;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    if (!object.mesh) continue;
    const std::vector<Shape> ladder = tessellationLadder(object.shape);
    if (ladder.empty()) {
      choices.push_back(chooseAmong(i, autoCandidates(scene, i, width, height), tolerances, model));
      continue;
    }
    // As autoCandidates, but coarse to fine only while a finer candidate can still be cheaper.
    // Measured a batch at a time (one candidate per core), then read in order; a batch may
    // measure a few candidates past the stop, which are dropped.
    std::vector<Shape> shapes;
    for (const Shape& shape : autoTessellationCandidates(object.shape)) {
      if (model.betweenRungs || isSwept(ladder, shape)) shapes.push_back(shape);
    }
    std::vector<AutoCandidate> candidates;
    double bestMs = 0.0;
    bool haveBest = false, stop = false;
    for (std::size_t first = 0; first < shapes.size() && !stop;) {
      const std::size_t count = std::min(measuringThreads(), shapes.size() - first);
      for (AutoCandidate& c : measureBatch(scene, object, shapes, first, count, width, height)) {
        c.swept = isSwept(ladder, c.shape);
        candidates.push_back(std::move(c));
        const AutoFeatures& f = candidates.back().features;
        double cheapest = 1e300;
        for (ShadingMethod method : kMethods) {
          const double ms = model.predictMs(method, f);
          cheapest = std::min(cheapest, ms);
          if (model.predictError(method, f) <= tolerances.interiorP99 &&
              f.outlinePx <= tolerances.outlinePx && (!haveBest || ms < bestMs)) {
            bestMs = ms;
            haveBest = true;
          }
        }
        stop = f.edgePx < kFinestEdgePx || (haveBest && cheapest > bestMs);
        if (stop) break;
      }
      first += count;
    }
    choices.push_back(chooseAmong(i, candidates, tolerances, model));
  }
  return choices;
}

}  // namespace facet
