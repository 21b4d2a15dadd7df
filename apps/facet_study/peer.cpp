// SPDX-License-Identifier: MIT
#include "peer.hpp"

#include <cstdio>
#include <set>
#include <sstream>

#include "facet/errors.hpp"
#include "facet/image.hpp"
#include "facet/strict_json.hpp"
#include "facet_oracle/error_metrics.hpp"

namespace facet::study {

namespace {

constexpr std::uintmax_t kMaxPeerFileBytes = 1u << 20;

}  // namespace

std::vector<PeerRun> readPeerRuns(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::string text = readInputFile(path, kMaxPeerFileBytes, "peer file");
  std::vector<PeerRun> runs;
  std::istringstream lines(text);
  std::size_t number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string prefix = "line " + std::to_string(number) + ":";
    const nlohmann::ordered_json json = parseStrictJson(line, source, {prefix, "", number});
    if (!json.is_object()) throw InputError(source, prefix, quotedJson(json), "must be an object");
    static const std::set<std::string> known = {"method", "size", "seg", "draw_ms", "image"};
    for (const auto& [key, value] : json.items()) {
      if (!known.count(key))
        throw InputError(source, jsonMember(prefix, key), quotedJson(value), "unknown field");
    }
    const auto field = [&](const char* name) -> const nlohmann::ordered_json& {
      if (!json.contains(name))
        throw InputError(source, jsonMember(prefix, name), "(missing)", "is required");
      return json.at(name);
    };
    const auto integer = [&](const char* name, long low, long high) {
      const nlohmann::ordered_json& value = field(name);
      if (!value.is_number_integer() || value.get<long>() < low || value.get<long>() > high) {
        throw InputError(
            source, jsonMember(prefix, name), quotedJson(value),
            "must be an integer from " + std::to_string(low) + " to " + std::to_string(high));
      }
      return static_cast<int>(value.get<long>());
    };
    const auto string = [&](const char* name) {
      const nlohmann::ordered_json& value = field(name);
      if (!value.is_string() || value.get<std::string>().empty())
        throw InputError(source, jsonMember(prefix, name), quotedJson(value),
                         "must be a non-empty string");
      return value.get<std::string>();
    };
    PeerRun run;
    const std::string method = string("method");
    const auto parsed = parseShadingMethod(method);
    if (!parsed)
      throw InputError(source, jsonMember(prefix, "method"), quotedJson(field("method")),
                       "expected flat, gouraud or phong");
    run.method = *parsed;
    run.size = integer("size", 16, 4096);
    run.segments = integer("seg", 4, 4096);
    const nlohmann::ordered_json& drawMs = field("draw_ms");
    if (!drawMs.is_number() || !(drawMs.get<double>() >= 0.0))
      throw InputError(source, jsonMember(prefix, "draw_ms"), quotedJson(drawMs),
                       "must be a number >= 0 (ms)");
    run.drawMs = drawMs.get<double>();
    run.image = string("image");
    runs.push_back(run);
  }
  return runs;
}

PeerComparison comparePeer(Study& study, const std::vector<PeerRun>& runs) {
  PeerComparison out;
  std::ostringstream json;
  for (const PeerRun& run : runs) {
    Case c;
    c.scene = "sphere";
    c.lectureLight = true;
    c.shininess = 100.0;
    c.size = run.size;
    Shape shape = baseShape("sphere");
    shape.segments = run.segments;
    shape.rings = shape.segments / 2;
    Point facetPoint = study.measure("peer-facet", c, shape, run.method, true);
    const Scene scene = buildScene(c, shape, study.mesh(shape));
    const Image peerImage = readImage(run.image);
    // The peer clears to opaque black; its uncovered pixels are the background there.
    const auto peerError = oracle::measureError(peerImage, study.truth(c, scene), {0, 0, 0, 1}, 0);
    char row[512];
    std::snprintf(row, sizeof row,
                  "%s{\"method\":\"%s\",\"size\":%d,\"segments\":%d,\"peer_draw_ms\":%g,"
                  "\"peer_p99\":%.2f,\"peer_mean\":%.4f,\"peer_max\":%.1f,\"facet_ms\":%.4f,"
                  "\"facet_gpu_ms\":%.4f,\"facet_p99\":%.2f,\"facet_mean\":%.4f,"
                  "\"facet_max\":%.1f}",
                  out.facet.empty() ? "" : ",\n  ", toString(run.method), c.size, shape.segments,
                  run.drawMs, peerError.p99, peerError.mean, peerError.max, facetPoint.ms,
                  facetPoint.gpuMs, facetPoint.error.p99, facetPoint.error.mean,
                  facetPoint.error.max);
    json << row;
    out.facet.push_back(facetPoint);
    if (run.method == ShadingMethod::Gouraud) {
      // The fixed-function rule beside it: each vertex colour clamped before interpolation.
      Variant vertex;
      vertex.clamp = GouraudClamp::Vertex;
      Point clamped = study.measure("peer-facet", c, shape, run.method, true, nullptr, vertex);
      std::snprintf(row, sizeof row,
                    ",\n  {\"method\":\"gouraud\",\"gouraud_clamp\":\"vertex\",\"size\":%d,"
                    "\"segments\":%d,\"facet_ms\":%.4f,\"facet_p99\":%.2f,\"facet_mean\":%.4f,"
                    "\"facet_max\":%.1f}",
                    c.size, shape.segments, clamped.ms, clamped.error.p99, clamped.error.mean,
                    clamped.error.max);
      json << row;
      out.facet.push_back(std::move(clamped));
    }
  }
  out.json = json.str();
  return out;
}

}  // namespace facet::study
