// SPDX-License-Identifier: MIT
// Meshes in the study (docs/STUDY.md, "Meshes"): a mesh has no truer surface than itself, so its
// truth is Phong on that mesh at the same size (the oracle's CPU reference). For each mesh case
// and image size: every method over the whole scene, timed, with its p99 against that truth; and
// `--method auto`'s choice for E in {2, 4, 8, 16}, measured the same way and timed against the
// cheapest single method within E in alternation. Writes meshes.csv and meshes_auto.csv.
#pragma once

#include <filesystem>

#include "measure.hpp"

namespace facet::study {

struct MeshStudy {
  int cases = 0, withinE = 0;  // object x size x E
  double autoTotal = 0.0, cheapestTotal = 0.0;
};

// `models`: the folder of the glTF sample models (tests/data/gltf/sample-models); the untextured
// ones found there are used, beside the teapot, a torus and a sphere given as plain meshes.
MeshStudy meshSweep(Study& study, bool quick, const std::filesystem::path& models,
                    const std::filesystem::path& out);

}  // namespace facet::study
