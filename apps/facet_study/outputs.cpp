// SPDX-License-Identifier: MIT
#include "outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "auto/tessellation_ladder.hpp"

namespace facet::study {

namespace {

const char* kCsvHeader =
    "set,scene,light,light_distance,shininess,size,offset_x,scale,camera_distance,method,"
    "tessellation,triangles,ms,gpu_ms,pipeline_ms,mean,rmse,p99,max,share_over_2,"
    "p99_r,p99_g,p99_b,interior_pixels,silhouette_pixels,coverage_mismatch,silhouette_mean,"
    "silhouette_p99,silhouette_share_over_2,normal_turn,light_turn,view_turn,spot_sharpness,"
    "screen_radius_px,edge_px,estimate,z,peak_truth,peak_actual,samples,gouraud_clamp,covered_mean,"
    "covered_p99,outline_predicted_px,outline_max_px,outline_p99_px,outline_mean_px,edge_pixels,"
    "edge_mean,edge_p99,edge_max";

std::string csvRow(const Point& p) {
  char row[1536];
  const auto& e = p.error;
  const auto& f = p.features;
  std::snprintf(
      row, sizeof row,
      "%s,%s,%s,%g,%g,%d,%g,%g,%g,%s,%s,%llu,%.4f,%.4f,%.2f,%.4f,%.4f,%.2f,%.2f,%.5f,"
      "%.2f,%.2f,%.2f,%ld,%ld,%ld,%.4f,%.2f,%.5f,%.6g,%.6g,%.6g,%g,%.2f,%.4f,%.2f,%.6g,%.2f,"
      "%.0f,%d,%s,%.4f,%.2f,%.4f,%.4f,%.4f,%.4f,%ld,%.4f,%.2f,%.2f",
      p.set.c_str(), p.c.scene.c_str(), p.c.lectureLight ? "lecture" : toString(p.c.light),
      p.c.lightDistance, p.c.shininess, p.c.size, p.c.offset.x, p.c.scale, p.c.cameraDistance,
      toString(p.method), tessellationText(p.shape).c_str(),
      static_cast<unsigned long long>(p.triangles), p.ms, p.gpuMs, p.pipelineMs, e.mean, e.rmse,
      e.p99, e.max, e.shareOver2, e.channelP99[0], e.channelP99[1], e.channelP99[2],
      e.interiorPixels, e.silhouettePixels, e.coverageMismatch, e.silhouetteMean, e.silhouetteP99,
      e.silhouetteShareOver2, f.normalTurn, f.lightTurn, f.viewTurn, f.spotSharpness,
      f.screenRadiusPx, f.edgePx, f.estimatedP99[static_cast<std::size_t>(p.method)], p.z,
      p.peakTruth, p.peakActual, p.variant.samples,
      p.method == ShadingMethod::Gouraud ? toString(p.variant.clamp) : "", e.coveredMean,
      e.coveredP99, f.outlinePx, p.outline.maxPx, p.outline.p99Px, p.outline.meanPx, p.edge.pixels,
      p.edge.mean, p.edge.p99, p.edge.max);
  return row;
}

}  // namespace

void writeTable(const std::filesystem::path& dir, const std::string& name,
                const std::vector<Point>& points) {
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

void writeCrop(const std::filesystem::path& path, const Image& image, int cx, int cy, int w,
               int h) {
  Image crop;
  crop.width = w;
  crop.height = h;
  crop.format = OutputFormat::Rgba8;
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
  writeImage(path, crop);
}

Image truthImage(const oracle::RayCastImage& truth) {
  Image image;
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

}  // namespace facet::study
