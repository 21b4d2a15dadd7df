// The automatic method and tessellation choice: features of an object in a view, the fitted
// model's predictions, and the cheapest candidate predicted within the tolerance.
#include "facet/auto_method.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <numbers>
#include <thread>

#include <glm/gtc/matrix_access.hpp>
#include <nlohmann/json.hpp>

#include "auto/auto_candidates.hpp"
#include "auto/auto_features.hpp"
#include "auto/auto_model.hpp"
#include "auto/error_estimate.hpp"
#include "auto/outline_estimate.hpp"
#include "auto/tessellation_ladder.hpp"
#include "facet/errors.hpp"
#include "geometry/normal_matrix.hpp"

namespace facet {

namespace {

constexpr ShadingMethod kMethods[] = {ShadingMethod::Flat, ShadingMethod::Gouraud,
                                      ShadingMethod::Phong};
constexpr double kFinestEdgePx = 0.5;  // finer tessellations than this on screen are not tried

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The largest specular term k_s I_s (N.H)^beta (max over channels) at the front-facing vertices
// lit from the front, in eye space; attenuation and spot cones are ignored (they only lower it).
double specularPeak(const Scene& scene, const Object& object, const Mesh& mesh) {
  const glm::dmat4 modelView = glm::dmat4(scene.camera.view()) * glm::dmat4(object.model);
  const glm::dmat3 normalMatrix = geometry::normalMatrix(glm::dmat3(modelView));
  const Material& m = object.material;
  double peak = 0.0;
  for (const Light& light : scene.lights) {
    const double ks = std::max({m.specular.r * light.specular.r, m.specular.g * light.specular.g,
                                m.specular.b * light.specular.b});
    if (ks <= 0.0) continue;
    const EyeSpaceLight eye = toEyeSpace(scene, light);
    double best = 0.0;
    for (std::size_t v = 0; v < mesh.positions.size() && v < mesh.normals.size(); ++v) {
      const glm::dvec3 p = glm::dvec3(modelView * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0));
      glm::dvec3 n = normalMatrix * glm::dvec3(mesh.normals[v]);
      if (glm::dot(n, n) < 1e-12) continue;
      n = glm::normalize(n);
      const glm::dvec3 toEye = glm::normalize(-p);
      if (object.twoSided && glm::dot(n, toEye) < 0.0) n = -n;
      if (glm::dot(n, toEye) <= 0.0) continue;
      const glm::dvec3 l = light.directional()
                               ? glm::normalize(glm::dvec3(eye.position))
                               : glm::normalize(glm::dvec3(eye.position) / eye.position.w - p);
      if (glm::dot(n, l) <= 0.0) continue;
      const glm::dvec3 h = l + toEye;
      if (glm::dot(h, h) < 1e-12) continue;
      best = std::max(best, std::pow(std::max(glm::dot(n, glm::normalize(h)), 0.0),
                                     static_cast<double>(m.shininess)));
    }
    peak = std::max(peak, ks * best);
  }
  return peak;
}

}  // namespace

