// SPDX-License-Identifier: MIT
#include "sweeps.hpp"

#include <cstdio>
#include <string>

#include "outputs.hpp"

namespace facet::study {

namespace {

// A case of the training grid: its size, and the lecture's light for the sphere's near light.
Case trainingCase(const std::string& scene, LightPlacement light, double shininess, bool quick) {
  Case c;
  c.scene = scene;
  c.light = light;
  c.shininess = shininess;
  c.size = quick ? 96 : 256;
  c.lectureLight = scene == "sphere" && light == LightPlacement::PointNear;
  return c;
}

}  // namespace

std::vector<Point> trainingSweep(Study& study, bool quick, Clock::time_point studyStart) {
  const std::vector<double> trainShininess =
      quick ? std::vector<double>{10, 160} : std::vector<double>{2, 10, 40, 160, 500};
  std::vector<Point> train;
  for (const std::string scene : kScenes) {
    for (LightPlacement light : kPlacements) {
      for (double shininess : trainShininess) {
        const Case c = trainingCase(scene, light, shininess, quick);
        for (const Shape& shape : studyLadder(scene, quick)) {
          for (ShadingMethod method : kMethods)
            train.push_back(study.measure("train", c, shape, method, true));
        }
      }
    }
    std::fprintf(stderr, "facet_study: %s swept (%zu points, %.0f s)\n", scene.c_str(),
                 train.size(), msSince(studyStart) / 1000.0);
  }
  return train;
}

std::vector<Point> sizeSweep(Study& study, bool quick, const std::filesystem::path& out) {
  std::vector<Point> sizes;
  {
    Case c;
    c.scene = "sphere";
    c.lectureLight = true;
    c.shininess = 100.0;
    for (int size : quick ? std::vector<int>{64, 128} : std::vector<int>{128, 512}) {
      c.size = size;
      for (const Shape& shape : studyLadder("sphere", quick)) {
        for (ShadingMethod method : kMethods) {
          Image image;
          sizes.push_back(study.measure("size", c, shape, method, true, &image));
          if (size == 512 &&
              (shape.segments == 12 || shape.segments == 24 || shape.segments == 64)) {
            // Crop around the true highlight.
            const auto& truth = study.truth(c, buildScene(c, shape, study.mesh(shape)));
            std::size_t best = 0;
            for (std::size_t p = 0; p < truth.color.size(); ++p) {
              if (truth.objectId[p] == 0 && truth.color[p].b > truth.color[best].b) best = p;
            }
            const int cx = static_cast<int>(best % 512), cy = static_cast<int>(best / 512);
            writeCrop(
                out / "crops" /
                    (std::string(toString(method)) + "-" + std::to_string(shape.segments) + ".png"),
                image, cx, cy, 128, 128);
            if (method == ShadingMethod::Flat && shape.segments == 12) {
              writeCrop(out / "crops" / "truth.png", truthImage(truth), cx, cy, 128, 128);
            }
          }
        }
      }
    }
  }
  return sizes;
}

std::vector<Point> stabilityMap(Study& study, bool quick) {
  std::vector<Point> map;
  {
    const std::vector<double> shininess =
        quick ? std::vector<double>{4, 64} : std::vector<double>{1, 4, 16, 64, 256, 1024};
    const std::vector<double> distances =
        quick ? std::vector<double>{2, 0} : std::vector<double>{1.5, 2, 3, 5, 10, 30, 0};
    for (double distance : distances) {
      for (double s : shininess) {
        Case c;
        c.scene = "sphere";
        c.size = 128;
        c.shininess = s;
        c.light = distance > 0.0 ? LightPlacement::PointNear : LightPlacement::Directional;
        c.lightDistance = distance;
        for (const Shape& shape : studyLadder("sphere", quick)) {
          for (ShadingMethod method : kMethods)
            map.push_back(study.measure("map", c, shape, method, false));
        }
      }
    }
  }
  return map;
}

std::vector<Point> samplesSweep(Study& study, bool quick) {
  std::vector<Point> points;
  for (const std::string scene : {"sphere", "torus", "teapot"}) {
    Case c;
    c.scene = scene;
    c.size = quick ? 64 : 256;
    c.shininess = scene == "sphere" ? 100.0 : 40.0;
    c.lectureLight = scene == "sphere";
    Variant variant;
    variant.edgeSupersampling = quick ? 4 : 8;
    for (const Shape& shape : studyLadder(scene, quick)) {
      for (ShadingMethod method : kMethods) {
        for (int samples : {1, 4}) {
          variant.samples = samples;
          points.push_back(study.measure("samples", c, shape, method, true, nullptr, variant));
        }
      }
    }
  }
  return points;
}

std::vector<Point> clampSweep(Study& study, bool quick) {
  std::vector<Point> points;
  Variant vertex;
  vertex.clamp = GouraudClamp::Vertex;
  for (const std::string scene : kScenes) {
    for (LightPlacement light : kPlacements) {
      for (double shininess : quick ? std::vector<double>{10} : std::vector<double>{10, 160}) {
        const Case c = trainingCase(scene, light, shininess, quick);
        for (const Shape& shape : studyLadder(scene, quick))
          points.push_back(
              study.measure("clamp", c, shape, ShadingMethod::Gouraud, true, nullptr, vertex));
      }
    }
  }
  // The lecture sphere at 512 x 512, as in the size sweep (the first panel of the charts).
  Case lecture;
  lecture.scene = "sphere";
  lecture.lectureLight = true;
  lecture.shininess = 100.0;
  lecture.size = quick ? 128 : 512;
  for (const Shape& shape : studyLadder("sphere", quick))
    points.push_back(
        study.measure("clamp", lecture, shape, ShadingMethod::Gouraud, true, nullptr, vertex));
  return points;
}

}  // namespace facet::study
