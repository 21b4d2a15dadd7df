// The true surface of a set of bicubic Bezier patches (the teapot), for the ray caster: rays are
// intersected with the patches themselves, not with a tessellation. Each patch is sampled on a
// fine grid (16 x 16 quads) only to find seeds; from each seed, Newton's method on
//   S(u, v) - (o + t d) = 0
// in (u, v, t), in double precision, converges to the exact intersection (to ~1e-13 in
// parameter). The patch data is read as input (facet::BezierPatchSet); the evaluation here is the
// oracle's own (Bernstein basis and derivatives), sharing no code with engine/src.
//
// Orientation: the teapot's patches are ordered so that cross(dS/dv, dS/du) points out of the
// surface (bezier_surface_test.cpp checks it on the lid, the body and the bottom). Where an edge
// of a patch collapses to a point (the lid's top, the bottom's centre) that cross product
// vanishes; the normal there is its limit from inside the patch.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "facet/mesh.hpp"
#include "facet_oracle/ray_caster.hpp"

namespace facet::oracle {

class BezierSurface {
 public:
  // `zUpToYUp` applies the map (x, y, z) -> (x, z, -y) to the control points, as the teapot's
  // object space in Facet is Y up.
  BezierSurface(const facet::BezierPatchSet& patches, bool zUpToYUp);

  struct Point {
    glm::dvec3 position;
    glm::dvec3 normal;  // unit, outward (zero only where a patch collapses to a curve)
  };
  Point evaluate(std::size_t patch, double u, double v) const;
  std::size_t patchCount() const { return patches_.size(); }

  // Every intersection with t in [tMin, tMax], ascending, with the unit outward normal; hits
  // closer than 1e-9 (relative) are merged (a ray through the seam of two patches).
  std::vector<SurfaceHit> intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                    double tMin, double tMax) const;

  // The seed grid: quads per patch side, and cells (groups of quads with one bounding box).
  static constexpr int kGrid = 16;
  static constexpr int kCell = 4;

 private:
  struct Box {
    glm::dvec3 low, high;
  };
  struct Patch {
    std::array<glm::dvec3, 16> control;
    Box bounds;  // of the control points (the convex hull property: contains the patch)
    std::array<Box, (kGrid / kCell) * (kGrid / kCell)> cells;
    std::vector<glm::dvec3> grid;  // (kGrid + 1)^2 points, row u, column v
    double degenerate = 0.0;       // |cross| below this is a collapsed point
  };
  bool newton(const Patch& patch, const glm::dvec3& o, const glm::dvec3& d, double& u, double& v,
              double& t) const;
  glm::dvec3 normalAt(const Patch& patch, double u, double v) const;

  std::vector<Patch> patches_;
  double scale_ = 1.0;  // the size of the whole set (for tolerances)
};

// The Utah teapot in Facet's object space (Y up), as ShapeKind::Teapot draws it at any level;
// built once from teapotPatchesFromAsset.
const BezierSurface& utahTeapotSurface();
// The teapot's 32 patches as assets/teapot.bpt writes them (Z up), parsed by the oracle itself
// from the asset's text, embedded at configure time (src/teapot_patches.cpp says why).
facet::BezierPatchSet teapotPatchesFromAsset();

}  // namespace facet::oracle
