// facet_study: the speed / accuracy study (docs/STUDY.md). Sweeps scenes x methods x tessellation
// x image size x shininess x light placement, and for each configuration measures the median ms
// per frame (after warm-up; pipeline creation apart) and the error against the true surface (the
// oracle's analytic ray cast). Then the stability map, the fit of the automatic method's model,
// and its proof on held-out scenes. Writes CSV and JSON of every point into --out.
//
// usage: facet_study --out DIR [--model-source FILE] [--peer FILE] [--quick] [--frames N]
//                    [--heldout-seed N]
//        facet_study --out DIR --outline-cases SCENE.json [--outline-size N]
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "auto/auto_candidates.hpp"
#include "auto/auto_features.hpp"
#include "auto/auto_model.hpp"
#include "auto/tessellation_ladder.hpp"
#include "command_line.hpp"
#include "exit_codes.hpp"
#include "facet/auto_method.hpp"
#include "facet/errors.hpp"
#include "facet/image.hpp"
#include "facet/renderer.hpp"
#include "facet/scene.hpp"
#include "facet/scene_loader.hpp"
#include "facet_oracle/error_metrics.hpp"
#include "facet_oracle/ray_caster.hpp"
#include "outline_measure.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;
using facet::ShadingMethod;

constexpr ShadingMethod kMethods[] = {ShadingMethod::Flat, ShadingMethod::Gouraud,
                                      ShadingMethod::Phong};
const glm::vec4 kBackground{0.0f, 0.0f, 0.0f, 0.0f};  // alpha 0: uncovered pixels are known

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// ---- Scenes -----------------------------------------------------------------------------

enum class LightPlacement { PointNear, PointFar, Directional, Spot };
const char* toString(LightPlacement p) {
  switch (p) {
    case LightPlacement::PointNear:
      return "point-near";
    case LightPlacement::PointFar:
      return "point-far";
    case LightPlacement::Directional:
      return "directional";
    case LightPlacement::Spot:
      return "spot";
  }
  return "?";
}
constexpr LightPlacement kPlacements[] = {LightPlacement::PointNear, LightPlacement::PointFar,
                                          LightPlacement::Directional, LightPlacement::Spot};

// One scene of the study: a single object (its shape, placement, material) under one light.
struct Case {
  std::string scene;  // sphere | torus | plane | teapot
  LightPlacement light = LightPlacement::PointNear;
  double lightDistance = 0.0;  // 0: the placement's default
  glm::dvec3 lightDirection{0.45, 0.55, 0.7};
  double shininess = 100.0;
  int size = 256;
  glm::dvec3 offset{0.0};       // object moved by this (held-out placements)
  double scale = 1.0;           // and scaled
  double cameraDistance = 0.0;  // 0: the scene's default
  bool lectureLight = false;    // the lecture's camera-attached light at (2, 2, 1)
};

facet::Material studyMaterial(float shininess) {
  facet::Material m;
  m.ambient = {0.1f, 0.1f, 0.1f, 1.0f};
  m.diffuse = {0.8f, 0.3f, 0.2f, 1.0f};
  m.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  m.shininess = shininess;
  return m;
}

facet::Shape baseShape(const std::string& scene) {
  facet::Shape shape;
  if (scene == "sphere") {
    shape.kind = facet::ShapeKind::Sphere;
  } else if (scene == "torus") {
    shape.kind = facet::ShapeKind::Torus;
    shape.majorRadius = 1.0f;
    shape.minorRadius = 0.4f;
  } else if (scene == "plane") {
    shape.kind = facet::ShapeKind::Plane;
    shape.size = 3.0f;
  } else {
    shape.kind = facet::ShapeKind::Teapot;
  }
  return shape;
}

// The scene of a case with the object at the given tessellation (mesh built by the caller).
facet::Scene buildScene(const Case& c, const facet::Shape& shape,
                        std::shared_ptr<const facet::Mesh> mesh) {
  facet::Scene scene;
  scene.background = kBackground;
  facet::Object object;
  object.name = c.scene;
  object.shape = shape;
  object.mesh = std::move(mesh);
  object.material = studyMaterial(static_cast<float>(c.shininess));
  glm::mat4 model(1.0f);
  float distance = 3.0f;
  glm::vec3 eyeDirection{0.0f, 0.0f, 1.0f};
  if (c.scene == "torus") {
    model = glm::rotate(model, glm::radians(55.0f), glm::vec3(1, 0, 0));
    distance = 3.6f;
  } else if (c.scene == "plane") {
    eyeDirection = glm::normalize(glm::vec3(0.0f, 0.62f, 0.78f));
    distance = 3.6f;
  } else if (c.scene == "teapot") {
    model = glm::scale(glm::translate(model, glm::vec3(0.0f, -0.75f, 0.0f)), glm::vec3(0.5f));
    eyeDirection = glm::normalize(glm::vec3(0.0f, 0.25f, 1.0f));
    distance = 4.2f;
  }
  if (c.cameraDistance > 0.0) distance = static_cast<float>(c.cameraDistance);
  object.model = glm::translate(glm::mat4(1.0f), glm::vec3(c.offset)) *
                 glm::scale(glm::mat4(1.0f), glm::vec3(static_cast<float>(c.scale))) * model;
  scene.camera.position = eyeDirection * distance;
  scene.camera.target = {0.0f, 0.0f, 0.0f};
  scene.objects.push_back(object);

  facet::Light light;
  light.ambient = light.diffuse = light.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  const glm::vec3 centre(c.offset);
  const glm::vec3 dir(glm::normalize(c.lightDirection));
  const float size = static_cast<float>(c.scale) * (c.scene == "plane" ? 1.5f : 1.0f);
  if (c.lectureLight) {
    light.position = {2.0f, 2.0f, 1.0f, 1.0f};
    light.attachment = facet::LightAttachment::Camera;
  } else {
    switch (c.light) {
      case LightPlacement::PointNear:
      case LightPlacement::PointFar: {
        const double d = c.lightDistance > 0.0
                             ? c.lightDistance
                             : (c.light == LightPlacement::PointNear ? 2.5 : 25.0);
        light.position = glm::vec4(centre + dir * static_cast<float>(d) * size, 1.0f);
        break;
      }
      case LightPlacement::Directional:
        light.position = glm::vec4(dir, 0.0f);
        break;
      case LightPlacement::Spot: {
        const double d = c.lightDistance > 0.0 ? c.lightDistance : 3.0;
        light.position = glm::vec4(centre + dir * static_cast<float>(d) * size, 1.0f);
        light.spotDirection = -dir;
        light.spotCutoffDegrees = 25.0f;
        light.spotExponent = 8.0f;
        break;
      }
    }
  }
  scene.lights.push_back(light);
  facet::validateScene(scene, "facet_study");
  return scene;
}

