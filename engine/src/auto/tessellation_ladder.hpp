// SPDX-License-Identifier: MIT
// The tessellations the automatic choice and the study consider for a shape (engine-internal).
#pragma once

#include <string>
#include <vector>

#include "facet/scene.hpp"

namespace facet {

// The tessellations the study sweeps for a shape, coarse to fine. Empty for shapes without a
// tessellation parameter (cube, mesh): only the method is chosen.
std::vector<Shape> tessellationLadder(const Shape& shape);
// The tessellations the automatic choice considers, coarse to fine: every swept rung and, between
// them, steps of about 8% in segments (divisions, level; rounded), so that the choice is not held
// to the sweep's 1.5x rungs. Empty where tessellationLadder is.
std::vector<Shape> autoTessellationCandidates(const Shape& shape);
// The ladder parameter of a shape as text, e.g. "segments 32", "level 6".
std::string tessellationText(const Shape& shape);

}  // namespace facet