AutoFeatures measureFeatures(const Scene& scene, const Object& object, const Mesh& mesh, int width,
                             int height) {
  AutoFeatures f;
  f.triangles = mesh.triangleCount();
  f.kind = object.shape.kind;
  if (mesh.positions.empty()) return f;
  const glm::dmat4 modelView = glm::dmat4(scene.camera.view()) * glm::dmat4(object.model);
  const glm::dmat3 linear(modelView);
  const double scale =
      std::max({glm::length(glm::column(linear, 0)), glm::length(glm::column(linear, 1)),
                glm::length(glm::column(linear, 2))});

  glm::dvec3 low(mesh.positions[0]), high(mesh.positions[0]);
  for (const glm::vec3& p : mesh.positions) {
    low = glm::min(low, glm::dvec3(p));
    high = glm::max(high, glm::dvec3(p));
  }
  const glm::dvec3 centre = 0.5 * (low + high);
  double radius = 0.0;
  for (const glm::vec3& p : mesh.positions)
    radius = std::max(radius, glm::length(glm::dvec3(p) - centre));
  radius *= scale;
  const glm::dvec3 centreEye = glm::dvec3(modelView * glm::dvec4(centre, 1.0));

  std::vector<double> turns, lengths;
  turns.reserve(mesh.indices.size());
  lengths.reserve(mesh.indices.size());
  const bool hasNormals = mesh.normals.size() == mesh.positions.size();
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = mesh.indices[t + static_cast<std::size_t>(e)];
      const std::uint32_t b = mesh.indices[t + static_cast<std::size_t>((e + 1) % 3)];
      if (a >= mesh.positions.size() || b >= mesh.positions.size()) continue;
      const double length =
          glm::length(glm::dvec3(mesh.positions[a]) - glm::dvec3(mesh.positions[b])) * scale;
      if (length <= 0.0) continue;  // a collapsed edge (a pole or a patch's degenerate corner)
      lengths.push_back(length);
      if (hasNormals) {
        const glm::dvec3 na(mesh.normals[a]), nb(mesh.normals[b]);
        if (glm::dot(na, na) > 1e-12 && glm::dot(nb, nb) > 1e-12)
          turns.push_back(angleBetween(na, nb));
      }
    }
  }
  f.normalTurn = percentile(turns, 0.99);
  const double edge = percentile(lengths, 0.95);
  const double nearDistance = 0.25 * std::max(radius, 1e-9);

  const bool specular =
      object.material.hasSpecular() && specularPeak(scene, object, mesh) >= 0.5 / 255.0;
  if (specular) f.shininess = object.material.shininess;
  for (const Light& light : scene.lights) {
    if (light.directional()) continue;
    const EyeSpaceLight eye = toEyeSpace(scene, light);
    const glm::dvec3 position = glm::dvec3(eye.position) / eye.position.w;
    const double distance = std::max(glm::length(position - centreEye) - radius, nearDistance);
    f.lightTurn = std::max(f.lightTurn, edge / distance);
    if (light.spot()) {
      f.spotSharpness = std::max({f.spotSharpness, double(light.spotExponent), kSpotEdgeSharpness});
    }
  }
  const bool perspective = scene.camera.projection == Camera::Projection::Perspective;
  if (perspective && specular) {
    f.viewTurn = edge / std::max(glm::length(centreEye) - radius, nearDistance);
  }

  // On screen: pixels per unit length at the object's depth.
  double pixelsPerUnit = 0.0;
  if (perspective) {
    const double depth = -centreEye.z;
    const double halfHeight = std::tan(glm::radians(double(scene.camera.fovYDegrees)) / 2.0);
    pixelsPerUnit = depth > radius ? 0.5 * height / (depth * halfHeight)
                                   : 0.5 * height / (std::max(radius, 1e-9) * halfHeight);
  } else {
    pixelsPerUnit = height / std::max(double(scene.camera.orthoHeight), 1e-9);
  }
  f.screenRadiusPx = radius * pixelsPerUnit;
  f.edgePx = edge * pixelsPerUnit;
  f.coveredPixels = std::min(std::numbers::pi * f.screenRadiusPx * f.screenRadiusPx,
                             static_cast<double>(width) * static_cast<double>(height));
  const detail::ErrorEstimate estimate = detail::estimateErrors(scene, object, mesh, width, height);
  f.estimatedP99 = estimate.p99;
  f.estimatedInterior = estimate.interiorPixels;
  const detail::OutlineEstimate outline =
      detail::estimateOutline(scene, object, mesh, width, height);
  f.outlinePx = outline.maxPx;
  f.outlineP99Px = outline.p99Px;
  return f;
}

