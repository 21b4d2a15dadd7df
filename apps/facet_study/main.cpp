// facet_study: the speed / accuracy study (docs/STUDY.md). Sweeps scenes x methods x tessellation
// x image size x shininess x light placement, and for each configuration measures the median ms
// per frame (after warm-up; pipeline creation apart) and the error against the true surface (the
// oracle's analytic ray cast). Then the stability map, the fit of the automatic method's model,
// and its proof on held-out scenes. Writes CSV and JSON of every point into --out.
//
// usage: facet_study --out DIR [--model-source FILE] [--peer FILE] [--quick] [--frames N]
//                    [--heldout-seed N] [--models DIR]
//        facet_study --out DIR --outline-cases SCENE.json [--outline-size N]
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "auto/auto_model.hpp"
#include "command_line.hpp"
#include "exit_codes.hpp"
#include "facet/errors.hpp"
#include "heldout.hpp"
#include "measure.hpp"
#include "meshes.hpp"
#include "model_fit.hpp"
#include "outline_cases.hpp"
#include "outputs.hpp"
#include "peer.hpp"
#include "sweeps.hpp"

namespace facet::study {
namespace {

namespace fs = std::filesystem;

std::string tallyJson(const AutoTally& t) {
  char text[768];
  std::snprintf(text, sizeof text,
                "{\"outline_tolerance\": %s, \"cases\": %d, \"infeasible\": %d, "
                "\"within_tolerance\": %d, \"within_outline\": %d, \"within_both\": %d, "
                "\"within_15_percent\": %d, \"off_grid\": %d, \"total_time_ratio\": %.4f, "
                "\"median_time_ratio\": %.4f, \"max_time_ratio\": %.4f}",
                std::isinf(t.outlineTolerance) ? "null" : "0.5", t.cases, t.infeasible, t.withinE,
                t.withinOutline, t.withinBoth, t.withinTime, t.offGrid,
                t.cheapestTotal > 0.0 ? t.autoTotal / t.cheapestTotal : 0.0, median(t.ratios),
                t.ratios.empty() ? 0.0 : t.ratios.back());
  return text;
}

int run(int argc, char** argv) {
  fs::path out;
  std::optional<fs::path> modelSource, peerFile;
  bool quick = false;
  int frames = 7;
  std::uint32_t heldoutSeed = 57721;  // the held-out draw of the published figures
  std::optional<fs::path> outlineScene;
  int outlineSize = 1024;
  fs::path models = "tests/data/gltf/sample-models";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) cli::badFlag(arg, "", "needs a value");
      return argv[++i];
    };
    if (arg == "--out") {
      out = next();
    } else if (arg == "--model-source") {
      modelSource = next();
    } else if (arg == "--peer") {
      peerFile = next();
    } else if (arg == "--quick") {
      quick = true;
    } else if (arg == "--frames") {
      frames = static_cast<int>(cli::parseInteger(arg, next(), 1, 1000));
    } else if (arg == "--heldout-seed") {
      heldoutSeed = static_cast<std::uint32_t>(cli::parseInteger(arg, next(), 0, 0xffffffffLL));
    } else if (arg == "--outline-cases") {
      outlineScene = next();
    } else if (arg == "--models") {
      models = next();
    } else if (arg == "--outline-size") {
      outlineSize = static_cast<int>(cli::parseInteger(arg, next(), 16, 4096));
    } else if (arg == "-h" || arg == "--help") {
      std::puts(
          "usage: facet_study --out DIR [--model-source FILE.inc] [--peer FILE.jsonl] [--quick]"
          " [--frames N] [--heldout-seed N] [--models DIR]\n"
          "       facet_study --out DIR --outline-cases SCENE.json [--outline-size N]\n"
          "exit status: 0 done, 1 Vulkan/device failure, 2 bad input, 5 out of memory; the same "
          "in every Facet tool (README.md, \"Exit status\")");
      return cli::kExitOk;
    } else {
      cli::badFlag(arg, arg, "unknown option");
    }
  }
  if (out.empty()) throw InputError("<command line>", "--out", "(missing)", "is required");
  if (outlineScene) return runOutlineCases(*outlineScene, outlineSize, out);
  // The peer's file is read whole before anything is measured: a bad line fails at once.
  const std::vector<PeerRun> peerRuns = peerFile ? readPeerRuns(*peerFile) : std::vector<PeerRun>{};
  fs::create_directories(out / "crops");
  const auto studyStart = Clock::now();

  Study study;
  study.frames = frames;
  std::fprintf(stderr, "facet_study: device %s\n", study.renderer.deviceName().c_str());

  // 0. The peer first, so as close as may be to the peer's own run.
  const PeerComparison peer = comparePeer(study, peerRuns);
  // 1. Training sweep; 2. image sizes; 3. the stability map.
  std::vector<Point> train = trainingSweep(study, quick, studyStart);
  std::vector<Point> sizes = sizeSweep(study, quick, out);
  std::fprintf(stderr, "facet_study: sizes swept (%.0f s)\n", msSince(studyStart) / 1000.0);
  std::vector<Point> map = stabilityMap(study, quick);
  std::fprintf(stderr, "facet_study: stability map done (%.0f s)\n", msSince(studyStart) / 1000.0);
  std::vector<Point> samples = samplesSweep(study, quick);
  std::fprintf(stderr, "facet_study: samples swept (%.0f s)\n", msSince(studyStart) / 1000.0);
  std::vector<Point> clamp = clampSweep(study, quick);
  std::fprintf(stderr, "facet_study: vertex-clamped Gouraud swept (%.0f s)\n",
               msSince(studyStart) / 1000.0);
  const MeshStudy meshes = meshSweep(study, quick, models, out);
  std::fprintf(stderr, "facet_study: meshes: %d/%d object cases within E (%.0f s)\n",
               meshes.withinE, meshes.cases, msSince(studyStart) / 1000.0);

  // 4. Fit the automatic choice's model on the training and size sweeps.
  std::vector<Point> fitPoints = train;
  fitPoints.insert(fitPoints.end(), sizes.begin(), sizes.end());
  const Calibration fit = calibrate(study, train, fitPoints, quick, studyStart);
  const auto setZ = [&](std::vector<Point>& set) {
    for (Point& p : set) p.z = fit.model.errorIndex(p.method, p.features);
  };
  setZ(train);
  setZ(sizes);
  setZ(map);
  setZ(samples);
  setZ(clamp);
  {
    std::ofstream json(out / "auto_model.json");
    json << toJson(fit.model) << '\n';
  }
  if (modelSource) {
    std::ofstream inc(*modelSource);
    inc << "// Written by apps/facet_study (scripts/study.sh) from its fit; the same model as\n"
           "// docs/study/auto_model.json. Regenerate, do not edit.\n"
           "R\"json("
        << toJson(fit.model) << ")json\"\n";
  }

  // 5. Held-out scenes.
  HeldOut heldout = heldOutProof(study, fit.model, quick, heldoutSeed, out, studyStart);
  setZ(heldout.grid);
  setZ(heldout.offGridAuto);
  std::vector<Point> peerPoints = peer.facet;
  setZ(peerPoints);
  std::vector<Point> all = train;
  all.insert(all.end(), sizes.begin(), sizes.end());
  all.insert(all.end(), heldout.grid.begin(), heldout.grid.end());
  all.insert(all.end(), heldout.offGridAuto.begin(), heldout.offGridAuto.end());
  all.insert(all.end(), peerPoints.begin(), peerPoints.end());
  all.insert(all.end(), samples.begin(), samples.end());
  all.insert(all.end(), clamp.begin(), clamp.end());
  writeTable(out, "points", all);
  writeTable(out, "map", map);

  std::ofstream summary(out / "summary.json");
  summary << "{\n  \"device\": \"" << study.renderer.deviceName() << "\",\n"
          << "  \"quick\": " << (quick ? "true" : "false") << ",\n"
          << "  \"points\": " << all.size() + map.size() << ",\n"
          << "  \"ray_cast_s\": " << study.rayCastMs / 1000.0 << ",\n"
          << "  \"fit\": {\"bin_quantile\": " << fit.quantile << ", \"z_margin\": " << fit.margin
          << ", \"between_rungs\": " << (fit.model.betweenRungs ? "true" : "false")
          << ", \"training_within_tolerance\": " << fit.withinE
          << ", \"training_predicted_cost_ratio\": " << fit.costRatio << "},\n"
          << "  \"study_s\": " << msSince(studyStart) / 1000.0 << ",\n"
          << "  \"outline_s\": " << study.outlineMs / 1000.0 << ",\n"
          << "  \"heldout_seed\": " << heldoutSeed << ",\n"
          << "  \"heldout_scenes\": " << heldout.scenes << ",\n"
          << "  \"calibration_renders\": " << fit.renders << ",\n"
          << "  \"auto\": " << tallyJson(heldout.interior) << ",\n"
          << "  \"auto_outline\": " << tallyJson(heldout.outline) << ",\n"
          << "  \"meshes\": {\"cases\": " << meshes.cases
          << ", \"within_tolerance\": " << meshes.withinE << ", \"auto_ms\": " << meshes.autoTotal
          << ", \"cheapest_ms\": " << meshes.cheapestTotal << "},\n"
          << "  \"peer\": [\n  " << peer.json << "\n  ]\n}\n";
  std::fprintf(stderr, "facet_study: %zu points in %.0f s (ray casts %.0f s, outlines %.0f s)\n",
               all.size() + map.size(), msSince(studyStart) / 1000.0, study.rayCastMs / 1000.0,
               study.outlineMs / 1000.0);
  for (const AutoTally* tally : {&heldout.interior, &heldout.outline}) {
    std::fprintf(stderr,
                 "facet_study: auto (outline %s): %d/%d held-out cases within E, %d/%d within the "
                 "outline tolerance, %d/%d both, %d/%d within 15%% of the cheapest; %d "
                 "infeasible\n",
                 std::isinf(tally->outlineTolerance) ? "ignored" : "0.5 px", tally->withinE,
                 tally->cases, tally->withinOutline, tally->cases, tally->withinBoth, tally->cases,
                 tally->withinTime, tally->cases, tally->infeasible);
  }
  return 0;
}

}  // namespace
}  // namespace facet::study

int main(int argc, char** argv) {
  if (const auto done = facet::cli::handleVersion(argc, argv, "facet_study")) return *done;
  return facet::cli::runMain("facet_study", [&] { return facet::study::run(argc, argv); });
}
