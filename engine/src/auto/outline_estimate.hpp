// The automatic choice's estimate of the outline's error: how far the projected polygonal
// silhouette of a tessellation lies from the true surface's silhouette, in pixels. The interior
// p99 (error_estimate.hpp) never sees it, since the study's interior excludes the outline; a
// coarse sphere can meet an interior tolerance while its outline lies pixels inside the circle.
//
// It is a geometric bound from the shape's tessellation and its size on screen, not a raster:
// it depends on the tessellation, never on the shading method. The study measures the real
// figure with the oracle's ray cast (apps/facet_study, --outline-cases), which shares no code
// with this file.
#pragma once

#include "facet/mesh.hpp"
#include "facet/scene.hpp"

namespace facet::detail {

struct OutlineEstimate {
  double maxPx = 0.0;  // the largest distance between the two outlines
  double p99Px = 0.0;  // the 99th percentile along the outline
};

// Per shape kind (`mesh` is a tessellation of object.shape):
//  - sphere: a chord of the outline along one grid line lies r (1 - cos(pi / segments)) (around)
//    or r (1 - cos(pi / (2 rings))) (pole to pole) inside the true outline at its middle; in the
//    worst orientation the outline crosses the middle of a grid cell, r (1 - cos(pi / segments)
//    cos(pi / (2 rings))) inside, about the sum of the two (the lecture's view is within 3% of
//    it, measured); that, at the silhouette's distance sqrt(d^2 - r^2) along its rays;
//  - torus: the outer ring's chord (R + r)(1 - cos(pi / major)) plus the tube's r (1 - cos(pi /
//    minor)), at the distance of the torus's nearest point;
//  - teapot: the largest distance between a grid cell's diagonal midpoint and its patch at the
//    cell's centre (u, v), at the distance of the nearest point of the mesh's bounding sphere;
//  in perspective, a length across a ray at distance L and angle theta off the view axis is
//  focal / (L cos^2 theta) pixels, theta at most the centre's angle plus the angular radius;
//  - plane, cube, mesh: 0 (the plane's outline is straight and the mesh has no truer outline).
// Along a chord the gap is within 1e-4 of its middle's over 99% of its length, so for the
// analytic kinds the p99 is the max; for the teapot it is the p99 over the grid's cells. An
// object whose bounding sphere holds the eye gets 0 (it has no outline in view).
OutlineEstimate estimateOutline(const Scene& scene, const Object& object, const Mesh& mesh,
                                int width, int height);

}  // namespace facet::detail
