// SPDX-License-Identifier: MIT
// What the study writes: every point as CSV and as compact JSON, and crops of the images.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "facet/image.hpp"
#include "facet_oracle/ray_caster.hpp"
#include "measure.hpp"

namespace facet::study {

// `name`.csv and `name`.json in `dir`: one row per point (the same columns in both).
void writeTable(const std::filesystem::path& dir, const std::string& name,
                const std::vector<Point>& points);
// Writes the w x h crop of `image` centred at (cx, cy), clipped to the image.
void writeCrop(const std::filesystem::path& path, const Image& image, int cx, int cy, int w, int h);
// The ray cast's colours as an 8-bit image.
Image truthImage(const oracle::RayCastImage& truth);

}  // namespace facet::study