// ---- Measurement ------------------------------------------------------------------------

struct Point {
  std::string set;  // train | size | heldout | map | peer
  Case c;
  ShadingMethod method = ShadingMethod::Phong;
  facet::Shape shape;
  std::uint64_t triangles = 0;
  double ms = 0.0;          // median wall ms of renderOnly (record + submit + wait), after warm-up
  double gpuMs = 0.0;       // median submit-to-fence
  double pipelineMs = 0.0;  // pipeline creation paid by the first frame of this point
  facet::oracle::ErrorStats error;
  facet::AutoFeatures features;
  double z = 0.0;
  double peakTruth = 0.0, peakActual = 0.0;  // brightest blue over the object (highlight)
};

struct Study {
  facet::Renderer renderer;
  int frames = 7;
  std::map<std::string, facet::oracle::RayCastImage> truths;
  std::map<std::string, std::shared_ptr<const facet::Mesh>> meshes;
  std::map<std::string, facet::AutoFeatures> featureCache;
  double rayCastMs = 0.0;

  std::shared_ptr<const facet::Mesh> mesh(const facet::Shape& shape) {
    const std::string key =
        std::string(facet::toString(shape.kind)) + " " + facet::tessellationText(shape);
    auto& slot = meshes[key];
    if (!slot) slot = facet::buildMesh(shape);
    return slot;
  }

  static std::string caseKey(const Case& c) {
    char key[256];
    std::snprintf(key, sizeof key, "%s|%s|%g|%g,%g,%g|%g|%d|%g,%g,%g|%g|%g|%d", c.scene.c_str(),
                  toString(c.light), c.lightDistance, c.lightDirection.x, c.lightDirection.y,
                  c.lightDirection.z, c.shininess, c.size, c.offset.x, c.offset.y, c.offset.z,
                  c.scale, c.cameraDistance, c.lectureLight ? 1 : 0);
    return key;
  }

  // The model's features of one tessellation in one case (the same for every method).
  const facet::AutoFeatures& features(const Case& c, const facet::Scene& scene) {
    const std::string key = caseKey(c) + "|" + facet::tessellationText(scene.objects[0].shape);
    auto found = featureCache.find(key);
    if (found != featureCache.end()) return found->second;
    return featureCache[key] = facet::measureFeatures(scene, scene.objects[0],
                                                      *scene.objects[0].mesh, c.size, c.size);
  }

  const facet::oracle::RayCastImage& truth(const Case& c, const facet::Scene& scene) {
    const std::string key = caseKey(c);
    auto found = truths.find(key);
    if (found != truths.end()) return found->second;
    const auto start = Clock::now();
    auto& image = truths[key] = facet::oracle::rayCast(scene, c.size, c.size);
    rayCastMs += msSince(start);
    return image;
  }

  // The median ms per frame of two configurations of one case timed in alternation (`rounds`
  // rounds of `frames` frames each, after a warm-up of both), so that both see the same load on
  // the machine: the held-out comparison of auto against the cheapest swept configuration.
  std::pair<double, double> timePair(const Case& c, const facet::Shape& shapeA,
                                     ShadingMethod methodA, const facet::Shape& shapeB,
                                     ShadingMethod methodB, int rounds) {
    const facet::Scene a = buildScene(c, shapeA, mesh(shapeA));
    const facet::Scene b = buildScene(c, shapeB, mesh(shapeB));
    facet::RenderSettings settingsA;
    settingsA.width = settingsA.height = c.size;
    settingsA.method = methodA;
    facet::RenderSettings settingsB = settingsA;
    settingsB.method = methodB;
    renderer.renderOnly(a, settingsA);
    renderer.renderOnly(b, settingsB);
    std::vector<double> timesA, timesB;
    for (int round = 0; round < rounds; ++round) {
      for (int f = 0; f < frames; ++f) {
        const auto start = Clock::now();
        renderer.renderOnly(a, settingsA);
        timesA.push_back(msSince(start));
      }
      for (int f = 0; f < frames; ++f) {
        const auto start = Clock::now();
        renderer.renderOnly(b, settingsB);
        timesB.push_back(msSince(start));
      }
    }
    return {median(timesA), median(timesB)};
  }

  static double peakBlue(const facet::Image& image) {
    double peak = 0.0;
    for (std::size_t p = 0; p < image.bytes.size(); p += 4) {
      if (image.bytes[p + 3] != 0) peak = std::max(peak, double(image.bytes[p + 2]));
    }
    return peak;
  }

  Point measure(const std::string& set, const Case& c, const facet::Shape& shape,
                ShadingMethod method, bool timed, facet::Image* keep = nullptr) {
    const facet::Scene scene = buildScene(c, shape, mesh(shape));
    Point point;
    point.set = set;
    point.c = c;
    point.method = method;
    point.shape = shape;
    facet::RenderSettings settings;
    settings.width = settings.height = c.size;
    settings.method = method;
    const facet::Image image = renderer.render(scene, settings);
    point.pipelineMs = renderer.lastFrameStats().pipelineCreationMs;
    point.triangles = renderer.lastFrameStats().triangles;
    if (timed) {
      renderer.renderOnly(scene, settings);  // warm-up (the render above was the first)
      std::vector<double> wall, gpu;
      for (int f = 0; f < frames; ++f) {
        const auto start = Clock::now();
        const facet::FrameStats stats = renderer.renderOnly(scene, settings);
        wall.push_back(msSince(start));
        gpu.push_back(stats.gpuMs);
      }
      point.ms = median(wall);
      point.gpuMs = median(gpu);
    }
    const facet::oracle::RayCastImage& t = truth(c, scene);
    point.error = facet::oracle::measureError(image, t, kBackground, 0);
    point.features = features(c, scene);
    point.peakActual = peakBlue(image);
    for (std::size_t p = 0; p < t.color.size(); ++p) {
      if (t.objectId[p] == 0) point.peakTruth = std::max(point.peakTruth, t.color[p].b * 255.0);
    }
    if (keep) *keep = image;
    return point;
  }
};

