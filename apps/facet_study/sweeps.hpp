// SPDX-License-Identifier: MIT
// The study's sweeps on the device (docs/STUDY.md): the training grid the model is fitted to, the
// image sizes of the lecture sphere (with the highlight crops), and the stability map.
#pragma once

#include <filesystem>
#include <vector>

#include "measure.hpp"

namespace facet::study {

// 4 scenes x 4 light placements x shininess x tessellation x method, 256^2 (--quick: 96^2).
std::vector<Point> trainingSweep(Study& study, bool quick, Clock::time_point studyStart);
// The lecture sphere at 128 and 512 (256 is in the training sweep); the highlight crops from 512
// go into `out`/crops.
std::vector<Point> sizeSweep(Study& study, bool quick, const std::filesystem::path& out);
// The sphere, tessellation x shininess x light distance, 128^2, untimed.
std::vector<Point> stabilityMap(Study& study, bool quick);
// Multisampling: the lecture sphere, the torus and the teapot at 256^2, every rung x method x
// samples {1, 4}, timed, the outline pixels measured against an 8 x 8-ray ray cast (set
// "samples").
std::vector<Point> samplesSweep(Study& study, bool quick);
// Gouraud with the fixed-function vertex clamp (gouraud_clamp "vertex") on the training cases of
// shininess 10 and 160, every rung, timed: the other side of the default fragment clamp (set
// "clamp").
std::vector<Point> clampSweep(Study& study, bool quick);

}  // namespace facet::study
