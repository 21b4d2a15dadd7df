// SPDX-License-Identifier: MIT
#include "meshes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/auto_method.hpp"
#include "facet/gltf.hpp"
#include "facet_oracle/error_metrics.hpp"
#include "facet_oracle/reference_renderer.hpp"

namespace facet::study {

namespace {

struct MeshCase {
  std::string name;
  Scene scene;
};

Light pointLightAt(const glm::vec3& position) {
  Light light;
  light.ambient = light.diffuse = light.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  light.position = glm::vec4(position, 1.0f);
  return light;
}

// A procedural shape given as a plain mesh: no ladder, no analytic surface.
Object asMesh(const Shape& shape, const Material& material, const glm::mat4& model) {
  Object object;
  object.name = std::string(toString(shape.kind)) + " mesh";
  object.shape = shape;
  object.mesh = buildMesh(shape);
  object.shape.kind = ShapeKind::Mesh;
  object.material = material;
  object.model = model;
  return object;
}

std::vector<MeshCase> meshCases(const std::filesystem::path& models) {
  std::vector<MeshCase> cases;
  for (const char* model : {"Box/Box.glb", "BoxVertexColors/BoxVertexColors.glb",
                            "OrientationTest/OrientationTest.glb"}) {
    const std::filesystem::path path = models / model;
    if (!std::filesystem::exists(path)) {
      std::fprintf(stderr, "facet_study: %s not found; left out of the mesh cases\n",
                   path.string().c_str());
      continue;
    }
    cases.push_back({std::filesystem::path(model).stem().string(), loadGltf(path).scene});
  }
  {
    Scene s;
    s.camera.position = {1.0f, 1.5f, 4.0f};
    s.lights.push_back(pointLightAt({3.0f, 3.0f, 3.0f}));
    Shape teapot;
    teapot.kind = ShapeKind::Teapot;
    teapot.level = 6;
    s.objects.push_back(
        asMesh(teapot, studyMaterial(40.0f),
               glm::scale(glm::translate(glm::mat4(1.0f), {0.0f, -0.6f, 0.0f}), glm::vec3(0.5f))));
    cases.push_back({"teapot mesh (level 6)", s});
  }
  {
    Scene s;
    s.camera.position = {0.0f, 1.5f, 3.5f};
    s.lights.push_back(pointLightAt({2.0f, 3.0f, 2.0f}));
    Shape torus;
    torus.kind = ShapeKind::Torus;
    torus.majorRadius = 1.0f;
    torus.minorRadius = 0.35f;
    torus.majorSegments = 32;
    torus.minorSegments = 16;
    s.objects.push_back(asMesh(torus, studyMaterial(80.0f), glm::mat4(1.0f)));
    cases.push_back({"torus mesh (32 x 16)", s});
  }
  {
    Scene s;
    s.camera.position = {0.0f, 0.0f, 3.0f};
    s.lights.push_back(pointLightAt({2.0f, 2.0f, 1.0f}));
    Shape sphere;
    sphere.kind = ShapeKind::Sphere;
    sphere.radius = 1.0f;
    sphere.segments = 24;
    sphere.rings = 12;
    s.objects.push_back(asMesh(sphere, studyMaterial(100.0f), glm::mat4(1.0f)));
    cases.push_back({"sphere mesh (24 segments)", s});
  }
  for (MeshCase& c : cases) {
    c.scene.background = kBackground;
    validateScene(c.scene, "facet_study mesh case " + c.name);
  }
  return cases;
}

double medianFrameMs(Renderer& renderer, const Scene& scene, const RenderSettings& settings,
                     int frames) {
  std::vector<double> ms;
  for (int f = 0; f < frames; ++f) {
    const auto start = Clock::now();
    renderer.renderOnly(scene, settings);
    ms.push_back(msSince(start));
  }
  return median(ms);
}

}  // namespace

MeshStudy meshSweep(Study& study, bool quick, const std::filesystem::path& models,
                    const std::filesystem::path& out) {
  MeshStudy result;
  std::ofstream csv(out / "meshes.csv");
  csv << "case,size,method,objects,triangles,ms,worst_object_p99,mean_object_p99,mean\n";
  std::ofstream autoCsv(out / "meshes_auto.csv");
  autoCsv << "case,size,tolerance,object,auto_method,predicted_p99,measured_p99,within,"
             "auto_ms,cheapest_method,cheapest_ms\n";
  Renderer& renderer = study.renderer;
  for (const MeshCase& c : meshCases(models)) {
    for (int size : quick ? std::vector<int>{96} : std::vector<int>{128, 256}) {
      RenderSettings settings;
      settings.width = settings.height = size;
      const oracle::ReferenceImage truth =
          oracle::renderReference(c.scene, size, size, ShadingMethod::Phong);
      const std::size_t objects = c.scene.objects.size();
      std::vector<std::vector<oracle::ObjectError>> uniform;
      std::vector<Scene> uniformScenes;
      for (ShadingMethod method : kMethods) {
        Scene s = c.scene;
        for (Object& object : s.objects) object.method = method;
        const Image image = renderer.render(s, settings);
        const std::uint64_t triangles = renderer.lastFrameStats().triangles;
        renderer.renderOnly(s, settings);
        const double ms = medianFrameMs(renderer, s, settings, study.frames);
        uniform.push_back(oracle::objectErrors(image, truth, objects));
        double worst = -1.0, sumP99 = 0.0, sumMean = 0.0;
        int counted = 0;
        for (const oracle::ObjectError& e : uniform.back()) {
          if (e.p99 < 0.0) continue;
          worst = std::max(worst, e.p99);
          sumP99 += e.p99;
          sumMean += e.mean;
          ++counted;
        }
        char row[512];
        std::snprintf(row, sizeof row, "%s,%d,%s,%zu,%llu,%.4f,%.2f,%.3f,%.4f\n", c.name.c_str(),
                      size, toString(method), objects, static_cast<unsigned long long>(triangles),
                      ms, worst, counted ? sumP99 / counted : -1.0,
                      counted ? sumMean / counted : -1.0);
        csv << row;
        uniformScenes.push_back(std::move(s));
      }
      for (double e : {2.0, 4.0, 8.0, 16.0}) {
        Scene chosen = c.scene;
        const auto choices = chooseAutomatically(chosen, size, size, {e, kOutlineIgnored});
        applyChoices(chosen, choices);
        const std::vector<oracle::ObjectError> measured =
            oracle::objectErrors(renderer.render(chosen, settings), truth, objects);
        // The cheapest single method within E on every object (Phong is the truth, so one is).
        std::optional<std::size_t> cheapest;
        for (std::size_t m = 0; m < 3 && !cheapest; ++m) {
          const auto& q = uniform[m];
          if (std::all_of(q.begin(), q.end(),
                          [&](const oracle::ObjectError& v) { return v.p99 <= e; }))
            cheapest = m;
        }
        double autoMs = 0.0, cheapestMs = 0.0;
        if (cheapest) {
          std::tie(autoMs, cheapestMs) =
              study.timeScenes(chosen, settings, uniformScenes[*cheapest], settings, 3);
          result.autoTotal += autoMs;
          result.cheapestTotal += cheapestMs;
        }
        for (const AutoChoice& choice : choices) {
          const double p99 = measured[choice.object].p99;
          if (p99 < 0.0) continue;
          ++result.cases;
          result.withinE += p99 <= e;
          char row[512];
          std::snprintf(row, sizeof row, "%s,%d,%g,%s,%s,%.2f,%.2f,%d,%.4f,%s,%.4f\n",
                        c.name.c_str(), size, e, c.scene.objects[choice.object].name.c_str(),
                        toString(choice.method), choice.predictedError, p99, p99 <= e ? 1 : 0,
                        autoMs, cheapest ? toString(kMethods[*cheapest]) : "", cheapestMs);
          autoCsv << row;
        }
      }
    }
    std::fprintf(stderr, "facet_study: mesh case %s done\n", c.name.c_str());
  }
  return result;
}

}  // namespace facet::study