// ---- Output -----------------------------------------------------------------------------

const char* kCsvHeader =
    "set,scene,light,light_distance,shininess,size,offset_x,scale,camera_distance,method,"
    "tessellation,triangles,ms,gpu_ms,pipeline_ms,mean,rmse,p99,max,share_over_2,"
    "p99_r,p99_g,p99_b,interior_pixels,silhouette_pixels,coverage_mismatch,silhouette_mean,"
    "silhouette_p99,silhouette_share_over_2,normal_turn,light_turn,view_turn,spot_sharpness,"
    "screen_radius_px,edge_px,estimate,z,peak_truth,peak_actual";

std::string csvRow(const Point& p) {
  char row[1024];
  const auto& e = p.error;
  const auto& f = p.features;
  std::snprintf(
      row, sizeof row,
      "%s,%s,%s,%g,%g,%d,%g,%g,%g,%s,%s,%llu,%.4f,%.4f,%.2f,%.4f,%.4f,%.2f,%.2f,%.5f,"
      "%.2f,%.2f,%.2f,%ld,%ld,%ld,%.4f,%.2f,%.5f,%.6g,%.6g,%.6g,%g,%.2f,%.4f,%.2f,%.6g,%.2f,"
      "%.0f",
      p.set.c_str(), p.c.scene.c_str(), p.c.lectureLight ? "lecture" : toString(p.c.light),
      p.c.lightDistance, p.c.shininess, p.c.size, p.c.offset.x, p.c.scale, p.c.cameraDistance,
      facet::toString(p.method), facet::tessellationText(p.shape).c_str(),
      static_cast<unsigned long long>(p.triangles), p.ms, p.gpuMs, p.pipelineMs, e.mean, e.rmse,
      e.p99, e.max, e.shareOver2, e.channelP99[0], e.channelP99[1], e.channelP99[2],
      e.interiorPixels, e.silhouettePixels, e.coverageMismatch, e.silhouetteMean, e.silhouetteP99,
      e.silhouetteShareOver2, f.normalTurn, f.lightTurn, f.viewTurn, f.spotSharpness,
      f.screenRadiusPx, f.edgePx, f.estimatedP99[static_cast<std::size_t>(p.method)], p.z,
      p.peakTruth, p.peakActual);
  return row;
}

void writeTable(const fs::path& dir, const std::string& name, const std::vector<Point>& points) {
  {
    std::ofstream csv(dir / (name + ".csv"));
    csv << kCsvHeader << '\n';
    for (const Point& p : points) csv << csvRow(p) << '\n';
  }
  // JSON: the same fields, compact: the column names once, then one array per point.
  std::ofstream json(dir / (name + ".json"));
  json << "{\"columns\": [";
  {
    std::stringstream header(kCsvHeader);
    std::size_t k = 0;
    for (std::string key; std::getline(header, key, ','); ++k)
      json << (k ? "," : "") << '"' << key << '"';
  }
  json << "],\n\"rows\": [\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::stringstream row(csvRow(points[i]));
    json << '[';
    std::size_t k = 0;
    for (std::string value; std::getline(row, value, ','); ++k) {
      const bool number =
          !value.empty() && value.find_first_not_of("0123456789.-+eE") == std::string::npos;
      json << (k ? "," : "");
      if (number) {
        json << value;
      } else {
        json << '"' << value << '"';
      }
    }
    json << (i + 1 < points.size() ? "],\n" : "]\n");
  }
  json << "]}\n";
}

// Writes the w x h crop of `image` centred at (cx, cy), clipped to the image.
void writeCrop(const fs::path& path, const facet::Image& image, int cx, int cy, int w, int h) {
  facet::Image crop;
  crop.width = w;
  crop.height = h;
  crop.format = facet::OutputFormat::Rgba8;
  crop.bytes.assign(static_cast<std::size_t>(w * h * 4), 0);
  const int x0 = std::clamp(cx - w / 2, 0, std::max(0, image.width - w));
  const int y0 = std::clamp(cy - h / 2, 0, std::max(0, image.height - h));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 4; ++c) {
        const std::size_t from =
            (static_cast<std::size_t>(y0 + y) * static_cast<std::size_t>(image.width) +
             static_cast<std::size_t>(x0 + x)) *
                4 +
            static_cast<std::size_t>(c);
        crop.bytes[static_cast<std::size_t>((y * w + x) * 4 + c)] =
            c == 3 ? 255 : image.bytes[from];
      }
    }
  }
  facet::writeImage(path, crop);
}

facet::Image truthImage(const facet::oracle::RayCastImage& truth) {
  facet::Image image;
  image.width = truth.width;
  image.height = truth.height;
  image.bytes.resize(static_cast<std::size_t>(truth.width * truth.height * 4));
  for (std::size_t p = 0; p < truth.color.size(); ++p) {
    for (int c = 0; c < 4; ++c) {
      image.bytes[p * 4 + static_cast<std::size_t>(c)] =
          static_cast<std::uint8_t>(std::lround(std::clamp(truth.color[p][c], 0.0, 1.0) * 255.0));
    }
  }
  return image;
}

// ---- The model fit ----------------------------------------------------------------------

// The error of each method as a conservative monotone step function of z = 1 + the estimate
// (facet::AutoModel::errorIndex), per shape kind (and "any" over all kinds): per bin of log10 z
// (16 per decade), the given quantile of the measured p99s; then the running maximum, so that a
// larger estimate never predicts a smaller error; empty bins take the next bin's value.
// Cost: least squares of ms on (1, triangles, covered pixels), dropping negative coefficients.
constexpr double kBinsPerDecade = 16.0;

