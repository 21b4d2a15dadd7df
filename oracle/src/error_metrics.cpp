#include "facet_oracle/error_metrics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace facet::oracle {

namespace {

double percentileOf(std::vector<double>& values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())) - 1.0);
  const std::size_t index = std::min(k, values.size() - 1);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                   values.end());
  return values[index];
}

int quantise(double value) {
  return static_cast<int>(std::lround(std::clamp(value, 0.0, 1.0) * 255.0));
}

}  // namespace

ErrorStats measureError(const facet::Image& actual, const RayCastImage& truth,
                        const glm::vec4& background, int object) {
  assert(actual.width == truth.width && actual.height == truth.height);
  assert(actual.format != facet::OutputFormat::Rgba32F);
  std::array<int, 4> backgroundBytes{};
  for (int c = 0; c < 4; ++c)
    backgroundBytes[static_cast<std::size_t>(c)] = quantise(background[c]);

  ErrorStats stats;
  std::vector<double> interior, silhouette;
  std::array<std::vector<double>, 3> channels;
  double sum = 0.0, sumSquares = 0.0;
  long over2 = 0, silhouetteOver2 = 0;
  std::array<double, 3> channelSum{};
  for (int y = 0; y < truth.height; ++y) {
    for (int x = 0; x < truth.width; ++x) {
      const std::size_t p = truth.index(x, y);
      const std::uint8_t* bytes = &actual.bytes[p * 4];
      bool covered = false;
      for (int c = 0; c < 4; ++c)
        covered |= bytes[c] != backgroundBytes[static_cast<std::size_t>(c)];
      const bool hit = truth.objectId[p] >= 0;
      if (!covered && !hit) continue;
      if (covered != hit) ++stats.coverageMismatch;
      std::array<double, 3> diff{};
      double worst = 0.0;
      for (int c = 0; c < 3; ++c) {
        diff[static_cast<std::size_t>(c)] =
            std::abs(static_cast<double>(bytes[c]) - quantise(truth.color[p][c]));
        worst = std::max(worst, diff[static_cast<std::size_t>(c)]);
      }
      const bool inside =
          truth.interior[p] && covered && (object < 0 || truth.objectId[p] == object);
      if (inside) {
        interior.push_back(worst);
        sum += worst;
        sumSquares += worst * worst;
        over2 += worst > 2.0;
        stats.max = std::max(stats.max, worst);
        for (std::size_t c = 0; c < 3; ++c) {
          channels[c].push_back(diff[c]);
          channelSum[c] += diff[c];
          stats.channelMax[c] = std::max(stats.channelMax[c], diff[c]);
        }
      } else if (object < 0 || truth.objectId[p] == object || truth.objectId[p] < 0) {
        silhouette.push_back(worst);
        silhouetteOver2 += worst > 2.0;
      }
    }
  }
  stats.interiorPixels = static_cast<long>(interior.size());
  stats.silhouettePixels = static_cast<long>(silhouette.size());
  std::vector<double> covered = interior;
  covered.insert(covered.end(), silhouette.begin(), silhouette.end());
  if (!covered.empty()) {
    double s = 0.0;
    for (double v : covered) s += v;
    stats.coveredMean = s / static_cast<double>(covered.size());
    stats.coveredP99 = percentileOf(covered, 0.99);
  }
  if (!interior.empty()) {
    const double n = static_cast<double>(interior.size());
    stats.mean = sum / n;
    stats.rmse = std::sqrt(sumSquares / n);
    stats.shareOver2 = static_cast<double>(over2) / n;
    stats.p99 = percentileOf(interior, 0.99);
    for (std::size_t c = 0; c < 3; ++c) {
      stats.channelMean[c] = channelSum[c] / n;
      stats.channelP99[c] = percentileOf(channels[c], 0.99);
    }
  }
  if (!silhouette.empty()) {
    double s = 0.0;
    for (double v : silhouette) s += v;
    stats.silhouetteMean = s / static_cast<double>(silhouette.size());
    stats.silhouetteShareOver2 =
        static_cast<double>(silhouetteOver2) / static_cast<double>(silhouette.size());
    stats.silhouetteP99 = percentileOf(silhouette, 0.99);
  }
  return stats;
}

std::vector<ObjectError> objectErrors(const facet::Image& actual, const ReferenceImage& reference,
                                      std::size_t objects) {
  std::vector<std::vector<double>> errors(objects);
  for (int y = 2; y + 2 < reference.height; ++y) {
    for (int x = 2; x + 2 < reference.width; ++x) {
      const std::size_t p = reference.index(x, y);
      const int object = reference.objectId[p];
      if (object < 0 || static_cast<std::size_t>(object) >= objects || reference.nearDepthTie[p])
        continue;
      bool inside = true;
      for (int dy = -2; dy <= 2 && inside; ++dy)
        for (int dx = -2; dx <= 2 && inside; ++dx)
          inside = reference.objectId[reference.index(x + dx, y + dy)] == object;
      if (!inside) continue;
      int worst = 0;
      for (std::size_t c = 0; c < 3; ++c)
        worst = std::max(worst,
                         std::abs(int(actual.bytes[4 * p + c]) - int(reference.rgba8[4 * p + c])));
      errors[static_cast<std::size_t>(object)].push_back(worst);
    }
  }
  std::vector<ObjectError> out(objects);
  for (std::size_t o = 0; o < objects; ++o) {
    std::vector<double>& e = errors[o];
    out[o].pixels = static_cast<long>(e.size());
    if (e.size() < 50) continue;
    double sum = 0.0;
    for (double v : e) sum += v;
    std::sort(e.begin(), e.end());
    out[o].p99 = e[static_cast<std::size_t>(std::ceil(0.99 * double(e.size())) - 1.0)];
    out[o].mean = sum / static_cast<double>(e.size());
  }
  return out;
}

}  // namespace facet::oracle
