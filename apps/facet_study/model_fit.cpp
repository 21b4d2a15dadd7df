// SPDX-License-Identifier: MIT
#include "model_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <glm/glm.hpp>

#include "auto/auto_candidates.hpp"
#include "auto/tessellation_ladder.hpp"

namespace facet::study {

namespace {

constexpr double kBinsPerDecade = 16.0;

AutoModel::ErrorTable fitTable(const std::vector<std::pair<double, double>>& zError,
                               double quantile) {
  AutoModel::ErrorTable table;
  if (zError.empty()) return table;
  double lowZ = 1e300, highZ = 0.0;
  for (const auto& [z, e] : zError) {
    lowZ = std::min(lowZ, z);
    highZ = std::max(highZ, z);
  }
  const double low = std::floor(std::log10(lowZ) * kBinsPerDecade) / kBinsPerDecade;
  const int bins =
      std::max(1, static_cast<int>(std::ceil((std::log10(highZ) - low) * kBinsPerDecade)) + 1);
  std::vector<std::vector<double>> inBin(static_cast<std::size_t>(bins));
  double highest = 0.0;
  for (const auto& [z, e] : zError) {
    const int bin = std::clamp(
        static_cast<int>(std::ceil((std::log10(z) - low) * kBinsPerDecade - 1e-9)), 0, bins - 1);
    inBin[static_cast<std::size_t>(bin)].push_back(e);
    highest = std::max(highest, e);
  }
  std::vector<double> value(inBin.size(), -1.0);
  for (std::size_t b = 0; b < inBin.size(); ++b) {
    auto& v = inBin[b];
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    value[b] = v[static_cast<std::size_t>(
        std::max(std::ceil(quantile * static_cast<double>(v.size())) - 1.0, 0.0))];
  }
  for (std::size_t b = inBin.size(); b-- > 0;) {
    if (value[b] < 0.0) value[b] = b + 1 < inBin.size() ? value[b + 1] : highest;
  }
  double running = 0.0;
  for (std::size_t b = 0; b < inBin.size(); ++b) {
    running = std::max(running, value[b]);
    table.zUpper.push_back(std::pow(10.0, low + static_cast<double>(b) / kBinsPerDecade));
    table.error.push_back(running);
  }
  table.zUpper.back() = 1e300;  // beyond the data: the largest error seen
  return table;
}

}  // namespace

AutoModel fitModel(const std::vector<Point>& points, double quantile) {
  AutoModel model;
  char source[160];
  std::snprintf(source, sizeof source, "facet_study fit of %zu points, bin quantile %.2f",
                points.size(), quantile);
  model.source = source;
  for (ShadingMethod method : kMethods) {
    auto& fitted = model.methods[static_cast<std::size_t>(method)];
    std::map<std::string, std::vector<std::pair<double, double>>> byKind;
    for (const Point& p : points) {
      if (p.method != method) continue;
      const double z = model.errorIndex(method, p.features);
      byKind[toString(p.features.kind)].emplace_back(z, p.error.p99);
      byKind["any"].emplace_back(z, p.error.p99);
    }
    for (auto& [kind, data] : byKind) fitted.tables[kind] = fitTable(data, quantile);

    // Cost.
    std::vector<std::array<double, 3>> rows;
    std::vector<double> ms;
    for (const Point& p : points) {
      if (p.method != method || p.ms <= 0.0) continue;
      // Weighted by 1 / ms: least squares of the relative error, so that cheap configurations
      // (where the choice between methods is made) count as much as expensive ones.
      const double w = 1.0 / p.ms;
      rows.push_back({w, w * static_cast<double>(p.triangles), w * p.features.coveredPixels});
      ms.push_back(1.0);
    }
    std::array<bool, 3> use{true, true, true};
    std::array<double, 3> beta{};
    for (int attempt = 0; attempt < 3; ++attempt) {
      // Normal equations on the used columns (scaled for conditioning).
      std::array<double, 3> scaleOf{1.0, 1e-5, 1e-5};
      glm::dmat3 a(0.0);
      glm::dvec3 b(0.0);
      for (std::size_t i = 0; i < rows.size(); ++i) {
        for (int r = 0; r < 3; ++r) {
          if (!use[static_cast<std::size_t>(r)]) continue;
          const double xr =
              rows[i][static_cast<std::size_t>(r)] * scaleOf[static_cast<std::size_t>(r)];
          b[r] += xr * ms[i];
          for (int s = 0; s < 3; ++s) {
            if (!use[static_cast<std::size_t>(s)]) continue;
            a[s][r] +=
                xr * rows[i][static_cast<std::size_t>(s)] * scaleOf[static_cast<std::size_t>(s)];
          }
        }
      }
      for (int r = 0; r < 3; ++r) {
        if (!use[static_cast<std::size_t>(r)]) a[r][r] = 1.0;
      }
      const glm::dvec3 x = glm::inverse(a) * b;
      bool negative = false;
      for (std::size_t r = 0; r < 3; ++r) {
        beta[r] = use[r] ? x[static_cast<int>(r)] * scaleOf[r] : 0.0;
        if (use[r] && beta[r] < 0.0) {
          use[r] = false;
          negative = true;
        }
      }
      if (!negative) break;
    }
    fitted.cost.base = std::max(beta[0], 0.0);
    fitted.cost.perTriangle = std::max(beta[1], 0.0);
    fitted.cost.perPixel = std::max(beta[2], 0.0);
  }
  return model;
}

Calibration calibrate(Study& study, const std::vector<Point>& train,
                      const std::vector<Point>& fitPoints, bool quick,
                      Clock::time_point studyStart) {
  struct TrainCase {
    Case c;
    std::vector<AutoCandidate> candidates;
    std::vector<double> feasible;        // the tolerances some swept configuration meets
    std::vector<const Point*> cheapest;  // for each, the cheapest swept configuration meeting it
  };
  std::vector<TrainCase> trainCases;
  {
    std::map<std::string, TrainCase> byKey;
    for (const Point& p : train) {
      const std::string key =
          p.c.scene + "|" + toString(p.c.light) + "|" + std::to_string(p.c.shininess);
      TrainCase& t = byKey[key];
      if (t.candidates.empty()) {
        t.c = p.c;
        const Scene scene =
            buildScene(p.c, baseShape(p.c.scene), study.mesh(studyLadder(p.c.scene, quick)[0]));
        t.candidates = autoCandidates(scene, 0, p.c.size, p.c.size);
        for (auto& candidate : t.candidates) candidate.mesh.reset();  // rebuilt when measured
      }
      for (double e : kTolerances) {
        if (p.error.p99 > e) continue;
        const auto at = std::find(t.feasible.begin(), t.feasible.end(), e);
        if (at == t.feasible.end()) {
          t.feasible.push_back(e);
          t.cheapest.push_back(&p);
        } else {
          const Point*& best = t.cheapest[static_cast<std::size_t>(at - t.feasible.begin())];
          if (p.ms < best->ms) best = &p;
        }
      }
    }
    for (auto& [key, t] : byKey) trainCases.push_back(std::move(t));
  }
  std::map<std::string, double> calibrationP99;
  int calibrationRenders = 0;
  // Share of training cases whose choice is measured within E, and the mean predicted cost of the
  // choices over that of the cheapest swept configuration measured within E.
  struct InSample {
    double withinE = 0.0, costRatio = 0.0;
  };
  const auto inSample = [&](const AutoModel& m) {
    int n = 0, ok = 0;
    double costRatio = 0.0;
    for (std::size_t k = 0; k < trainCases.size(); ++k) {
      const TrainCase& t = trainCases[k];
      for (std::size_t f = 0; f < t.feasible.size(); ++f) {
        const double e = t.feasible[f];
        // The calibration is of the interior p99 alone: the outline is not modelled by the fit.
        const AutoChoice choice = chooseAmong(0, t.candidates, {e, kOutlineIgnored}, m);
        const std::string key = std::to_string(k) + "|" + toString(choice.method) + "|" +
                                tessellationText(choice.shape);
        auto found = calibrationP99.find(key);
        if (found == calibrationP99.end()) {
          ++calibrationRenders;
          found = calibrationP99
                      .emplace(key,
                               study.measure("calibration", t.c, choice.shape, choice.method, false)
                                   .error.p99)
                      .first;
        }
        ++n;
        ok += found->second <= e;
        costRatio +=
            choice.predictedMs / m.predictMs(t.cheapest[f]->method, t.cheapest[f]->features);
      }
    }
    return n ? InSample{static_cast<double>(ok) / n, costRatio / n} : InSample{};
  };
  // The bin quantile q and the margin in z: of the pairs whose choices keep E in at least 97% of
  // the training cases, the one with the least predicted cost (else the most accurate pair).
  Calibration out;
  AutoModel& model = out.model;
  double quantileUsed = 0.0, marginUsed = 1.0, inSampleRate = 0.0, inSampleCost = 0.0;
  bool found97 = false;
  for (bool between : {true, false}) {
    for (double q : {0.5, 0.7, 0.8, 0.9, 1.0}) {
      AutoModel trial = fitModel(fitPoints, q);
      trial.betweenRungs = between;
      for (double margin : {1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 3.0, 4.0}) {
        trial.zMargin = margin;
        const InSample r = inSample(trial);
        std::fprintf(stderr,
                     "facet_study: %s, bin quantile %.2f, z margin %.2f: %.1f%% of training "
                     "cases within E, predicted cost %.2f x the cheapest\n",
                     between ? "between rungs" : "rungs only", q, margin, 100.0 * r.withinE,
                     r.costRatio);
        const bool good = r.withinE >= 0.97;
        if ((good && (!found97 || r.costRatio < inSampleCost)) ||
            (!good && !found97 && r.withinE > inSampleRate)) {
          model = trial;
          quantileUsed = q;
          marginUsed = margin;
          inSampleRate = r.withinE;
          inSampleCost = r.costRatio;
          found97 |= good;
        }
        if (good) break;  // a wider margin only costs more
      }
    }
  }
  {
    char source[200];
    std::snprintf(source, sizeof source,
                  "facet_study fit of %zu points, bin quantile %.2f, z margin %.2f, %s",
                  fitPoints.size(), quantileUsed, marginUsed,
                  model.betweenRungs ? "between rungs" : "rungs only");
    model.source = source;
  }
  std::fprintf(
      stderr,
      "facet_study: chosen %s, bin quantile %.2f, z margin %.2f (%.1f%% within E in training); "
      "calibration rendered %d choices (%.0f s)\n",
      model.betweenRungs ? "between rungs" : "rungs only", quantileUsed, marginUsed,
      100.0 * inSampleRate, calibrationRenders, msSince(studyStart) / 1000.0);
  out.quantile = quantileUsed;
  out.margin = marginUsed;
  out.withinE = inSampleRate;
  out.costRatio = inSampleCost;
  out.renders = calibrationRenders;
  return out;
}

}  // namespace facet::study