facet::AutoModel::ErrorTable fitTable(const std::vector<std::pair<double, double>>& zError,
                                      double quantile) {
  facet::AutoModel::ErrorTable table;
  if (zError.empty()) return table;
  double lowZ = 1e300, highZ = 0.0;
  for (const auto& [z, e] : zError) {
    lowZ = std::min(lowZ, z);
    highZ = std::max(highZ, z);
  }
  const double low = std::floor(std::log10(lowZ) * kBinsPerDecade) / kBinsPerDecade;
  const int bins =
      std::max(1, static_cast<int>(std::ceil((std::log10(highZ) - low) * kBinsPerDecade)) + 1);
  std::vector<std::vector<double>> inBin(static_cast<std::size_t>(bins));
  double highest = 0.0;
  for (const auto& [z, e] : zError) {
    const int bin = std::clamp(
        static_cast<int>(std::ceil((std::log10(z) - low) * kBinsPerDecade - 1e-9)), 0, bins - 1);
    inBin[static_cast<std::size_t>(bin)].push_back(e);
    highest = std::max(highest, e);
  }
  std::vector<double> value(inBin.size(), -1.0);
  for (std::size_t b = 0; b < inBin.size(); ++b) {
    auto& v = inBin[b];
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    value[b] = v[static_cast<std::size_t>(
        std::max(std::ceil(quantile * static_cast<double>(v.size())) - 1.0, 0.0))];
  }
  for (std::size_t b = inBin.size(); b-- > 0;) {
    if (value[b] < 0.0) value[b] = b + 1 < inBin.size() ? value[b + 1] : highest;
  }
  double running = 0.0;
  for (std::size_t b = 0; b < inBin.size(); ++b) {
    running = std::max(running, value[b]);
    table.zUpper.push_back(std::pow(10.0, low + static_cast<double>(b) / kBinsPerDecade));
    table.error.push_back(running);
  }
  table.zUpper.back() = 1e300;  // beyond the data: the largest error seen
  return table;
}

facet::AutoModel fitModel(const std::vector<Point>& points, double quantile) {
  facet::AutoModel model;
  char source[160];
  std::snprintf(source, sizeof source, "facet_study fit of %zu points, bin quantile %.2f",
                points.size(), quantile);
  model.source = source;
  for (ShadingMethod method : kMethods) {
    auto& fitted = model.methods[static_cast<std::size_t>(method)];
    std::map<std::string, std::vector<std::pair<double, double>>> byKind;
    for (const Point& p : points) {
      if (p.method != method) continue;
      const double z = model.errorIndex(method, p.features);
      byKind[facet::toString(p.features.kind)].emplace_back(z, p.error.p99);
      byKind["any"].emplace_back(z, p.error.p99);
    }
    for (auto& [kind, data] : byKind) fitted.tables[kind] = fitTable(data, quantile);

    // Cost.
    std::vector<std::array<double, 3>> rows;
    std::vector<double> ms;
    for (const Point& p : points) {
      if (p.method != method || p.ms <= 0.0) continue;
      // Weighted by 1 / ms: least squares of the relative error, so that cheap configurations
      // (where the choice between methods is made) count as much as expensive ones.
      const double w = 1.0 / p.ms;
      rows.push_back({w, w * static_cast<double>(p.triangles), w * p.features.coveredPixels});
      ms.push_back(1.0);
    }
    std::array<bool, 3> use{true, true, true};
    std::array<double, 3> beta{};
    for (int attempt = 0; attempt < 3; ++attempt) {
      // Normal equations on the used columns (scaled for conditioning).
      std::array<double, 3> scaleOf{1.0, 1e-5, 1e-5};
      glm::dmat3 a(0.0);
      glm::dvec3 b(0.0);
      for (std::size_t i = 0; i < rows.size(); ++i) {
        for (int r = 0; r < 3; ++r) {
          if (!use[static_cast<std::size_t>(r)]) continue;
          const double xr =
              rows[i][static_cast<std::size_t>(r)] * scaleOf[static_cast<std::size_t>(r)];
          b[r] += xr * ms[i];
          for (int s = 0; s < 3; ++s) {
            if (!use[static_cast<std::size_t>(s)]) continue;
            a[s][r] +=
                xr * rows[i][static_cast<std::size_t>(s)] * scaleOf[static_cast<std::size_t>(s)];
          }
        }
      }
      for (int r = 0; r < 3; ++r) {
        if (!use[static_cast<std::size_t>(r)]) a[r][r] = 1.0;
      }
      const glm::dvec3 x = glm::inverse(a) * b;
      bool negative = false;
      for (std::size_t r = 0; r < 3; ++r) {
        beta[r] = use[r] ? x[static_cast<int>(r)] * scaleOf[r] : 0.0;
        if (use[r] && beta[r] < 0.0) {
          use[r] = false;
          negative = true;
        }
      }
      if (!negative) break;
    }
    fitted.cost.base = std::max(beta[0], 0.0);
    fitted.cost.perTriangle = std::max(beta[1], 0.0);
    fitted.cost.perPixel = std::max(beta[2], 0.0);
  }
  return model;
}

// ---- The outline cases -------------------------------------------------------------------

