#include "image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <vector>

namespace facet::test {
namespace {

double expectedChannel(const oracle::ReferenceImage& ref, std::size_t pixelIndex, int c,
                       OutputFormat format) {
  if (format == OutputFormat::Rgba32F) return ref.color[pixelIndex][c];
  return ref.rgba8[pixelIndex * 4 + static_cast<std::size_t>(c)] / 255.0;
}

// The pixels compared with the edge tolerance: next to a triangle edge or silhouette, and within
// one pixel of a masked fragment whose alpha lay at its cut-off (the device's filtered alpha may
// fall on the other side: the mask's outline is a coverage edge like any other).
std::vector<std::uint8_t> edgeMask(const oracle::ReferenceImage& ref) {
  std::vector<std::uint8_t> mask = ref.nearEdge;
  if (ref.nearAlphaCutoff.size() != mask.size()) return mask;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      if (!ref.nearAlphaCutoff[ref.index(x, y)]) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < ref.width && ny < ref.height) mask[ref.index(nx, ny)] = 1;
        }
    }
  return mask;
}

}  // namespace

std::string Comparison::summary() const {
  std::ostringstream out;
  out << "interior " << interiorPixels << " px: " << interiorOverClose << " over 2/255, "
      << interiorOverMax << " over 8/255, max " << interiorMaxDiff << "/255, mean "
      << interiorMeanDiff << "/255; edges " << edgePixels << " px: " << edgeOverMax
      << " over 8/255";
  return out.str();
}

Comparison compare(const Image& actual, const oracle::ReferenceImage& expected,
                   const Tolerance& tolerance) {
  Comparison result;
  double sum = 0.0;
  const std::vector<std::uint8_t> edges = edgeMask(expected);
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * actual.width + x;
      double diff = 0.0;
      for (int c = 0; c < 4; ++c) {
        double d =
            std::abs(actual.channel(x, y, c) - expectedChannel(expected, i, c, actual.format)) *
            255.0;
        // 8-bit values differ by whole steps: (a - b) / 255 * 255 may round to 2 + 1 ulp.
        if (actual.format != OutputFormat::Rgba32F) d = std::round(d);
        diff = std::isnan(d) ? std::numeric_limits<double>::infinity() : std::max(diff, d);
      }
      if (edges[i]) {
        ++result.edgePixels;
        if (diff > tolerance.edgeMax) ++result.edgeOverMax;
      } else {
        ++result.interiorPixels;
        sum += diff;
        result.interiorMaxDiff = std::max(result.interiorMaxDiff, diff);
        if (diff > tolerance.interiorClose) ++result.interiorOverClose;
        if (diff > tolerance.interiorMax) ++result.interiorOverMax;
      }
    }
  }
  if (result.interiorPixels > 0)
    result.interiorMeanDiff = sum / static_cast<double>(result.interiorPixels);
  return result;
}

std::string currentTestName() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
  return name;
}

std::string writeFailureImages(const std::string& name, const Image& actual,
                               const oracle::ReferenceImage& expected) {
  const std::filesystem::path dir = "test-failures";
  std::filesystem::create_directories(dir);
  const std::vector<std::uint8_t> edges = edgeMask(expected);
  Image expectedImage;
  expectedImage.width = actual.width;
  expectedImage.height = actual.height;
  Image diffImage = expectedImage;
  const std::size_t pixels = static_cast<std::size_t>(actual.width) * actual.height;
  expectedImage.bytes.resize(pixels * 4);
  diffImage.bytes.resize(pixels * 4);
  Image actual8 = actual;
  if (actual.format == OutputFormat::Rgba32F) {
    actual8.format = OutputFormat::Rgba8;
    actual8.bytes.resize(pixels * 4);
    actual8.floats.clear();
  }
  for (std::size_t i = 0; i < pixels; ++i) {
    const int x = static_cast<int>(i % static_cast<std::size_t>(actual.width));
    const int y = static_cast<int>(i / static_cast<std::size_t>(actual.width));
    double diff = 0.0;
    for (int c = 0; c < 4; ++c) {
      const double e = expectedChannel(expected, i, c, actual.format);
      const double a = actual.channel(x, y, c);
      diff = std::max(diff, std::abs(a - e) * 255.0);
      expectedImage.bytes[i * 4 + c] =
          static_cast<std::uint8_t>(std::lround(std::clamp(e, 0.0, 1.0) * 255.0));
      actual8.bytes[i * 4 + c] =
          static_cast<std::uint8_t>(std::lround(std::clamp(a, 0.0, 1.0) * 255.0));
    }
    // Diff: grey level = 16x the difference; red where an interior pixel exceeds 2/255, blue
    // tint on pixels next to edges.
    const auto level = static_cast<std::uint8_t>(std::min(255.0, diff * 16.0));
    const bool edge = edges[i] != 0;
    diffImage.bytes[i * 4 + 0] = (!edge && diff > 2.0) ? 255 : level;
    diffImage.bytes[i * 4 + 1] = (!edge && diff > 2.0) ? 0 : level;
    diffImage.bytes[i * 4 + 2] = edge ? std::max<std::uint8_t>(level, 64) : level;
    diffImage.bytes[i * 4 + 3] = 255;
  }
  const std::string base = (dir / name).string();
  writeImage(base + "-actual.png", actual8);
  writeImage(base + "-expected.png", expectedImage);
  writeImage(base + "-diff.png", diffImage);
  return std::filesystem::absolute(base + "-{actual,expected,diff}.png").string();
}

::testing::AssertionResult matchesReference(const Image& actual,
                                            const oracle::ReferenceImage& expected,
                                            const Tolerance& tolerance) {
  if (actual.width != expected.width || actual.height != expected.height)
    return ::testing::AssertionFailure() << "size differs";
  const Comparison c = compare(actual, expected, tolerance);
  const bool interiorOk =
      c.interiorPixels > 0 &&
      static_cast<double>(c.interiorPixels - c.interiorOverClose) >=
          tolerance.interiorShareClose * static_cast<double>(c.interiorPixels) &&
      c.interiorMaxDiff <= tolerance.interiorMax;
  const bool edgeOk = static_cast<double>(c.edgeOverMax) <=
                      tolerance.edgeShareOver * static_cast<double>(c.edgePixels);
  if (interiorOk && edgeOk) return ::testing::AssertionSuccess() << c.summary();
  return ::testing::AssertionFailure()
         << c.summary() << "; images: " << writeFailureImages(currentTestName(), actual, expected);
}

Rgba8 pixel(const Image& image, int x, int y) {
  auto v = [&](int c) { return static_cast<int>(std::lround(image.channel(x, y, c) * 255.0)); };
  return {v(0), v(1), v(2), v(3)};
}

}  // namespace facet::test
