// Bicubic Bezier patches: the strict ".bpt" parser and the tessellator with analytic normals.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/geometric.hpp>

#include "facet/errors.hpp"
#include "facet/mesh.hpp"
#include "geometry/bezier_eval.hpp"
#include "geometry/shape_limits.hpp"

namespace facet {
namespace {

// ---- Parsing ------------------------------------------------------------------------------

constexpr std::size_t kMaxPatches = 1u << 20;
constexpr std::size_t kQuotedLineLength = 60;

// Splits a text into lines, remembering 1-based line numbers; blank lines are skipped, a
// trailing '\r' (a file written on Windows) is dropped.
class LineReader {
 public:
  LineReader(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  // The next non-blank line split into tokens; false at the end of the text.
  bool next(std::vector<std::string_view>& tokens) {
    while (position_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', position_), text_.size());
      std::string_view line(text_.data() + position_, end - position_);
      position_ = end + 1;
      ++lineNumber_;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      line_ = line;
      tokens.clear();
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
      }
      if (!tokens.empty()) return true;
    }
    line_ = {};
    ++lineNumber_;  // "the line after the last one"
    return false;
  }

  [[noreturn]] void fail(const std::string& why, bool atEnd = false) const {
    std::string value;
    if (atEnd) {
      value = "<end of text>";
    } else {
      value = "\"" + std::string(line_.substr(0, kQuotedLineLength)) +
              (line_.size() > kQuotedLineLength ? "...\"" : "\"");
    }
    throw InputError(source_, "line " + std::to_string(lineNumber_), value, why);
  }

 private:
  const std::string& text_;
  const std::string& source_;
  std::size_t position_ = 0;
  std::size_t lineNumber_ = 0;
  std::string_view line_;
};

bool parseDouble(std::string_view token, double& value) {
  // from_chars does not accept a leading '+'; the data sets never write one.
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  return result.ec == std::errc() && result.ptr == token.data() + token.size() &&
         std::isfinite(value);
}

bool parseCount(std::string_view token, std::size_t& value) {
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  return result.ec == std::errc() && result.ptr == token.data() + token.size();
}

// ---- Evaluation ---------------------------------------------------------------------------

struct Bernstein {
  double b[4];   // the cubic Bernstein basis at t
  double db[4];  // its derivative
};

Bernstein bernstein(double t) {
  const double s = 1.0 - t;
  return {{s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t},
          {-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t}};
}

struct SurfacePoint {
  glm::dvec3 position, du, dv;
};

// Control point (row, column) is patch[4 * row + column]; u runs along the rows (the first
// index), v along the columns.
SurfacePoint evaluate(const std::array<glm::dvec3, 16>& patch, double u, double v) {
  const Bernstein bu = bernstein(u);
  const Bernstein bv = bernstein(v);
  SurfacePoint point{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      const glm::dvec3& c = patch[static_cast<std::size_t>(4 * row + column)];
      point.position += bu.b[row] * bv.b[column] * c;
      point.du += bu.db[row] * bv.b[column] * c;
      point.dv += bu.b[row] * bv.db[column] * c;
    }
  }
  return point;
}

// The outward surface normal is cross(dB/dv, dB/du) for the teapot data (its patches run
// clockwise in (u, v) seen from outside); see the winding note in tessellateBezierPatches.
glm::dvec3 rawNormal(const SurfacePoint& point) {
  return glm::cross(point.dv, point.du);
}

// The unit normal at (u, v). Where an edge of the patch collapses to a point (the teapot's
// bottom centre and lid top) the derivative along that edge vanishes and the cross product is
// zero; the normal there is the limit from inside the patch, taken by stepping a little towards
// the patch interior in u, then in v, then in both, with growing steps.
glm::dvec3 unitNormal(const std::array<glm::dvec3, 16>& patch, double u, double v,
                      double degenerateLength) {
  const glm::dvec3 n = rawNormal(evaluate(patch, u, v));
  if (glm::length(n) > degenerateLength) return glm::normalize(n);
  for (double step : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
    const double insideU = u < 0.5 ? u + step : u - step;
    const double insideV = v < 0.5 ? v + step : v - step;
    for (const auto& [pu, pv] :
         {std::pair{insideU, v}, std::pair{u, insideV}, std::pair{insideU, insideV}}) {
      const glm::dvec3 limit = rawNormal(evaluate(patch, pu, pv));
      if (glm::length(limit) > degenerateLength) return glm::normalize(limit);
    }
  }
  return glm::dvec3(0.0);  // a patch collapsed to a curve or a point: no normal anywhere
}

// (x, y, z) -> (x, z, -y): a rotation of -90 degrees about X (determinant +1), so the winding
// and the handedness are kept while Z-up becomes Y-up.
void toYUp(std::array<glm::dvec3, 16>& patch) {
  for (glm::dvec3& c : patch) c = glm::dvec3(c.x, c.z, -c.y);
}

// "Zero" for the cross product, relative to the patch's size (the cross product of two
// derivatives scales with its square).
double degenerateLengthOf(const std::array<glm::dvec3, 16>& patch) {
  glm::dvec3 low = patch[0], high = patch[0];
  for (const glm::dvec3& c : patch) {
    low = glm::min(low, c);
    high = glm::max(high, c);
  }
  const double extent = glm::length(high - low);
  return 1e-10 * extent * extent;
}

}  // namespace

