// SPDX-License-Identifier: MIT
#include "outline_cases.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "auto/tessellation_ladder.hpp"
#include "facet/auto_method.hpp"
#include "facet/renderer.hpp"
#include "facet/scene_loader.hpp"
#include "facet_oracle/error_metrics.hpp"
#include "facet_oracle/ray_caster.hpp"
#include "measure.hpp"
#include "outline_measure.hpp"

namespace facet::study {

int runOutlineCases(const std::filesystem::path& scenePath, int size,
                    const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  const Scene original = loadSceneFile(scenePath);
  Renderer renderer;
  const oracle::RayCastImage truth = oracle::rayCast(original, size, size);
  std::ofstream csv(out / ("outline_cases-" + scenePath.stem().string() + ".csv"));
  const char* header =
      "scene,size,tolerance,outline_tolerance,object,method,tessellation,triangles,"
      "predicted_p99,predicted_outline_px,measured_p99,measured_outline_max_px,"
      "measured_outline_p99_px,measured_outline_mean_px,choose_ms";
  csv << header << '\n';
  std::puts(header);
  for (double e : {2.0, 4.0, 8.0, 16.0}) {
    for (double outline : {kOutlineIgnored, kDefaultOutlineTolerancePx}) {
      Scene scene = original;
      const auto start = Clock::now();
      const auto choices = chooseAutomatically(scene, size, size, {e, outline});
      const double chooseMs = msSince(start);
      applyChoices(scene, choices);
      RenderSettings settings;
      settings.width = settings.height = size;
      const Image image = renderer.render(scene, settings);
      for (const AutoChoice& choice : choices) {
        const oracle::ErrorStats error =
            oracle::measureError(image, truth, scene.background, static_cast<int>(choice.object));
        const OutlineMeasure measured = measureOutline(scene, choice.object, size, size);
        char row[512];
        std::snprintf(
            row, sizeof row, "%s,%d,%g,%s,%s,%s,%s,%llu,%.2f,%.3f,%.2f,%.3f,%.3f,%.3f,%.0f",
            scenePath.filename().string().c_str(), size, e,
            std::isinf(outline) ? "ignored" : std::to_string(outline).substr(0, 3).c_str(),
            scene.objects[choice.object].name.c_str(), toString(choice.method),
            tessellationText(choice.shape).c_str(),
            static_cast<unsigned long long>(choice.triangles), choice.predictedError,
            choice.predictedOutlinePx, error.p99, measured.maxPx, measured.p99Px, measured.meanPx,
            chooseMs);
        csv << row << '\n';
        std::puts(row);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

}  // namespace facet::study
