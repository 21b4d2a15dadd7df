// SPDX-License-Identifier: MIT
// The vertex set a mirroring glTF node draws (docs/GLTF.md, "Mirroring nodes"); normals for
// primitives without them are geometry/corner_normals.hpp's.
#pragma once

#include "facet/mesh.hpp"

namespace facet::gltf {

// The mesh reflected in x with its winding reversed: drawn under world * diag(-1, 1, 1) it
// covers what the original covers under a mirroring world, counter-clockwise in front. Positions
// and normals have x negated; a tangent is a direction, so its x is negated too, and its
// handedness w flips, because the reflection reverses orientation: with N' = M N and T' = M T
// (M = diag(-1, 1, 1)), w' cross(N', T') = -w' M cross(N, T), which is M times the original
// bitangent w cross(N, T) exactly when w' = -w.
Mesh mirroredMesh(const Mesh& mesh);

}  // namespace facet::gltf
