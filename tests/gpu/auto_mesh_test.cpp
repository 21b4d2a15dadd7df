// SPDX-License-Identifier: MIT
// `--method auto` on meshes, on the device: a mesh's truth is Phong on that mesh at the same size
// (the oracle's CPU reference renders it), and the choice must keep the measured p99 within E in
// at least 95% of the cases, on meshes the model was never fitted to: the untextured glTF sample
// models (Box, BoxVertexColors, OrientationTest) and the teapot and a torus given as plain
// meshes. Prints, per case, the time of the chosen methods against the cheapest single method
// that meets E (median of renderOnly frames after warm-up, the two timed in alternation, as the
// study times them); docs/STUDY.md quotes the figures.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/auto_method.hpp"
#include "facet/gltf.hpp"
#include "facet_oracle/error_metrics.hpp"
#include "facet_oracle/reference_renderer.hpp"
#include "gpu_test.hpp"
#include "test_scenes.hpp"

namespace facet::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const glm::vec4 kNoBackground{0.0f, 0.0f, 0.0f, 0.0f};

// Per object, the p99 over its pixels 2 or more pixels from its outline (and from depth ties) of
// the largest per-channel 8-bit difference from the reference; -1 where it has none.
std::vector<double> objectP99(const Image& image, const oracle::ReferenceImage& truth,
                              std::size_t objects) {
  std::vector<double> p99;
  for (const oracle::ObjectError& e : oracle::objectErrors(image, truth, objects))
    p99.push_back(e.p99);
  return p99;
}

struct MeshCase {
  std::string name;
  Scene scene;
};

Scene asMeshes(Scene scene) {
  for (Object& object : scene.objects) object.shape.kind = ShapeKind::Mesh;
  return scene;
}

std::vector<MeshCase> heldOutMeshes() {
  std::vector<MeshCase> cases;
  for (const char* model : {"Box/Box.glb", "BoxVertexColors/BoxVertexColors.glb",
                            "OrientationTest/OrientationTest.glb"}) {
    const fs::path path = fs::path(FACET_SOURCE_DIR) / "tests/data/gltf/sample-models" / model;
    cases.push_back({fs::path(model).stem().string(), loadGltf(path).scene});
  }
  {
    Scene s;
    s.camera.position = {1.0f, 1.5f, 4.0f};
    s.lights.push_back(pointLight({3.0f, 3.0f, 3.0f}));
    Material m = lectureMaterial();
    m.shininess = 40.0f;
    s.objects.push_back(teapotObject(6, m,
                                     glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -0.6f, 0.0f)) *
                                         glm::scale(glm::mat4(1.0f), glm::vec3(0.5f))));
    cases.push_back({"teapot mesh", asMeshes(s)});
  }
  {
    Scene s;
    s.camera.position = {0.0f, 1.5f, 3.5f};
    s.lights.push_back(pointLight({2.0f, 3.0f, 2.0f}));
    Material m = lectureMaterial();
    m.shininess = 80.0f;
    s.objects.push_back(torusObject(1.0f, 0.35f, 32, 16, m));
    cases.push_back({"torus mesh", asMeshes(s)});
  }
  for (MeshCase& c : cases) c.scene.background = kNoBackground;
  return cases;
}

double medianMs(Renderer& renderer, const Scene& scene, const RenderSettings& settings,
                int frames) {
  std::vector<double> ms;
  for (int f = 0; f < frames; ++f) {
    const auto start = Clock::now();
    renderer.renderOnly(scene, settings);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// Times two scenes in alternation, after a warm-up of both: the median ms of each.
std::pair<double, double> timePair(Renderer& renderer, const Scene& a, const Scene& b, int size) {
  RenderSettings settings;
  settings.width = settings.height = size;
  renderer.renderOnly(a, settings);
  renderer.renderOnly(b, settings);
  std::vector<double> ta, tb;
  for (int round = 0; round < 3; ++round) {
    ta.push_back(medianMs(renderer, a, settings, 5));
    tb.push_back(medianMs(renderer, b, settings, 5));
  }
  std::sort(ta.begin(), ta.end());
  std::sort(tb.begin(), tb.end());
  return {ta[1], tb[1]};
}

using AutoMesh = GpuTest;

TEST_F(AutoMesh, TheChoiceKeepsItsToleranceAgainstPhongOnTheMesh) {
  int cases = 0, within = 0;
  double autoTotal = 0.0, cheapestTotal = 0.0;
  for (const MeshCase& c : heldOutMeshes()) {
    for (int size : {128, 256}) {
      const oracle::ReferenceImage truth =
          oracle::renderReference(c.scene, size, size, ShadingMethod::Phong);
      // Each single method over the whole scene: its per-object p99 (for the cheapest within E).
      std::vector<std::vector<double>> uniform;
      for (ShadingMethod method : kAllMethods) {
        Scene s = c.scene;
        for (Object& object : s.objects) object.method = method;
        uniform.push_back(objectP99(render(s, size, size), truth, s.objects.size()));
      }
      for (double e : {2.0, 4.0, 8.0, 16.0}) {
        Scene chosen = c.scene;
        const auto choices = chooseAutomatically(chosen, size, size, {e, kOutlineIgnored});
        applyChoices(chosen, choices);
        const std::vector<double> p99 =
            objectP99(render(chosen, size, size), truth, chosen.objects.size());
        for (const AutoChoice& choice : choices) {
          const double measured = p99[choice.object];
          if (measured < 0.0) continue;
          ++cases;
          within += measured <= e;
          if (measured > e) {
            std::printf("auto mesh: over E: %s at %d, E %g: %s: measured %.0f\n", c.name.c_str(),
                        size, e, describeChoice(chosen, choice, e).c_str(), measured);
          }
        }
        // The cheapest single method within E on every object (Phong is the truth, so one is).
        std::optional<ShadingMethod> cheapest;
        for (std::size_t m = 0; m < 3 && !cheapest; ++m) {
          const auto& q = uniform[m];
          if (std::all_of(q.begin(), q.end(), [&](double v) { return v <= e; }))
            cheapest = kAllMethods[m];
        }
        if (!cheapest) continue;
        Scene reference = c.scene;
        for (Object& object : reference.objects) object.method = *cheapest;
        const auto [autoMs, cheapestMs] = timePair(renderer(), chosen, reference, size);
        autoTotal += autoMs;
        cheapestTotal += cheapestMs;
        std::string methods;
        for (const AutoChoice& choice : choices)
          methods += std::string(methods.empty() ? "" : ",") + toString(choice.method);
        std::printf("auto mesh: %s at %d, E %g: auto %s %.3f ms, cheapest within E %s %.3f ms\n",
                    c.name.c_str(), size, e, methods.c_str(), autoMs, toString(*cheapest),
                    cheapestMs);
      }
    }
  }
  std::printf(
      "auto mesh: %d/%d object cases within E; auto %.2f ms in all against %.2f ms for "
      "the cheapest single method within E (ratio %.3f)\n",
      within, cases, autoTotal, cheapestTotal, autoTotal / cheapestTotal);
  EXPECT_GE(cases, 60);  // objects too small for an interior at 128 are left out
  EXPECT_GE(within, 0.95 * cases);
}

}  // namespace
}  // namespace facet::test