// `facet SCENE -s NxN -m auto --tolerance E` for E in {2, 4, 8, 16}, with the outline ignored and
// with it at kDefaultOutlineTolerancePx: per object the choice, its interior p99 against the ray
// cast and its outline gap measured by the ray cast (outline_measure.hpp). Writes
// outline_cases.csv into `out` and prints the rows.
int runOutlineCases(const fs::path& scenePath, int size, const fs::path& out) {
  fs::create_directories(out);
  const facet::Scene original = facet::loadSceneFile(scenePath);
  facet::Renderer renderer;
  const facet::oracle::RayCastImage truth = facet::oracle::rayCast(original, size, size);
  std::ofstream csv(out / "outline_cases.csv");
  const char* header =
      "scene,size,tolerance,outline_tolerance,object,method,tessellation,triangles,"
      "predicted_p99,predicted_outline_px,measured_p99,measured_outline_max_px,"
      "measured_outline_p99_px,measured_outline_mean_px,choose_ms";
  csv << header << '\n';
  std::puts(header);
  for (double e : {2.0, 4.0, 8.0, 16.0}) {
    for (double outline : {facet::kOutlineIgnored, facet::kDefaultOutlineTolerancePx}) {
      facet::Scene scene = original;
      const auto start = Clock::now();
      const auto choices = facet::chooseAutomatically(scene, size, size, {e, outline});
      const double chooseMs = msSince(start);
      facet::applyChoices(scene, choices);
      facet::RenderSettings settings;
      settings.width = settings.height = size;
      const facet::Image image = renderer.render(scene, settings);
      for (const facet::AutoChoice& choice : choices) {
        const facet::oracle::ErrorStats error = facet::oracle::measureError(
            image, truth, scene.background, static_cast<int>(choice.object));
        const facet::study::OutlineMeasure measured =
            facet::study::measureOutline(scene, choice.object, size, size);
        char row[512];
        std::snprintf(
            row, sizeof row, "%s,%d,%g,%s,%s,%s,%s,%llu,%.2f,%.3f,%.2f,%.3f,%.3f,%.3f,%.0f",
            scenePath.filename().string().c_str(), size, e,
            std::isinf(outline) ? "ignored" : std::to_string(outline).substr(0, 3).c_str(),
            scene.objects[choice.object].name.c_str(), facet::toString(choice.method),
            facet::tessellationText(choice.shape).c_str(),
            static_cast<unsigned long long>(choice.triangles), choice.predictedError,
            choice.predictedOutlinePx, error.p99, measured.maxPx, measured.p99Px, measured.meanPx,
            chooseMs);
        csv << row << '\n';
        std::puts(row);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

// ---- The study --------------------------------------------------------------------------

int run(int argc, char** argv) {
  fs::path out;
  std::optional<fs::path> modelSource, peerFile;
  bool quick = false;
  int frames = 7;
  std::uint32_t heldoutSeed = 161803;  // the held-out draw of the published figures
  std::optional<fs::path> outlineScene;
  int outlineSize = 1024;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) facet::cli::badFlag(arg, "", "needs a value");
      return argv[++i];
    };
    if (arg == "--out") {
      out = next();
    } else if (arg == "--model-source") {
      modelSource = next();
    } else if (arg == "--peer") {
      peerFile = next();
    } else if (arg == "--quick") {
      quick = true;
    } else if (arg == "--frames") {
      frames = static_cast<int>(facet::cli::parseInteger(arg, next(), 1, 1000));
    } else if (arg == "--heldout-seed") {
      heldoutSeed =
          static_cast<std::uint32_t>(facet::cli::parseInteger(arg, next(), 0, 0xffffffffLL));
    } else if (arg == "--outline-cases") {
      outlineScene = next();
    } else if (arg == "--outline-size") {
      outlineSize = static_cast<int>(facet::cli::parseInteger(arg, next(), 16, 4096));
    } else if (arg == "-h" || arg == "--help") {
      std::puts(
          "usage: facet_study --out DIR [--model-source FILE.inc] [--peer FILE.jsonl] [--quick]"
          " [--frames N] [--heldout-seed N]\n"
          "       facet_study --out DIR --outline-cases SCENE.json [--outline-size N]\n"
          "exit status: 0 done, 1 Vulkan/device failure, 2 bad input, 5 out of memory; the same "
          "in every Facet tool (README.md, \"Exit status\")");
      return facet::cli::kExitOk;
    } else {
      facet::cli::badFlag(arg, arg, "unknown option");
    }
  }
  if (out.empty()) throw facet::InputError("<command line>", "--out", "(missing)", "is required");
  if (outlineScene) return runOutlineCases(*outlineScene, outlineSize, out);
  fs::create_directories(out / "crops");
  const auto studyStart = Clock::now();

  Study study;
  study.frames = frames;
  std::fprintf(stderr, "facet_study: device %s\n", study.renderer.deviceName().c_str());
  const std::vector<std::string> scenes = {"sphere", "torus", "plane", "teapot"};
  const std::vector<double> trainShininess =
      quick ? std::vector<double>{10, 160} : std::vector<double>{2, 10, 40, 160, 500};
  const auto ladder = [&](const std::string& scene) {
    std::vector<facet::Shape> l = facet::tessellationLadder(baseShape(scene));
    if (quick && l.size() > 5) l.resize(5);
    return l;
  };

  // 0. The peer: its images of the lecture sphere against the same ray cast, and Facet's same
  // configuration timed in this run, first, so as close as may be to the peer's own run.
  std::vector<Point> peer;
  std::ostringstream peerJson;
  if (peerFile) {
    std::ifstream in(*peerFile);
    if (!in) throw facet::InputError(peerFile->string(), "(file)", "(unreadable)", "cannot open");
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      // {"method":"phong","size":512,"seg":64,"draw_ms":5.2,"image":"path"}
      const auto field = [&](const std::string& name) {
        const auto at = line.find("\"" + name + "\":");
        if (at == std::string::npos)
          throw facet::InputError(peerFile->string(), name, line, "missing");
        std::string value = line.substr(at + name.size() + 3);
        value = value.substr(0, value.find_first_of(",}"));
        if (!value.empty() && value.front() == '"') value = value.substr(1, value.size() - 2);
        return value;
      };
      const std::string methodName = field("method");
      const auto method = facet::parseShadingMethod(methodName);
      if (!method) throw facet::InputError(peerFile->string(), "method", methodName, "unknown");
      Case c;
      c.scene = "sphere";
      c.lectureLight = true;
      c.shininess = 100.0;
      c.size = std::stoi(field("size"));
      facet::Shape shape = baseShape("sphere");
      shape.segments = std::stoi(field("seg"));
      shape.rings = shape.segments / 2;
      Point facetPoint = study.measure("peer-facet", c, shape, *method, true);
      const facet::Scene scene = buildScene(c, shape, study.mesh(shape));
      facet::Image peerImage = facet::readImage(field("image"));
      // The peer clears to opaque black; its uncovered pixels are the background there.
      const auto peerError =
          facet::oracle::measureError(peerImage, study.truth(c, scene), {0, 0, 0, 1}, 0);
      char row[512];
      std::snprintf(
          row, sizeof row,
          "%s{\"method\":\"%s\",\"size\":%d,\"segments\":%d,\"peer_draw_ms\":%s,"
          "\"peer_p99\":%.2f,\"peer_mean\":%.4f,\"peer_max\":%.1f,\"facet_ms\":%.4f,"
          "\"facet_gpu_ms\":%.4f,\"facet_p99\":%.2f,\"facet_mean\":%.4f,\"facet_max\":%.1f}",
          peer.empty() ? "" : ",\n  ", methodName.c_str(), c.size, shape.segments,
          field("draw_ms").c_str(), peerError.p99, peerError.mean, peerError.max, facetPoint.ms,
          facetPoint.gpuMs, facetPoint.error.p99, facetPoint.error.mean, facetPoint.error.max);
      peerJson << row;
      peer.push_back(facetPoint);
    }
  }

  // 1. Training sweep: 4 scenes x 4 light placements x shininess x tessellation x method, 256^2
  // (--quick: 96^2, and the other sizes smaller too, so that the tool's own test stays short).
  std::vector<Point> train;
  for (const std::string& scene : scenes) {
    for (LightPlacement light : kPlacements) {
      for (double shininess : trainShininess) {
        Case c;
        c.scene = scene;
        c.light = light;
        c.shininess = shininess;
        c.size = quick ? 96 : 256;
        c.lectureLight = scene == "sphere" && light == LightPlacement::PointNear;
        for (const facet::Shape& shape : ladder(scene)) {
          for (ShadingMethod method : kMethods)
            train.push_back(study.measure("train", c, shape, method, true));
        }
      }
    }
    std::fprintf(stderr, "facet_study: %s swept (%zu points, %.0f s)\n", scene.c_str(),
                 train.size(), msSince(studyStart) / 1000.0);
  }

  // 2. Image size: the lecture sphere at 128 and 512 (256 is in the training sweep); the
  // highlight crops come from 512.
  std::vector<Point> sizes;
  {
    Case c;
    c.scene = "sphere";
    c.lectureLight = true;
    c.shininess = 100.0;
    for (int size : quick ? std::vector<int>{64, 128} : std::vector<int>{128, 512}) {
      c.size = size;
      for (const facet::Shape& shape : ladder("sphere")) {
        for (ShadingMethod method : kMethods) {
          facet::Image image;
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
            writeCrop(out / "crops" /
                          (std::string(facet::toString(method)) + "-" +
                           std::to_string(shape.segments) + ".png"),
                      image, cx, cy, 128, 128);
            if (method == ShadingMethod::Flat && shape.segments == 12) {
              writeCrop(out / "crops" / "truth.png", truthImage(truth), cx, cy, 128, 128);
            }
          }
        }
      }
    }
  }
  std::fprintf(stderr, "facet_study: sizes swept (%.0f s)\n", msSince(studyStart) / 1000.0);

  // 3. The stability map: the sphere, tessellation x shininess x light distance, 128^2, untimed.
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
        for (const facet::Shape& shape : ladder("sphere")) {
          for (ShadingMethod method : kMethods)
            map.push_back(study.measure("map", c, shape, method, false));
        }
      }
    }
  }
  std::fprintf(stderr, "facet_study: stability map done (%.0f s)\n", msSince(studyStart) / 1000.0);

  // 4. Fit the automatic choice's model on the training and size sweeps.
  std::vector<Point> fitPoints = train;
  fitPoints.insert(fitPoints.end(), sizes.begin(), sizes.end());
  // The least conservative bin quantile whose choices, on the training scenes themselves, keep
  // E in at least 97% of the cases (a margin over the 95% asked of held-out scenes). The choice is
  // made exactly as `--method auto` makes it (every candidate tessellation, not only the swept
  // rungs), and what it chooses is rendered and measured (untimed; cached per configuration).
  const double tolerances[] = {2, 3, 4, 6, 8, 12, 16};
  struct TrainCase {
    Case c;
    std::vector<facet::AutoCandidate> candidates;
    std::vector<double> feasible;        // the tolerances some swept configuration meets
    std::vector<const Point*> cheapest;  // for each, the cheapest swept configuration meeting it
  };
  std::vector<TrainCase> trainCases;
  {
    std::map<std::string, TrainCase> byKey;
    for (const Point& p : train) {
      const std::string key =
          p.c.scene + "|" + toString(p.c.light) + "|" + std::to_string(p.c.shininess);
      TrainCase& t = byKey[key];
      if (t.candidates.empty()) {
        t.c = p.c;
        const facet::Scene scene =
            buildScene(p.c, baseShape(p.c.scene), study.mesh(ladder(p.c.scene)[0]));
        t.candidates = facet::autoCandidates(scene, 0, p.c.size, p.c.size);
        for (auto& candidate : t.candidates) candidate.mesh.reset();  // rebuilt when measured
      }
      for (double e : tolerances) {
        if (p.error.p99 > e) continue;
        const auto at = std::find(t.feasible.begin(), t.feasible.end(), e);
        if (at == t.feasible.end()) {
          t.feasible.push_back(e);
          t.cheapest.push_back(&p);
        } else {
          const Point*& best = t.cheapest[static_cast<std::size_t>(at - t.feasible.begin())];
          if (p.ms < best->ms) best = &p;
        }
      }
    }
    for (auto& [key, t] : byKey) trainCases.push_back(std::move(t));
  }
  std::map<std::string, double> calibrationP99;
  int calibrationRenders = 0;
  // Share of training cases whose choice is measured within E, and the mean predicted cost of the
  // choices over that of the cheapest swept configuration measured within E.
  struct InSample {
    double withinE = 0.0, costRatio = 0.0;
  };
  const auto inSample = [&](const facet::AutoModel& m) {
    int n = 0, ok = 0;
    double costRatio = 0.0;
    for (std::size_t k = 0; k < trainCases.size(); ++k) {
      const TrainCase& t = trainCases[k];
      for (std::size_t f = 0; f < t.feasible.size(); ++f) {
        const double e = t.feasible[f];
        // The calibration is of the interior p99 alone: the outline is not modelled by the fit.
        const facet::AutoChoice choice =
            facet::chooseAmong(0, t.candidates, {e, facet::kOutlineIgnored}, m);
        const std::string key = std::to_string(k) + "|" + facet::toString(choice.method) + "|" +
                                facet::tessellationText(choice.shape);
        auto found = calibrationP99.find(key);
        if (found == calibrationP99.end()) {
          ++calibrationRenders;
          found = calibrationP99
                      .emplace(key,
                               study.measure("calibration", t.c, choice.shape, choice.method, false)
                                   .error.p99)
                      .first;
        }
        ++n;
        ok += found->second <= e;
        costRatio +=
            choice.predictedMs / m.predictMs(t.cheapest[f]->method, t.cheapest[f]->features);
      }
    }
    return n ? InSample{static_cast<double>(ok) / n, costRatio / n} : InSample{};
  };
  // The bin quantile q and the margin in z: of the pairs whose choices keep E in at least 97% of
  // the training cases, the one with the least predicted cost (else the most accurate pair).
  facet::AutoModel model;
  double quantileUsed = 0.0, marginUsed = 1.0, inSampleRate = 0.0, inSampleCost = 0.0;
  bool found97 = false;
  for (bool between : {true, false}) {
    for (double q : {0.5, 0.7, 0.8, 0.9, 1.0}) {
      facet::AutoModel trial = fitModel(fitPoints, q);
      trial.betweenRungs = between;
      for (double margin : {1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 3.0, 4.0}) {
        trial.zMargin = margin;
        const InSample r = inSample(trial);
        std::fprintf(stderr,
                     "facet_study: %s, bin quantile %.2f, z margin %.2f: %.1f%% of training "
                     "cases within E, predicted cost %.2f x the cheapest\n",
                     between ? "between rungs" : "rungs only", q, margin, 100.0 * r.withinE,
                     r.costRatio);
        const bool good = r.withinE >= 0.97;
        if ((good && (!found97 || r.costRatio < inSampleCost)) ||
            (!good && !found97 && r.withinE > inSampleRate)) {
          model = trial;
          quantileUsed = q;
          marginUsed = margin;
          inSampleRate = r.withinE;
          inSampleCost = r.costRatio;
          found97 |= good;
        }
        if (good) break;  // a wider margin only costs more
      }
    }
  }
  {
    char source[200];
    std::snprintf(source, sizeof source,
                  "facet_study fit of %zu points, bin quantile %.2f, z margin %.2f, %s",
                  fitPoints.size(), quantileUsed, marginUsed,
                  model.betweenRungs ? "between rungs" : "rungs only");
    model.source = source;
  }
  std::fprintf(
      stderr,
      "facet_study: chosen %s, bin quantile %.2f, z margin %.2f (%.1f%% within E in training); "
      "calibration rendered %d choices (%.0f s)\n",
      model.betweenRungs ? "between rungs" : "rungs only", quantileUsed, marginUsed,
      100.0 * inSampleRate, calibrationRenders, msSince(studyStart) / 1000.0);
  const auto setZ = [&](std::vector<Point>& set) {
    for (Point& p : set) p.z = model.errorIndex(p.method, p.features);
  };
  setZ(train);
  setZ(sizes);
  setZ(map);
  {
    std::ofstream json(out / "auto_model.json");
    json << facet::toJson(model) << '\n';
  }
  if (modelSource) {
    std::ofstream inc(*modelSource);
    inc << "// Written by apps/facet_study (scripts/study.sh) from its fit; the same model as\n"
           "// docs/study/auto_model.json. Regenerate, do not edit.\n"
           "R\"json("
        << facet::toJson(model) << ")json\"\n";
  }

  // 5. Held-out scenes, drawn at random from --heldout-seed (other placements, sizes, shininess,
  // light directions and distances; never used in the fit): the full grid measured, and the
  // automatic choice for several tolerances rendered, timed and checked against it.
  std::vector<Point> heldout;
  std::vector<Case> heldoutCases;
  std::vector<std::vector<std::size_t>> heldoutGrid;  // per case, its points in `heldout`
  {
    std::mt19937 random(heldoutSeed);
    const auto uniform = [&](double low, double high) {
      return low + (high - low) * (static_cast<double>(random()) / 4294967296.0);
    };
    for (const std::string& scene : scenes) {
      for (int v = 0; v < (quick ? 2 : 4); ++v) {
        for (int draw = 0; draw < (quick ? 1 : 2); ++draw) {
          Case c;
          c.scene = scene;
          c.light = kPlacements[v];
          c.lightDirection = glm::dvec3(uniform(-0.8, 0.8), uniform(0.2, 1.0), uniform(0.3, 1.0));
          c.lightDistance = c.light == LightPlacement::PointFar    ? uniform(10.0, 30.0)
                            : c.light == LightPlacement::Spot      ? uniform(2.5, 4.5)
                            : c.light == LightPlacement::PointNear ? uniform(2.0, 4.5)
                                                                   : 0.0;
          c.shininess = std::round(std::exp(uniform(std::log(3.0), std::log(400.0))));
          c.size = (quick ? 64 : 160) + (quick ? 16 : 32) * static_cast<int>(uniform(0.0, 6.999));
          c.offset = glm::dvec3(uniform(-0.35, 0.35), uniform(-0.35, 0.35), uniform(-1.0, 0.4));
          c.scale = uniform(0.6, 1.1);
          heldoutCases.push_back(c);
          heldoutGrid.emplace_back();
          for (const facet::Shape& shape : ladder(scene)) {
            for (ShadingMethod method : kMethods) {
              heldoutGrid.back().push_back(heldout.size());
              heldout.push_back(study.measure("heldout", c, shape, method, true));
            }
          }
        }
      }
    }
  }
  std::fprintf(stderr, "facet_study: held-out scenes swept (%.0f s)\n",
               msSince(studyStart) / 1000.0);

  // Auto against the grid: per held-out scene and tolerance E. A choice between the swept rungs
  // is rendered and timed here (set "heldout-auto"); one on a rung is that rung's point.
  int cases = 0, infeasible = 0, withinE = 0, withinTime = 0, offGrid = 0;
  double autoTotal = 0.0, cheapestTotal = 0.0;
  std::vector<double> ratios;
  std::vector<Point> heldoutAuto;
  std::ofstream autoCsv(out / "auto.csv");
  autoCsv << "scene,light,shininess,size,tolerance,auto_method,auto_tessellation,auto_predicted,"
             "auto_p99,auto_ms,cheapest_method,cheapest_tessellation,cheapest_p99,cheapest_ms,"
             "within_tolerance,time_ratio,light_distance,offset_x,offset_y,offset_z,scale,"
             "auto_on_grid,seed,auto_sweep_ms,cheapest_sweep_ms\n";
  for (std::size_t k = 0; k < heldoutCases.size(); ++k) {
    const Case& c = heldoutCases[k];
    const facet::Scene scene = buildScene(c, baseShape(c.scene), study.mesh(ladder(c.scene)[0]));
    std::map<std::string, Point> measuredOffGrid;
    for (double e : tolerances) {
      const facet::AutoChoice choice =
          facet::chooseAutomatically(scene, c.size, c.size, {e, facet::kOutlineIgnored}, model)[0];
      const std::string chosenText = facet::tessellationText(choice.shape);
      const Point* picked = nullptr;
      const Point* cheapest = nullptr;
      for (std::size_t index : heldoutGrid[k]) {
        const Point& p = heldout[index];
        if (p.method == choice.method && facet::tessellationText(p.shape) == chosenText)
          picked = &p;
        if (p.error.p99 <= e && (!cheapest || p.ms < cheapest->ms)) cheapest = &p;
      }
      const bool onGrid = picked != nullptr;
      if (!picked) {
        const std::string key = std::string(facet::toString(choice.method)) + "|" + chosenText;
        auto found = measuredOffGrid.find(key);
        if (found == measuredOffGrid.end()) {
          found =
              measuredOffGrid
                  .emplace(key, study.measure("heldout-auto", c, choice.shape, choice.method, true))
                  .first;
          heldoutAuto.push_back(found->second);
        }
        picked = &found->second;
        ++offGrid;
      }
      // The time ratio: the sweep picked the cheapest configuration within E; auto's choice and
      // that one are then timed again in alternation (the same one: ratio 1 by definition).
      double autoMs = picked->ms, cheapestMs = cheapest ? cheapest->ms : 0.0;
      if (cheapest) {
        const bool same = picked->method == cheapest->method &&
                          chosenText == facet::tessellationText(cheapest->shape);
        if (same) {
          cheapestMs = autoMs;
        } else {
          std::tie(autoMs, cheapestMs) =
              study.timePair(c, choice.shape, choice.method, cheapest->shape, cheapest->method, 4);
        }
      }
      if (!cheapest) {
        ++infeasible;
      } else {
        ++cases;
        const bool ok = picked->error.p99 <= e;
        const double ratio = autoMs / cheapestMs;
        withinE += ok;
        withinTime += ratio <= 1.15;
        ratios.push_back(ratio);
        autoTotal += autoMs;
        cheapestTotal += cheapestMs;
      }
      char row[768];
      std::snprintf(
          row, sizeof row,
          "%s,%s,%g,%d,%g,%s,%s,%.2f,%.2f,%.4f,%s,%s,%.2f,%.4f,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,"
          "%d,%u,%.4f,%.4f\n",
          c.scene.c_str(), toString(c.light), c.shininess, c.size, e,
          facet::toString(choice.method), chosenText.c_str(), choice.predictedError,
          picked->error.p99, autoMs, cheapest ? facet::toString(cheapest->method) : "",
          cheapest ? facet::tessellationText(cheapest->shape).c_str() : "",
          cheapest ? cheapest->error.p99 : 0.0, cheapestMs,
          cheapest ? int(picked->error.p99 <= e) : -1, cheapest ? autoMs / cheapestMs : 0.0,
          c.lightDistance, c.offset.x, c.offset.y, c.offset.z, c.scale, onGrid ? 1 : 0, heldoutSeed,
          picked->ms, cheapest ? cheapest->ms : 0.0);
      autoCsv << row;
    }
  }

  setZ(heldout);
  setZ(heldoutAuto);
  setZ(peer);
  std::vector<Point> all = train;
  all.insert(all.end(), sizes.begin(), sizes.end());
  all.insert(all.end(), heldout.begin(), heldout.end());
  all.insert(all.end(), heldoutAuto.begin(), heldoutAuto.end());
  all.insert(all.end(), peer.begin(), peer.end());
  writeTable(out, "points", all);
  writeTable(out, "map", map);

  std::sort(ratios.begin(), ratios.end());
  std::ofstream summary(out / "summary.json");
  summary << "{\n  \"device\": \"" << study.renderer.deviceName() << "\",\n"
          << "  \"quick\": " << (quick ? "true" : "false") << ",\n"
          << "  \"points\": " << all.size() + map.size() << ",\n"
          << "  \"ray_cast_s\": " << study.rayCastMs / 1000.0 << ",\n"
          << "  \"fit\": {\"bin_quantile\": " << quantileUsed << ", \"z_margin\": " << marginUsed
          << ", \"between_rungs\": " << (model.betweenRungs ? "true" : "false")
          << ", \"training_within_tolerance\": " << inSampleRate
          << ", \"training_predicted_cost_ratio\": " << inSampleCost << "},\n"
          << "  \"study_s\": " << msSince(studyStart) / 1000.0 << ",\n"
          << "  \"auto\": {\"cases\": " << cases << ", \"infeasible\": " << infeasible
          << ", \"within_tolerance\": " << withinE << ", \"within_15_percent\": " << withinTime
          << ", \"off_grid\": " << offGrid << ", \"heldout_seed\": " << heldoutSeed
          << ", \"heldout_scenes\": " << heldoutCases.size()
          << ", \"calibration_renders\": " << calibrationRenders
          << ", \"total_time_ratio\": " << (cheapestTotal > 0.0 ? autoTotal / cheapestTotal : 0.0)
          << ", \"median_time_ratio\": " << median(ratios)
          << ", \"max_time_ratio\": " << (ratios.empty() ? 0.0 : ratios.back()) << "},\n"
          << "  \"peer\": [\n  " << peerJson.str() << "\n  ]\n}\n";
  std::fprintf(stderr,
               "facet_study: %zu points in %.0f s (ray casts %.0f s); auto: %d/%d held-out cases "
               "within E, %d/%d within 15%% of the cheapest; %d infeasible\n",
               all.size() + map.size(), msSince(studyStart) / 1000.0, study.rayCastMs / 1000.0,
               withinE, cases, withinTime, cases, infeasible);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto done = facet::cli::handleVersion(argc, argv, "facet_study")) return *done;
  return facet::cli::runMain("facet_study", [&] { return run(argc, argv); });
}
