// SPDX-License-Identifier: MIT
// The automatic choice's candidates and its rule (engine-internal): the study calibrates the
// model through chooseAmong, and chooses with a model of its own through the overload of
// chooseAutomatically that takes one.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "auto/auto_features.hpp"
#include "auto/auto_model.hpp"
#include "facet/auto_method.hpp"
#include "facet/mesh.hpp"
#include "facet/scene.hpp"

namespace facet {

// One tessellation of an object with its features in the view.
struct AutoCandidate {
  Shape shape;
  std::shared_ptr<const Mesh> mesh;
  AutoFeatures features;
  bool swept = false;  // one of tessellationLadder's rungs (or the object's own mesh)
};
// The candidates of one object, coarse to fine (all of autoTessellationCandidates, or the object's
// own mesh), measured in the view.
std::vector<AutoCandidate> autoCandidates(const Scene& scene, std::size_t object, int width,
                                          int height);
// The rule itself: the candidate x method with the least predicted ms among those predicted within
// both tolerances (interior p99 <= tolerances.interiorP99, outline <= tolerances.outlinePx); if
// none, the most accurate: among the candidates within the outline tolerance the one of least
// predicted p99, or, where no candidate is, the one of least outline gap (then least p99).
AutoChoice chooseAmong(std::size_t object, const std::vector<AutoCandidate>& candidates,
                       const AutoTolerances& tolerances, const AutoModel& model);
// The same with the outline tolerance at its default (kDefaultOutlineTolerancePx).
AutoChoice chooseAmong(std::size_t object, const std::vector<AutoCandidate>& candidates,
                       double tolerance, const AutoModel& model);

// facet::chooseAutomatically with a model other than the compiled-in one (the study's fits).
std::vector<AutoChoice> chooseAutomatically(const Scene& scene, int width, int height,
                                            const AutoTolerances& tolerances,
                                            const AutoModel& model);

}  // namespace facet
