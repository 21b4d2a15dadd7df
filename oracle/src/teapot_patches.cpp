// SPDX-License-Identifier: MIT
// The teapot's patches as the oracle reads them: from the asset itself (assets/teapot.bpt, embedded
// as text at configure time by oracle/CMakeLists.txt), parsed here, rather than from the engine's
// transcription of it (engine/src/geometry/utah_teapot.cpp). The oracle links no engine code, and
// a slip in either copy shows as a failing test (OracleStandalone.TeapotPatchesMatchTheEngines).
#include <sstream>
#include <stdexcept>
#include <string>

#include "facet_oracle/bezier_surface.hpp"

namespace facet::oracle {

namespace {

const char* const kTeapotBpt =
#include "teapot_bpt.inc"
    ;

}  // namespace

facet::BezierPatchSet teapotPatchesFromAsset() {
  std::istringstream in(kTeapotBpt);
  int count = 0;
  in >> count;
  if (!in || count <= 0 || count > 1000)
    throw std::runtime_error("assets/teapot.bpt: no patch count");
  facet::BezierPatchSet set;
  set.patches.resize(static_cast<std::size_t>(count));
  for (auto& patch : set.patches) {
    int uDegree = 0, vDegree = 0;
    in >> uDegree >> vDegree;
    if (!in || uDegree != 3 || vDegree != 3)
      throw std::runtime_error("assets/teapot.bpt: a patch that is not bicubic");
    for (glm::dvec3& point : patch) in >> point.x >> point.y >> point.z;
    if (!in) throw std::runtime_error("assets/teapot.bpt: a malformed control point");
  }
  return set;
}

}  // namespace facet::oracle