namespace {

// The swept ladder of a shape kind, as its one tessellation parameter (sphere: segments, with
// rings = segments / 2; torus: minor segments, with twice as many major; plane: divisions;
// teapot: level). Empty for kinds without one.
std::vector<int> ladderParameters(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Sphere:
      return {8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256};
    case ShapeKind::Torus:
      return {6, 8, 12, 16, 24, 32, 48, 64, 96};
    case ShapeKind::Plane:
      return {1, 2, 4, 8, 16, 32, 64};
    case ShapeKind::Teapot:
      return {1, 2, 3, 4, 6, 8, 12, 16, 24};
    case ShapeKind::Cube:
    case ShapeKind::Mesh:
      break;
  }
  return {};
}

// `shape` with its tessellation parameter set to n (as ladderParameters reads it).
Shape withLadderParameter(const Shape& shape, int n) {
  Shape s = shape;
  switch (s.kind) {
    case ShapeKind::Sphere:
      s.segments = n, s.rings = n / 2;
      break;
    case ShapeKind::Torus:
      s.minorSegments = n, s.majorSegments = 2 * n;
      break;
    case ShapeKind::Plane:
      s.divisions = n;
      break;
    case ShapeKind::Teapot:
      s.level = n;
      break;
    case ShapeKind::Cube:
    case ShapeKind::Mesh:
      break;
  }
  return s;
}

}  // namespace

std::vector<Shape> tessellationLadder(const Shape& shape) {
  std::vector<Shape> ladder;
  for (int n : ladderParameters(shape.kind)) ladder.push_back(withLadderParameter(shape, n));
  return ladder;
}

std::vector<Shape> autoTessellationCandidates(const Shape& shape) {
  std::vector<int> values = ladderParameters(shape.kind);
  if (values.empty()) return {};
  // Spheres keep an even segment count (rings = segments / 2).
  const int step = shape.kind == ShapeKind::Sphere ? 2 : 1;
  const int last = values.back();
  for (int n = values.front(); n < last;) {
    values.push_back(n);
    int next = static_cast<int>(std::lround(n * 1.08 / step)) * step;
    n = std::max(n + step, next);
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  std::vector<Shape> candidates;
  for (int n : values) candidates.push_back(withLadderParameter(shape, n));
  return candidates;
}

std::string tessellationText(const Shape& shape) {
  switch (shape.kind) {
    case ShapeKind::Sphere:
      return "segments " + std::to_string(shape.segments);
    case ShapeKind::Torus:
      return "segments " + std::to_string(shape.majorSegments) + "x" +
             std::to_string(shape.minorSegments);
    case ShapeKind::Plane:
      return "divisions " + std::to_string(shape.divisions);
    case ShapeKind::Teapot:
      return "level " + std::to_string(shape.level);
    case ShapeKind::Cube:
    case ShapeKind::Mesh:
      break;
  }
  return "its own mesh";
}

double AutoModel::ErrorTable::lookup(double z) const {
  if (error.empty()) return 1e9;
  for (std::size_t i = 0; i < zUpper.size(); ++i) {
    if (z <= zUpper[i]) return error[i];
  }
  return error.back();
}

namespace {

const AutoModel::ErrorTable* tableFor(const AutoModel::Method& m, ShapeKind kind) {
  auto table = m.tables.find(toString(kind));
  if (table == m.tables.end()) table = m.tables.find("any");
  return table == m.tables.end() ? nullptr : &table->second;
}

}  // namespace

double AutoModel::errorIndex(ShadingMethod method, const AutoFeatures& f) const {
  return 1.0 + std::max(f.estimatedP99[static_cast<std::size_t>(method)], 0.0);
}

double AutoModel::predictError(ShadingMethod method, const AutoFeatures& features) const {
  const ErrorTable* table = tableFor(methods[static_cast<std::size_t>(method)], features.kind);
  if (!table) return 1e9;
  return table->lookup(zMargin * errorIndex(method, features));
}

double AutoModel::predictMs(ShadingMethod method, const AutoFeatures& features) const {
  const Cost& c = methods[static_cast<std::size_t>(method)].cost;
  return c.base + c.perTriangle * static_cast<double>(features.triangles) +
         c.perPixel * features.coveredPixels;
}

AutoModel parseAutoModel(const std::string& text, const std::string& source) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, "(document)", "(not JSON)", e.what());
  }
  AutoModel model;
  model.source = source;
  std::string field = "methods";
  try {
    if (json.contains("source")) model.source = json.at("source").get<std::string>();
    if (json.contains("between_rungs")) model.betweenRungs = json.at("between_rungs").get<bool>();
    if (json.contains("z_margin")) {
      field = "z_margin";
      model.zMargin = json.at("z_margin").get<double>();
      if (!(model.zMargin >= 1.0) || !std::isfinite(model.zMargin)) {
        throw InputError(source, field, std::to_string(model.zMargin), "must be a number >= 1");
      }
    }
    for (ShadingMethod method : kMethods) {
      const std::string name = toString(method);
      field = "methods." + name;
      const nlohmann::json& m = json.at("methods").at(name);
      AutoModel::Method& out = model.methods[static_cast<std::size_t>(method)];
      out.cost.base = m.at("cost").at("base").get<double>();
      out.cost.perTriangle = m.at("cost").at("per_triangle").get<double>();
      out.cost.perPixel = m.at("cost").at("per_pixel").get<double>();
      for (const auto& [kind, t] : m.at("tables").items()) {
        field = "methods." + name + ".tables." + kind;
        AutoModel::ErrorTable table;
        table.zUpper = t.at("z_upper").get<std::vector<double>>();
        table.error = t.at("p99").get<std::vector<double>>();
        if (table.zUpper.size() != table.error.size() || table.error.empty() ||
            !std::is_sorted(table.zUpper.begin(), table.zUpper.end())) {
          throw InputError(source, field + ".z_upper",
                           std::to_string(table.zUpper.size()) + " values",
                           "must be ascending and as long as p99, and not empty");
        }
        out.tables[kind] = std::move(table);
      }
      if (!out.tables.count("any")) {
        throw InputError(source, "methods." + name + ".tables.any", "(missing)",
                         "the table for shapes without their own is required");
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, field, "(malformed)", e.what());
  }
  return model;
}

