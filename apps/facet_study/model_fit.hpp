// SPDX-License-Identifier: MIT
// The fit of the automatic choice's model (docs/STUDY.md): the calibration tables and the cost
// from the measured points, then the least conservative bin quantile and margin in z whose
// choices keep E on the training scenes themselves.
#pragma once

#include <vector>

#include "auto/auto_model.hpp"
#include "measure.hpp"

namespace facet::study {

// The tolerances E the study checks the choice at, in 1/255.
inline constexpr double kTolerances[] = {2, 3, 4, 6, 8, 12, 16};

// The error of each method as a conservative monotone step function of z = 1 + the estimate
// (AutoModel::errorIndex), per shape kind (and "any" over all kinds): per bin of log10 z (16 per
// decade), the given quantile of the measured p99s; then the running maximum, so that a larger
// estimate never predicts a smaller error; empty bins take the next bin's value. Cost: least
// squares of ms on (1, triangles, covered pixels), dropping negative coefficients.
AutoModel fitModel(const std::vector<Point>& points, double quantile);

struct Calibration {
  AutoModel model;
  double quantile = 0.0, margin = 1.0;
  double withinE = 0.0;    // share of training cases whose choice was measured within E
  double costRatio = 0.0;  // mean predicted cost of the choices over the cheapest within E
  int renders = 0;         // choices rendered to measure them
};

// Fits on `fitPoints` and calibrates on the cases of `train` (a point per case, tessellation and
// method, as the training sweep makes them): of the quantiles and margins whose choices keep E in
// at least 97% of the training cases (a margin over the 95% asked of held-out scenes), the one
// of least predicted cost, else the most accurate. The choice is made as `--method auto` makes
// it, and what it chooses is rendered and measured (untimed; cached per configuration).
Calibration calibrate(Study& study, const std::vector<Point>& train,
                      const std::vector<Point>& fitPoints, bool quick,
                      Clock::time_point studyStart);

}  // namespace facet::study
