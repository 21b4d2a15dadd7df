// The new vertex sets a glTF primitive may need before it is drawn (docs/GLTF.md, "Missing
// normals", "Mirroring nodes"). Each carries the surface attributes (texture coordinates, vertex
// colours, tangents) along with the positions, so that a vertex made for a corner has its
// corner's attributes, and vertices are welded only where every attribute agrees.
#pragma once

#include <cstdint>
#include <optional>

#include "facet/mesh.hpp"

namespace facet::gltf {

// One vertex per corner of `source`'s triangle list, each with its triangle's unit normal (zero
// for a degenerate triangle) and the corner's texture coordinates and colour. source.normals and
// source.tangents are not used: glTF ignores given tangents when normals are missing.
Mesh flatMesh(const Mesh& source);

// The lecture's vertex normal (the normalised sum of the unit normals of the faces around a
// vertex), over the faces that share the vertex's position and meet this corner's face at no
// more than `creaseAngleDegrees`. A vertex of the result is one (position, attributes, normal):
// corners with the same position but other texture coordinates or colours (a seam) stay apart.
// Nothing when more than `maxWork` face pairs would be compared (too many faces share a
// position); tangents are not carried (as for flatMesh).
std::optional<Mesh> smoothMesh(const Mesh& source, float creaseAngleDegrees, std::uint64_t maxWork);

// The mesh reflected in x with its winding reversed: drawn under world * diag(-1, 1, 1) it
// covers what the original covers under a mirroring world, counter-clockwise in front. Positions
// and normals have x negated; a tangent is a direction, so its x is negated too, and its
// handedness w flips, because the reflection reverses orientation: with N' = M N and T' = M T
// (M = diag(-1, 1, 1)), w' cross(N', T') = -w' M cross(N, T), which is M times the original
// bitangent w cross(N, T) exactly when w' = -w.
Mesh mirroredMesh(const Mesh& mesh);

}  // namespace facet::gltf
