// SPDX-License-Identifier: MIT
// The proof on held-out scenes (docs/STUDY.md): scenes drawn at random from a seed (other
// placements, sizes, shininess, light directions and distances; never used in the fit), their
// full grid measured, and the automatic choice for each tolerance rendered, timed and checked
// against that grid (auto.csv).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "auto/auto_model.hpp"
#include "measure.hpp"

namespace facet::study {

// Auto's choices on the held-out scenes at one outline tolerance, against the cheapest swept
// configuration that meets the same figures (interior p99 <= E and, unless the outline is
// ignored, a measured outline gap <= the outline tolerance).
struct AutoTally {
  double outlineTolerance = 0.0;  // kOutlineIgnored: the interior figure alone
  int cases = 0, infeasible = 0, withinE = 0, withinOutline = 0, withinBoth = 0, withinTime = 0,
      offGrid = 0;
  double autoTotal = 0.0, cheapestTotal = 0.0;  // ms
  std::vector<double> ratios;                   // auto's ms over the cheapest, sorted
};

struct HeldOut {
  std::vector<Point> grid;         // every swept configuration of every held-out scene
  std::vector<Point> offGridAuto;  // choices between the swept rungs, rendered and timed
  std::size_t scenes = 0;
  AutoTally interior;  // the outline ignored (the calibration's own figure)
  AutoTally outline;   // the default outline tolerance (what `facet --method auto` does)
};

HeldOut heldOutProof(Study& study, const AutoModel& model, bool quick, std::uint32_t seed,
                     const std::filesystem::path& out, Clock::time_point studyStart);

}  // namespace facet::study
