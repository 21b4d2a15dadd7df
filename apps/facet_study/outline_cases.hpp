// SPDX-License-Identifier: MIT
// The outline cases: `facet SCENE -s NxN -m auto --tolerance E` for E in {2, 4, 8, 16}, with the
// outline ignored and with it at kDefaultOutlineTolerancePx: per object the choice, its interior
// p99 against the ray cast and its outline gap measured by the ray cast (outline_measure.hpp).
#pragma once

#include <filesystem>

namespace facet::study {

// Writes outline_cases.csv into `out` and prints the rows.
int runOutlineCases(const std::filesystem::path& scenePath, int size,
                    const std::filesystem::path& out);

}  // namespace facet::study
