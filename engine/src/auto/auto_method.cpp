// The automatic method and tessellation choice as users see it (facet/auto_method.hpp): the
// choice by the compiled-in model, putting it into the scene, and the line that describes it.
#include "facet/auto_method.hpp"

#include <cmath>
#include <cstdio>

#include "auto/auto_candidates.hpp"
#include "auto/auto_model.hpp"
#include "auto/tessellation_ladder.hpp"

namespace facet {

std::vector<AutoChoice> chooseAutomatically(const Scene& scene, int width, int height,
                                            double tolerance) {
  return chooseAutomatically(scene, width, height,
                             AutoTolerances{tolerance, kDefaultOutlineTolerancePx});
}

std::vector<AutoChoice> chooseAutomatically(const Scene& scene, int width, int height,
                                            const AutoTolerances& tolerances) {
  return chooseAutomatically(scene, width, height, tolerances, fittedAutoModel());
}

void applyChoices(Scene& scene, const std::vector<AutoChoice>& choices) {
  for (const AutoChoice& choice : choices) {
    Object& object = scene.objects.at(choice.object);
    object.method = choice.method;
    object.shape = choice.shape;
    object.mesh = choice.mesh;
  }
}

std::string describeChoice(const Scene& scene, const AutoChoice& choice,
                           const AutoTolerances& tolerances) {
  const Object& object = scene.objects.at(choice.object);
  const std::string name =
      object.name.empty() ? "object " + std::to_string(choice.object) : object.name;
  const bool interiorMet = choice.predictedError <= tolerances.interiorP99;
  char outline[128];
  if (std::isinf(tolerances.outlinePx)) {
    std::snprintf(outline, sizeof outline, "(ignored)");
  } else {
    std::snprintf(outline, sizeof outline, "%s %g", choice.meetsOutline ? "<=" : ">",
                  tolerances.outlinePx);
  }
  char line[640];
  std::snprintf(line, sizeof line,
                "%s: %s, %s (%llu triangles): predicted p99 %.2f/255 %s %g, z %.3g, %.2f ms; "
                "outline %.2f px (p99 %.2f) %s%s",
                name.c_str(), toString(choice.method), tessellationText(choice.shape).c_str(),
                static_cast<unsigned long long>(choice.triangles), choice.predictedError,
                interiorMet ? "<=" : ">", tolerances.interiorP99, choice.errorIndex,
                choice.predictedMs, choice.predictedOutlinePx, choice.predictedOutlineP99Px,
                outline,
                choice.meetsTolerance ? "" : " (nothing predicted within both; the most accurate)");
  return line;
}

std::string describeChoice(const Scene& scene, const AutoChoice& choice, double tolerance) {
  return describeChoice(scene, choice, AutoTolerances{tolerance, kDefaultOutlineTolerancePx});
}

}  // namespace facet
