// SPDX-License-Identifier: MIT
// Linked with the whole of the oracle's archive and without the engine (oracle/CMakeLists.txt):
// if any oracle file calls an engine function, this program does not link. It calls one oracle
// function so that it does something when run.
#include <cstdio>

#include "facet_oracle/bezier_surface.hpp"

int main() {
  std::printf("facet_oracle: %zu teapot patches, no engine code\n",
              facet::oracle::teapotPatchesFromAsset().patches.size());
  return 0;
}
