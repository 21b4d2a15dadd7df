// SPDX-License-Identifier: MIT
// The peer (apps/facet_bench/peer_gl.py, OpenGL on the same CPU): its images of the lecture sphere
// against the same ray cast, and Facet's same configuration timed in this run. scripts/study.sh
// writes one JSON line per peer run:
//   {"method":"phong","size":512,"seg":64,"draw_ms":5.2,"image":"path"}
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "facet/scene.hpp"
#include "measure.hpp"

namespace facet::study {

struct PeerRun {
  ShadingMethod method = ShadingMethod::Phong;
  int size = 0;      // the image's width and height
  int segments = 0;  // the sphere's (rings: half as many)
  double drawMs = 0.0;
  std::filesystem::path image;
};

// Reads the peer's JSON Lines with the engine's strict reader (facet/strict_json.hpp): each
// non-empty line one object with exactly the fields above. InputError naming the file, the line
// and the field on anything else.
std::vector<PeerRun> readPeerRuns(const std::filesystem::path& path);

struct PeerComparison {
  std::vector<Point> facet;  // Facet's points of the same configurations ("peer-facet")
  std::string json;          // the summary's "peer" entries, one object per run
};
PeerComparison comparePeer(Study& study, const std::vector<PeerRun>& runs);

}  // namespace facet::study
