// SPDX-License-Identifier: MIT
#include "heldout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <tuple>

#include "auto/auto_candidates.hpp"
#include "auto/tessellation_ladder.hpp"
#include "model_fit.hpp"

namespace facet::study {

HeldOut heldOutProof(Study& study, const AutoModel& model, bool quick, std::uint32_t seed,
                     const std::filesystem::path& out, Clock::time_point studyStart) {
  std::vector<Point> heldout;
  std::vector<Case> heldoutCases;
  std::vector<std::vector<std::size_t>> heldoutGrid;  // per case, its points in `heldout`
  {
    std::mt19937 random(seed);
    const auto uniform = [&](double low, double high) {
      return low + (high - low) * (static_cast<double>(random()) / 4294967296.0);
    };
    for (const std::string scene : kScenes) {
      for (int v = 0; v < (quick ? 2 : 4); ++v) {
        for (int draw = 0; draw < (quick ? 1 : 2); ++draw) {
          Case c;
          c.scene = scene;
          c.light = kPlacements[v];
          c.lightDirection = glm::dvec3(uniform(-0.8, 0.8), uniform(0.2, 1.0), uniform(0.3, 1.0));
          c.lightDistance = c.light == LightPlacement::PointFar    ? uniform(10.0, 30.0)
                            : c.light == LightPlacement::Spot      ? uniform(2.5, 4.5)
                            : c.light == LightPlacement::PointNear ? uniform(2.0, 4.5)
                                                                   : 0.0;
          c.shininess = std::round(std::exp(uniform(std::log(3.0), std::log(400.0))));
          c.size = (quick ? 64 : 160) + (quick ? 16 : 32) * static_cast<int>(uniform(0.0, 6.999));
          c.offset = glm::dvec3(uniform(-0.35, 0.35), uniform(-0.35, 0.35), uniform(-1.0, 0.4));
          c.scale = uniform(0.6, 1.1);
          heldoutCases.push_back(c);
          heldoutGrid.emplace_back();
          for (const Shape& shape : studyLadder(scene, quick)) {
            for (ShadingMethod method : kMethods) {
              heldoutGrid.back().push_back(heldout.size());
              heldout.push_back(study.measure("heldout", c, shape, method, true));
            }
          }
        }
      }
    }
  }
  std::fprintf(stderr, "facet_study: held-out scenes swept (%.0f s)\n",
               msSince(studyStart) / 1000.0);

  // Auto against the grid: per held-out scene, tolerance E and outline tolerance. A choice
  // between the swept rungs is rendered and timed here (set "heldout-auto"); one on a rung is
  // that rung's point.
  HeldOut result;
  result.interior.outlineTolerance = kOutlineIgnored;
  result.outline.outlineTolerance = kDefaultOutlineTolerancePx;
  std::vector<Point> heldoutAuto;
  std::ofstream autoCsv(out / "auto.csv");
  autoCsv << "scene,light,shininess,size,tolerance,auto_method,auto_tessellation,auto_predicted,"
             "auto_p99,auto_ms,cheapest_method,cheapest_tessellation,cheapest_p99,cheapest_ms,"
             "within_tolerance,time_ratio,light_distance,offset_x,offset_y,offset_z,scale,"
             "auto_on_grid,seed,auto_sweep_ms,cheapest_sweep_ms,outline_tolerance,"
             "auto_outline_predicted_px,auto_outline_max_px,cheapest_outline_max_px,"
             "within_outline\n";
  for (std::size_t k = 0; k < heldoutCases.size(); ++k) {
    const Case& c = heldoutCases[k];
    const Scene scene =
        buildScene(c, baseShape(c.scene), study.mesh(studyLadder(c.scene, quick)[0]));
    std::map<std::string, Point> measuredOffGrid;
    for (AutoTally* tally : {&result.interior, &result.outline}) {
      const double outlineTolerance = tally->outlineTolerance;
      const auto meetsOutline = [&](const Point& p) {
        return std::isinf(outlineTolerance) || p.outline.maxPx <= outlineTolerance;
      };
      for (double e : kTolerances) {
        const AutoChoice choice =
            chooseAutomatically(scene, c.size, c.size, {e, outlineTolerance}, model)[0];
        const std::string chosenText = tessellationText(choice.shape);
        const Point* picked = nullptr;
        const Point* cheapest = nullptr;
        for (std::size_t index : heldoutGrid[k]) {
          const Point& p = heldout[index];
          if (p.method == choice.method && tessellationText(p.shape) == chosenText) picked = &p;
          if (p.error.p99 <= e && meetsOutline(p) && (!cheapest || p.ms < cheapest->ms))
            cheapest = &p;
        }
        const bool onGrid = picked != nullptr;
        if (!picked) {
          const std::string key = std::string(toString(choice.method)) + "|" + chosenText;
          auto found = measuredOffGrid.find(key);
          if (found == measuredOffGrid.end()) {
            found = measuredOffGrid
                        .emplace(key, study.measure("heldout-auto", c, choice.shape, choice.method,
                                                    true))
                        .first;
            heldoutAuto.push_back(found->second);
          }
          picked = &found->second;
          ++tally->offGrid;
        }
        // The time ratio: the sweep picked the cheapest configuration that meets the figures;
        // auto's choice and that one are then timed again in alternation (the same one: ratio 1
        // by definition).
        double autoMs = picked->ms, cheapestMs = cheapest ? cheapest->ms : 0.0;
        if (cheapest) {
          const bool same =
              picked->method == cheapest->method && chosenText == tessellationText(cheapest->shape);
          if (same) {
            cheapestMs = autoMs;
          } else {
            std::tie(autoMs, cheapestMs) = study.timePair(c, choice.shape, choice.method,
                                                          cheapest->shape, cheapest->method, 4);
          }
        }
        const bool okE = picked->error.p99 <= e;
        const bool okOutline = meetsOutline(*picked);
        if (!cheapest) {
          ++tally->infeasible;
        } else {
          ++tally->cases;
          const double ratio = autoMs / cheapestMs;
          tally->withinE += okE;
          tally->withinOutline += okOutline;
          tally->withinBoth += okE && okOutline;
          tally->withinTime += ratio <= 1.15;
          tally->ratios.push_back(ratio);
          tally->autoTotal += autoMs;
          tally->cheapestTotal += cheapestMs;
        }
        char row[1024];
        std::snprintf(
            row, sizeof row,
            "%s,%s,%g,%d,%g,%s,%s,%.2f,%.2f,%.4f,%s,%s,%.2f,%.4f,%d,%.3f,%.3f,%.3f,%.3f,%.3f,"
            "%.3f,%d,%u,%.4f,%.4f,%s,%.4f,%.4f,%.4f,%d\n",
            c.scene.c_str(), toString(c.light), c.shininess, c.size, e, toString(choice.method),
            chosenText.c_str(), choice.predictedError, picked->error.p99, autoMs,
            cheapest ? toString(cheapest->method) : "",
            cheapest ? tessellationText(cheapest->shape).c_str() : "",
            cheapest ? cheapest->error.p99 : 0.0, cheapestMs, cheapest ? int(okE) : -1,
            cheapest ? autoMs / cheapestMs : 0.0, c.lightDistance, c.offset.x, c.offset.y,
            c.offset.z, c.scale, onGrid ? 1 : 0, seed, picked->ms, cheapest ? cheapest->ms : 0.0,
            std::isinf(outlineTolerance) ? "ignored" : "0.5", choice.predictedOutlinePx,
            picked->outline.maxPx, cheapest ? cheapest->outline.maxPx : 0.0,
            cheapest ? int(okOutline) : -1);
        autoCsv << row;
      }
    }
  }
  result.grid = std::move(heldout);
  result.offGridAuto = std::move(heldoutAuto);
  result.scenes = heldoutCases.size();
  std::sort(result.interior.ratios.begin(), result.interior.ratios.end());
  std::sort(result.outline.ratios.begin(), result.outline.ratios.end());
  return result;
}

}  // namespace facet::study
