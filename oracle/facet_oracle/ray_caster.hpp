// The analytic oracle: one primary ray per pixel centre against the true surfaces that objects'
// meshes approximate, shaded per hit with the exact point and normal (Phong-style, whatever the
// object's method). It checks the renderer where tessellation does not matter: away from
// silhouettes (see `interior`), a Phong image of a fine mesh must approach it.
//
// Surfaces (in object space, then carried by the object's model matrix):
//  - ShapeKind::Sphere: radius shape.radius at the origin;
//  - ShapeKind::Plane: the square of side shape.size in the XZ plane, normal +Y, both sides;
//  - ShapeKind::Torus: around +Y, shape.majorRadius to the tube centre, shape.minorRadius of the
//    tube (spindle tori, minor >= major, included: the surface is the whole swept tube);
//  - ShapeKind::Teapot: the Utah teapot's Bezier patches themselves, at any `level`
//    (bezier_surface.hpp: Newton on the patches, seeded from a fine grid, in double precision).
// Objects of any other kind (Cube, Mesh) are ignored: they neither appear nor occlude.
// Objects with a null mesh are ignored too, since the renderer skips them, as are objects whose
// model matrix is singular.
//
// Rules shared with the rasterizer: the ray runs from the near plane to the far plane (so depth
// outside [0, 1] is never hit); "front" is the side the outward normal points to, with the
// rasterizer's flip for a mirroring model matrix (det < 0, which reverses a mesh's winding on
// screen); culling and two-sided lighting as for triangles; the nearest hit wins, ties go to the
// earlier object. Translucent objects are drawn in drawOrder() and blended in double precision
// without quantisation; the hits of one translucent object are blended back to front (the
// rasterizer blends in triangle order, which agrees where an object shows one surface per pixel,
// e.g. with back faces culled).
//
// The torus quartic is not solved in closed form: the ray is marched inside the bounding sphere
// with (over-relaxed, then verified) sphere-tracing steps, bounded by a distance to the surface so
// that no crossing is stepped over; each sign change is refined by bracketed regula falsi to
// adjacent doubles. A ray that only touches the surface tangentially, or crosses a sliver
// thinner than 1e-7 of the bounding chord, may be missed; such rays lie on silhouettes, outside
// `interior`.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "facet/scene.hpp"

namespace facet::oracle {

struct RayCastImage {
  int width = 0;
  int height = 0;
  std::vector<glm::dvec4> color;  // linear, rgb in [0, 1]; scene.background where nothing is hit
  std::vector<int> objectId;      // front-most opaque hit, else front-most translucent; -1 none
  std::vector<double> depth;      // z_ndc of that hit, 1 where nothing is hit
  // 1 where the pixel is hit and the whole 5x5 neighbourhood (clipped to the image) shows the
  // same object through the same translucent objects, on one smooth piece of surface (no
  // self-occlusion edge, such as the inner silhouette of a torus): the pixels
  // where the tessellated image may be compared with this one.
  std::vector<std::uint8_t> interior;

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
};

RayCastImage rayCast(const facet::Scene& scene, int width, int height);

// One ray against one analytic surface in object space: the parameters t in [tMin, tMax] of the
// points origin + t * direction on it, ascending, with the outward (unnormalised) object-space
// normal at each. Exposed for unit tests of the intersection routines.
struct SurfaceHit {
  double t;
  glm::dvec3 normal;
};
std::vector<SurfaceHit> intersectShape(const facet::Shape& shape, const glm::dvec3& origin,
                                       const glm::dvec3& direction, double tMin, double tMax);

}  // namespace facet::oracle