std::string toJson(const AutoModel& model) {
  nlohmann::ordered_json json;
  json["source"] = model.source;
  json["z_margin"] = model.zMargin;
  json["between_rungs"] = model.betweenRungs;
  for (ShadingMethod method : kMethods) {
    const AutoModel::Method& m = model.methods[static_cast<std::size_t>(method)];
    nlohmann::ordered_json out;
    out["cost"] = {{"base", m.cost.base},
                   {"per_triangle", m.cost.perTriangle},
                   {"per_pixel", m.cost.perPixel}};
    for (const auto& [kind, table] : m.tables) {
      out["tables"][kind] = {{"z_upper", table.zUpper}, {"p99", table.error}};
    }
    json["methods"][toString(method)] = out;
  }
  return json.dump(1);
}

const AutoModel& fittedAutoModel() {
  static const AutoModel model = parseAutoModel(
#include "auto/fitted_model.inc"
      , "engine/src/auto/fitted_model.inc");
  return model;
}

namespace {

AutoCandidate measureCandidate(const Scene& scene, const Object& object, const Shape& shape,
                               std::shared_ptr<const Mesh> mesh, int width, int height) {
  AutoCandidate c{shape, std::move(mesh), {}, false};
  Object candidate = object;  // the estimate reads the tessellation from the shape
  candidate.shape = shape;
  candidate.mesh = c.mesh;
  c.features = measureFeatures(scene, candidate, *c.mesh, width, height);
  return c;
}

// Measures candidates [first, first + count) of `shapes` at once, one thread per core; the
// results are the same as one after the other (each measurement reads only const data).
std::vector<AutoCandidate> measureBatch(const Scene& scene, const Object& object,
                                        const std::vector<Shape>& shapes, std::size_t first,
                                        std::size_t count, int width, int height) {
  std::vector<AutoCandidate> batch(count);
  std::vector<std::exception_ptr> failures(count);
  std::atomic<std::size_t> next{0};
  const auto work = [&]() {
    for (std::size_t k = next++; k < count; k = next++) {
      try {
        const Shape& shape = shapes[first + k];
        batch[k] = measureCandidate(scene, object, shape, buildMesh(shape), width, height);
      } catch (...) {
        failures[k] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  for (std::size_t t = 1; t < count; ++t) helpers.emplace_back(work);
  work();
  for (std::thread& helper : helpers) helper.join();
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
  return batch;
}

std::size_t measuringThreads() {
  return std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 8);
}

bool isSwept(const std::vector<Shape>& ladder, const Shape& shape) {
  const std::string text = tessellationText(shape);
  return std::any_of(ladder.begin(), ladder.end(),
                     [&](const Shape& rung) { return tessellationText(rung) == text; });
}

void checkTolerances(const AutoTolerances& tolerances) {
  if (!(tolerances.interiorP99 > 0.0) || !std::isfinite(tolerances.interiorP99)) {
    throw InputError("<command line>", "--tolerance", std::to_string(tolerances.interiorP99),
                     "must be a positive number (in 1/255)");
  }
  if (!(tolerances.outlinePx > 0.0)) {  // kOutlineIgnored (infinity) is allowed
    throw InputError("<command line>", "--outline-tolerance", std::to_string(tolerances.outlinePx),
                     "must be a positive number (in pixels)");
  }
}

// Whether `a` is more accurate than `b` (the fallback where nothing meets both tolerances):
// within the outline tolerance first, then the lesser p99 (within it) or the lesser outline gap
// (outside it), then the lesser ms.
bool moreAccurate(const AutoChoice& a, const AutoChoice& b) {
  if (a.meetsOutline != b.meetsOutline) return a.meetsOutline;
  if (!a.meetsOutline && a.predictedOutlinePx != b.predictedOutlinePx)
    return a.predictedOutlinePx < b.predictedOutlinePx;
  if (a.predictedError != b.predictedError) return a.predictedError < b.predictedError;
  return a.predictedMs < b.predictedMs;
}

}  // namespace

std::vector<AutoCandidate> autoCandidates(const Scene& scene, std::size_t index, int width,
                                          int height) {
  const Object& object = scene.objects.at(index);
  std::vector<AutoCandidate> candidates;
  const std::vector<Shape> ladder = tessellationLadder(object.shape);
  if (ladder.empty()) {
    if (object.mesh) {
      candidates.push_back(
          measureCandidate(scene, object, object.shape, object.mesh, width, height));
      candidates.back().swept = true;
    }
    return candidates;
  }
  const std::vector<Shape> shapes = autoTessellationCandidates(object.shape);
  for (std::size_t first = 0; first < shapes.size();) {
    const std::size_t count = std::min(measuringThreads(), shapes.size() - first);
    for (AutoCandidate& c : measureBatch(scene, object, shapes, first, count, width, height)) {
      c.swept = isSwept(ladder, c.shape);
      candidates.push_back(std::move(c));
      // Finer than half a pixel per edge draws the same image at a higher cost.
      if (candidates.back().features.edgePx < kFinestEdgePx) return candidates;
    }
    first += count;
  }
  return candidates;
}

AutoChoice chooseAmong(std::size_t object, const std::vector<AutoCandidate>& candidates,
                       const AutoTolerances& tolerances, const AutoModel& model) {
  checkTolerances(tolerances);
  AutoChoice best, accurate;
  bool haveBest = false, haveAccurate = false;
  for (const AutoCandidate& candidate : candidates) {
    if (!model.betweenRungs && !candidate.swept) continue;
    for (ShadingMethod method : kMethods) {
      AutoChoice c;
      c.object = object;
      c.method = method;
      c.shape = candidate.shape;
      c.mesh = candidate.mesh;
      c.triangles = candidate.features.triangles;
      c.predictedError = model.predictError(method, candidate.features);
      c.predictedMs = model.predictMs(method, candidate.features);
      c.errorIndex = model.errorIndex(method, candidate.features);
      c.predictedOutlinePx = candidate.features.outlinePx;
      c.predictedOutlineP99Px = candidate.features.outlineP99Px;
      c.meetsOutline = c.predictedOutlinePx <= tolerances.outlinePx;
      if (c.predictedError <= tolerances.interiorP99 && c.meetsOutline &&
          (!haveBest || c.predictedMs < best.predictedMs)) {
        best = c;
        best.meetsTolerance = true;
        haveBest = true;
      }
      if (!haveAccurate || moreAccurate(c, accurate)) {
        accurate = c;
        haveAccurate = true;
      }
    }
  }
  return haveBest ? best : accurate;
}

AutoChoice chooseAmong(std::size_t object, const std::vector<AutoCandidate>& candidates,
                       double tolerance, const AutoModel& model) {
  return chooseAmong(object, candidates, AutoTolerances{tolerance, kDefaultOutlineTolerancePx},
                     model);
}

std::vector<AutoChoice> chooseAutomatically(const Scene& scene, int width, int height,
                                            double tolerance) {
  return chooseAutomatically(scene, width, height,
                             AutoTolerances{tolerance, kDefaultOutlineTolerancePx});
}

std::vector<AutoChoice> chooseAutomatically(const Scene& scene, int width, int height,
                                            const AutoTolerances& tolerances) {
  return chooseAutomatically(scene, width, height, tolerances, fittedAutoModel());
}

std::vector<AutoChoice> chooseAutomatically(const Scene& scene, int width, int height,
                                            const AutoTolerances& tolerances,
                                            const AutoModel& model) {
  checkTolerances(tolerances);
  std::vector<AutoChoice> choices;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    if (!object.mesh) continue;
    const std::vector<Shape> ladder = tessellationLadder(object.shape);
    if (ladder.empty()) {
      choices.push_back(chooseAmong(i, autoCandidates(scene, i, width, height), tolerances, model));
      continue;
    }
    // As autoCandidates, but coarse to fine only while a finer candidate can still be cheaper.
    // Measured a batch at a time (one candidate per core), then read in order; a batch may
    // measure a few candidates past the stop, which are dropped.
    std::vector<Shape> shapes;
    for (const Shape& shape : autoTessellationCandidates(object.shape)) {
      if (model.betweenRungs || isSwept(ladder, shape)) shapes.push_back(shape);
    }
    std::vector<AutoCandidate> candidates;
    double bestMs = 0.0;
    bool haveBest = false, stop = false;
    for (std::size_t first = 0; first < shapes.size() && !stop;) {
      const std::size_t count = std::min(measuringThreads(), shapes.size() - first);
      for (AutoCandidate& c : measureBatch(scene, object, shapes, first, count, width, height)) {
        c.swept = isSwept(ladder, c.shape);
        candidates.push_back(std::move(c));
        const AutoFeatures& f = candidates.back().features;
        double cheapest = 1e300;
        for (ShadingMethod method : kMethods) {
          const double ms = model.predictMs(method, f);
          cheapest = std::min(cheapest, ms);
          if (model.predictError(method, f) <= tolerances.interiorP99 &&
              f.outlinePx <= tolerances.outlinePx && (!haveBest || ms < bestMs)) {
            bestMs = ms;
            haveBest = true;
          }
        }
        stop = f.edgePx < kFinestEdgePx || (haveBest && cheapest > bestMs);
        if (stop) break;
      }
      first += count;
    }
    choices.push_back(chooseAmong(i, candidates, tolerances, model));
  }
  return choices;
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
