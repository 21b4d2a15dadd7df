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

struct HeldOut {
  std::vector<Point> grid;         // every swept configuration of every held-out scene
  std::vector<Point> offGridAuto;  // choices between the swept rungs, rendered and timed
  std::size_t scenes = 0;
  int cases = 0, infeasible = 0, withinE = 0, withinTime = 0, offGrid = 0;
  double autoTotal = 0.0, cheapestTotal = 0.0;  // ms
  std::vector<double> ratios;                   // auto's ms over the cheapest within E, sorted
};

HeldOut heldOutProof(Study& study, const AutoModel& model, bool quick, std::uint32_t seed,
                     const std::filesystem::path& out, Clock::time_point studyStart);

}  // namespace facet::study