namespace geometry {

BezierSample evaluateBezierPatch(const BezierPatchSet& patches, std::size_t index, double u,
                                 double v, bool zUpToYUp) {
  std::array<glm::dvec3, 16> patch = patches.patches.at(index);
  if (zUpToYUp) toYUp(patch);
  const SurfacePoint point = evaluate(patch, u, v);
  return {point.position, point.du, point.dv, unitNormal(patch, u, v, degenerateLengthOf(patch))};
}

}  // namespace geometry

BezierPatchSet parseBezierPatches(const std::string& text, const std::string& source) {
  LineReader reader(text, source);
  std::vector<std::string_view> tokens;

  if (!reader.next(tokens)) reader.fail("expected the patch count, found an empty text", true);
  std::size_t count = 0;
  if (tokens.size() != 1 || !parseCount(tokens[0], count)) {
    reader.fail("expected the patch count (one integer)");
  }
  if (count == 0 || count > kMaxPatches) {
    reader.fail("the patch count must be in [1, " + std::to_string(kMaxPatches) + "]");
  }

  BezierPatchSet set;
  set.patches.resize(count);
  for (std::size_t p = 0; p < count; ++p) {
    const std::string which = "patch " + std::to_string(p + 1) + " of " + std::to_string(count);
    if (!reader.next(tokens)) reader.fail("expected the degrees \"3 3\" of " + which, true);
    if (tokens.size() != 2 || tokens[0] != "3" || tokens[1] != "3") {
      reader.fail("expected the degrees \"3 3\" of " + which + " (only bicubic patches)");
    }
    for (std::size_t k = 0; k < 16; ++k) {
      const std::string point = "control point " + std::to_string(k + 1) + " of 16 of " + which;
      if (!reader.next(tokens)) reader.fail("expected " + point, true);
      double xyz[3];
      if (tokens.size() != 3 || !parseDouble(tokens[0], xyz[0]) ||
          !parseDouble(tokens[1], xyz[1]) || !parseDouble(tokens[2], xyz[2])) {
        reader.fail("expected " + point + " as three finite numbers \"x y z\"");
      }
      set.patches[p][k] = glm::dvec3(xyz[0], xyz[1], xyz[2]);
    }
  }
  if (reader.next(tokens)) reader.fail("unexpected text after the last patch");
  return set;
}

Mesh tessellateBezierPatches(const BezierPatchSet& patches, int level, bool zUpToYUp) {
  geometry::requireInRange(level, geometry::kBezierLevel, "tessellateBezierPatches", "shape.level");
  const long long side = level + 1;
  const long long vertexCount = static_cast<long long>(patches.patches.size()) * side * side;
  if (vertexCount > geometry::kMaxTessellatedVertices) {
    throw InputError("tessellateBezierPatches", "shape.level", std::to_string(level),
                     std::to_string(patches.patches.size()) + " patches at this level make " +
                         std::to_string(vertexCount) + " vertices, more than the limit of " +
                         std::to_string(geometry::kMaxTessellatedVertices));
  }

  Mesh mesh;
  mesh.positions.reserve(static_cast<std::size_t>(vertexCount));
  mesh.normals.reserve(static_cast<std::size_t>(vertexCount));
  mesh.indices.reserve(patches.patches.size() * static_cast<std::size_t>(level * level * 6));

  for (std::array<glm::dvec3, 16> patch : patches.patches) {
    if (zUpToYUp) toYUp(patch);
    const double degenerateLength = degenerateLengthOf(patch);

    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (int i = 0; i <= level; ++i) {
      const double u = static_cast<double>(i) / level;
      for (int j = 0; j <= level; ++j) {
        const double v = static_cast<double>(j) / level;
        mesh.positions.push_back(glm::vec3(evaluate(patch, u, v).position));
        mesh.normals.push_back(glm::vec3(unitNormal(patch, u, v, degenerateLength)));
      }
    }
    // Vertex (i, j) is base + i (level + 1) + j. The outward normal is cross(dv, du), so going
    // one step in v and then one in u is counter-clockwise seen from outside: (a, a+1, b) with
    // a+1 one step in v and b one step in u. At a collapsed edge one triangle of each quad has
    // zero area; it is kept (it draws nothing).
    const auto stride = static_cast<std::uint32_t>(side);
    for (int i = 0; i < level; ++i) {
      for (int j = 0; j < level; ++j) {
        const std::uint32_t a =
            base + static_cast<std::uint32_t>(i) * stride + static_cast<std::uint32_t>(j);
        const std::uint32_t b = a + stride;
        mesh.indices.insert(mesh.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
      }
    }
  }
  return mesh;
}

}  // namespace facet
