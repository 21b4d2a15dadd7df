// SPDX-License-Identifier: MIT
// Normals for a mesh that has none, as new vertex sets (docs/GLTF.md, "Missing normals"): flat
// (each triangle's own normal at its three corners, glTF's rule) and smooth with a crease angle
// (the lecture's vertex normal over the faces that share a position and do not meet at a
// sharper angle). Each new vertex carries its corner's surface attributes (texture coordinates,
// vertex colours), so that vertices are welded only where every attribute agrees. A face is
// degenerate by face_normal.hpp's rule, DegenerateFace::ZeroArea.
#pragma once

#include <cstdint>
#include <optional>

#include "facet/mesh.hpp"

namespace facet::geometry {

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

}  // namespace facet::geometry
