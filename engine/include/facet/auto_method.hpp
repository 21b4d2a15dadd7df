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
// and covered pixels. The fitted model is in fitted_model.inc, written by the study.
//
// The outline is a second figure: the interior p99 excludes the silhouette, so a coarse sphere can
// meet E while its polygonal outline lies pixels inside the true circle. Each candidate also gets
// a geometric estimate of how far its projected outline lies from the true one, in pixels
// (AutoFeatures::outlinePx; it depends on the tessellation, not on the method), and the choice
// keeps it within a second tolerance (AutoTolerances::outlinePx, `--outline-tolerance`).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "facet/mesh.hpp"
#include "facet/scene.hpp"

namespace facet {

// One object in one view. The model reads the estimate, the triangles and the covered pixels;
// the turns, the sharpness and the sizes describe the configuration (the study records them, and
// the shininess is where the highlight shows).
struct AutoFeatures {
  double normalTurn = 0.0;  // radians the surface normal turns along one mesh edge (p99)
  double lightTurn = 0.0;   // radians the direction to the nearest point light turns along one edge
  double viewTurn = 0.0;    // the same for the direction to the eye (0 for orthographic views)
  double shininess = 0.0;   // the material's, where it has specular; else 0
  double spotSharpness = 0.0;   // the sharpest spot cone lighting the object (0: none)
  double screenRadiusPx = 0.0;  // the bounding sphere's radius on screen
  double edgePx = 0.0;          // a typical (p95) mesh edge on screen
  double coveredPixels = 0.0;   // pi * screenRadiusPx^2, clipped to the image
  std::uint64_t triangles = 0;
  ShapeKind kind = ShapeKind::Mesh;
  // The estimate (see the top of this file), by ShadingMethod: p99 in 1/255 over the interior of
  // this tessellation in this view, and how many interior pixels it saw.
  std::array<double, 3> estimatedP99{};
  long estimatedInterior = 0;
  // How far the projected polygonal outline lies from the true surface's, in pixels: the largest
  // gap and the 99th percentile along the outline (a geometric estimate from the tessellation and
  // the size on screen; 0 for planes, cubes and meshes, which have no truer outline).
  double outlinePx = 0.0;
  double outlineP99Px = 0.0;
};

inline constexpr double kDefaultOutlineTolerancePx = 0.5;
// The two tolerances of the automatic choice.
struct AutoTolerances {
  double interiorP99 = 4.0;                       // E: the interior p99 in 1/255 (`--tolerance`)
  double outlinePx = kDefaultOutlineTolerancePx;  // the outline's largest gap, pixels
};
// An outline tolerance that every candidate meets (the choice before the outline was modelled).
inline constexpr double kOutlineIgnored = std::numeric_limits<double>::infinity();

// The spot cone's edge treated as a lobe of this sharpness (a spot exponent counts as itself).
inline constexpr double kSpotEdgeSharpness = 30.0;

AutoFeatures measureFeatures(const Scene& scene, const Object& object, const Mesh& mesh, int width,
                             int height);

// The tessellations the choice considers for a shape, coarse to fine (the grid the study sweeps).
// Empty for shapes without a tessellation parameter (cube, mesh): only the method is chosen.
std::vector<Shape> tessellationLadder(const Shape& shape);
// The tessellations the automatic choice considers, coarse to fine: every swept rung and, between
// them, steps of about 8% in segments (divisions, level; rounded), so that the choice is not held
// to the sweep's 1.5x rungs. Empty where tessellationLadder is.
std::vector<Shape> autoTessellationCandidates(const Shape& shape);
// The ladder parameter of a shape as text, e.g. "segments 32", "level 6".
std::string tessellationText(const Shape& shape);

struct AutoModel {
  // Step function of z = 1 + the estimate: error[i] applies for z <= zUpper[i] (ascending);
  // beyond the last, the last.
  struct ErrorTable {
    std::vector<double> zUpper;
    std::vector<double> error;
    double lookup(double z) const;
  };
  struct Cost {
    double base = 0.0;         // ms
    double perTriangle = 0.0;  // ms
    double perPixel = 0.0;     // ms per covered pixel
  };
  struct Method {
    // By shape kind name ("sphere", "torus", "plane", "teapot"); "any" for every other kind.
    std::map<std::string, ErrorTable> tables;
    Cost cost;
  };
  Method methods[3];  // indexed by ShadingMethod
  // The calibrated margin: errors are looked up at zMargin * z (>= 1), so that a choice keeps a
  // margin below E (fitted with the tables; 1 in models without one).
  double zMargin = 1.0;
  // Whether the choice may take tessellations between the swept rungs (fitted: the study keeps
  // whichever candidate set costs less on its training scenes at the same accuracy).
  bool betweenRungs = true;
  std::string source;  // where the model came from

