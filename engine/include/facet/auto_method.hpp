// The automatic choice (`facet --method auto --tolerance E`): per object, the cheapest shading
// method and, for procedural and patch surfaces, the coarsest tessellation predicted to keep the
// error within E, where the error is the 99th percentile, over the object's interior pixels, of
// the largest per-channel difference from the true surface (the analytic ray cast), in 1/255.
//
// The prediction has two parts (docs/STUDY.md). First an estimate: the object is rasterised on
// the CPU at the image's size and a sample of its interior pixels is shaded as flat, Gouraud and
// Phong shade it and as the true surface (sphere, torus, plane, the teapot's Bezier patches) is
// shaded there; the estimate is the p99 of those differences, so it reads the object's size on
// screen, its curvature, its shininess and its lights together. Then a calibration fitted to the
// speed / accuracy study (apps/facet_study): per method and shape kind, a monotone step function
// from the estimate to the p99 the study measured on the device. The cost is linear in triangles
// and covered pixels. The fitted model is compiled into the engine.
//
// The outline is a second figure: the interior p99 excludes the silhouette, so a coarse sphere can
// meet E while its polygonal outline lies pixels inside the true circle. Each candidate also gets
// a geometric estimate of how far its projected outline lies from the true one, in pixels (it
// depends on the tessellation, not on the method), and the choice keeps it within a second
// tolerance (AutoTolerances::outlinePx, `--outline-tolerance`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "facet/mesh.hpp"
#include "facet/scene.hpp"

namespace facet {

inline constexpr double kDefaultOutlineTolerancePx = 0.5;
// The two tolerances of the automatic choice.
struct AutoTolerances {
  double interiorP99 = 4.0;                       // E: the interior p99 in 1/255 (`--tolerance`)
  double outlinePx = kDefaultOutlineTolerancePx;  // the outline's largest gap, pixels
};
// An outline tolerance that every candidate meets (the choice before the outline was modelled).
inline constexpr double kOutlineIgnored = std::numeric_limits<double>::infinity();

// The choice for one object: what to draw it with, and what the model predicts of it.
struct AutoChoice {
  std::size_t object = 0;  // index into Scene::objects
  ShadingMethod method = ShadingMethod::Phong;
  Shape shape;                       // the chosen tessellation (the object's own if no ladder)
  std::shared_ptr<const Mesh> mesh;  // built for `shape`
  std::uint64_t triangles = 0;       // of `mesh`
  double predictedError = 0.0;       // in 1/255 (p99 over the interior)
  double predictedMs = 0.0;
  // false: nothing was predicted within both tolerances; the most accurate is used
  bool meetsTolerance = false;
  double errorIndex = 0.0;  // the calibration's z for this choice: 1 + the estimated p99
  // The predicted outline gap: the largest and the 99th percentile along the outline, in pixels.
  double predictedOutlinePx = 0.0;
  double predictedOutlineP99Px = 0.0;
  bool meetsOutline = false;  // predictedOutlinePx <= the outline tolerance
};

// One choice per object with a mesh, by the model compiled into the engine: per object the
// candidate tessellation x method of least predicted ms among those predicted within both
// tolerances; if none, the most accurate (within the outline tolerance the least predicted p99,
// or, where no candidate is, the least outline gap). Candidates are measured coarse to fine and
// no finer once every method's predicted cost exceeds the best found. Throws InputError for a
// tolerance that is not positive (the outline's may be kOutlineIgnored).
std::vector<AutoChoice> chooseAutomatically(const Scene& scene, int width, int height,
                                            const AutoTolerances& tolerances);
// The same with the outline tolerance at its default (kDefaultOutlineTolerancePx).
std::vector<AutoChoice> chooseAutomatically(const Scene& scene, int width, int height,
                                            double tolerance);
// Sets each chosen object's method, shape and mesh.
void applyChoices(Scene& scene, const std::vector<AutoChoice>& choices);
// One line, e.g. `sphere: phong, segments 66 (4356 triangles): predicted p99 3.00/255 <= 16, z 3,
// 1.90 ms; outline 0.49 px (p99 0.49) <= 0.5`.
std::string describeChoice(const Scene& scene, const AutoChoice& choice,
                           const AutoTolerances& tolerances);
// The same with the outline tolerance at its default (kDefaultOutlineTolerancePx).
std::string describeChoice(const Scene& scene, const AutoChoice& choice, double tolerance);

}  // namespace facet
