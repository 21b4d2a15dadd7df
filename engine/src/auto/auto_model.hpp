// SPDX-License-Identifier: MIT
// The automatic choice's model (engine-internal): the calibration of the estimate against the
// error the study measured, and the cost, fitted by apps/facet_study and compiled in
// (fitted_model.inc).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "auto/auto_features.hpp"
#include "facet/scene.hpp"

namespace facet {

struct AutoModel {
  // Step function of z = 1 + the estimate: error[i] applies for z <= zUpper[i] (ascending);
  // beyond the last, the last.
  struct ErrorTable {
    std::vector<double> zUpper;
    std::vector<double> error;
    double lookup(double z) const;
  };
  struct Cost {
    double base = 0.0;         // ms
    double perTriangle = 0.0;  // ms
    double perPixel = 0.0;     // ms per covered pixel
  };
  struct Method {
    // By shape kind name ("sphere", "torus", "plane", "teapot"); "any" for every other kind.
    std::map<std::string, ErrorTable> tables;
    Cost cost;
  };
  Method methods[3];  // indexed by ShadingMethod
  // The calibrated margin: errors are looked up at zMargin * z (>= 1), so that a choice keeps a
  // margin below E (fitted with the tables; 1 in models without one).
  double zMargin = 1.0;
  // Whether the choice may take tessellations between the swept rungs (fitted: the study keeps
  // whichever candidate set costs less on its training scenes at the same accuracy).
  bool betweenRungs = true;
  std::string source;  // where the model came from

  // z = 1 + the estimated p99 of `method` (AutoFeatures::estimatedP99).
  double errorIndex(ShadingMethod method, const AutoFeatures& features) const;
  double predictError(ShadingMethod method, const AutoFeatures& features) const;
  double predictMs(ShadingMethod method, const AutoFeatures& features) const;
};

// The model fitted by the study and compiled in (engine/src/auto/fitted_model.inc).
const AutoModel& fittedAutoModel();
// JSON round trip (the study writes docs/study/auto_model.json). Throws InputError naming
// `source` and the field on a malformed model.
AutoModel parseAutoModel(const std::string& json, const std::string& source);
std::string toJson(const AutoModel& model);

}  // namespace facet
