// SPDX-License-Identifier: MIT
// The automatic choice's model (auto_model.hpp): the calibration's lookup, the predictions, the
// JSON round trip and the compiled-in fit.
#include "auto/auto_model.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "facet/errors.hpp"

namespace facet {

namespace {

constexpr ShadingMethod kMethods[] = {ShadingMethod::Flat, ShadingMethod::Gouraud,
                                      ShadingMethod::Phong};

}  // namespace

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

}  // namespace facet