  // z = 1 + the estimated p99 of `method` (AutoFeatures::estimatedP99).
  double errorIndex(ShadingMethod method, const AutoFeatures& features) const;
  double predictError(ShadingMethod method, const AutoFeatures& features) const;
  double predictMs(ShadingMethod method, const AutoFeatures& features) const;
};

// The model fitted by the study and compiled in (engine/src/auto/fitted_model.inc).
const AutoModel& fittedAutoModel();
// JSON round trip (the study writes docs/study/auto_model.json). Throws InputError naming
// `source` and the field on a malformed model.
AutoModel parseAutoModel(const std::string& json, const std::string& source);
std::string toJson(const AutoModel& model);

struct AutoChoice {
  std::size_t object = 0;
  ShadingMethod method = ShadingMethod::Phong;
  Shape shape;                       // the chosen tessellation (the object's own if no ladder)
  std::shared_ptr<const Mesh> mesh;  // built for `shape`
  AutoFeatures features;
  double predictedError = 0.0;  // in 1/255 (p99 over the interior)
  double predictedMs = 0.0;
  // false: nothing was predicted within both tolerances; the most accurate is used (see
  // chooseAmong)
  bool meetsTolerance = false;
  double errorIndex = 0.0;  // the model's z for this choice
  // The predicted outline gap (features.outlinePx, features.outlineP99Px), in pixels.
  double predictedOutlinePx = 0.0;
  double predictedOutlineP99Px = 0.0;
  bool meetsOutline = false;  // predictedOutlinePx <= the outline tolerance
};

// One tessellation of an object with its features in the view.
struct AutoCandidate {
  Shape shape;
  std::shared_ptr<const Mesh> mesh;
  AutoFeatures features;
  bool swept = false;  // one of tessellationLadder's rungs (or the object's own mesh)
};
// The candidates of one object, coarse to fine (all of autoTessellationCandidates, or the object's
// own mesh), measured in the view.
std::vector<AutoCandidate> autoCandidates(const Scene& scene, std::size_t object, int width,
                                          int height);
// The rule itself: the candidate x method with the least predicted ms among those predicted within
// both tolerances (interior p99 <= tolerances.interiorP99, outline <= tolerances.outlinePx); if
// none, the most accurate: among the candidates within the outline tolerance the one of least
// predicted p99, or, where no candidate is, the one of least outline gap (then least p99).
AutoChoice chooseAmong(std::size_t object, const std::vector<AutoCandidate>& candidates,
                       const AutoTolerances& tolerances, const AutoModel& model);
// The same with the outline tolerance at its default (kDefaultOutlineTolerancePx).
AutoChoice chooseAmong(std::size_t object, const std::vector<AutoCandidate>& candidates,
                       double tolerance, const AutoModel& model);

// One choice per object with a mesh. Throws InputError for a tolerance that is not positive
// (the outline's may be kOutlineIgnored).
// The same as chooseAmong over autoCandidates, but stops measuring finer candidates once every
// method's predicted cost exceeds the best found (the cost grows with triangles).
std::vector<AutoChoice> chooseAutomatically(const Scene& scene, int width, int height,
                                            const AutoTolerances& tolerances,
                                            const AutoModel& model = fittedAutoModel());
// The same with the outline tolerance at its default (kDefaultOutlineTolerancePx).
std::vector<AutoChoice> chooseAutomatically(const Scene& scene, int width, int height,
                                            double tolerance,
                                            const AutoModel& model = fittedAutoModel());
// Sets each chosen object's method, shape and mesh.
void applyChoices(Scene& scene, const std::vector<AutoChoice>& choices);
// One line, e.g. `sphere: phong, segments 66 (4356 triangles): predicted p99 3.00/255 <= 16, z 3,
// 1.90 ms; outline 0.49 px (p99 0.49) <= 0.5`.
std::string describeChoice(const Scene& scene, const AutoChoice& choice,
                           const AutoTolerances& tolerances);
// The same with the outline tolerance at its default (kDefaultOutlineTolerancePx).
std::string describeChoice(const Scene& scene, const AutoChoice& choice, double tolerance);

}  // namespace facet
