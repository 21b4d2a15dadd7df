// SPDX-License-Identifier: MIT
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "geometry/number_text.hpp"
#include "gltf/accessors.hpp"

namespace facet::gltf {

// An accessor's min and max (which glTF requires on POSITION and allows on any accessor) against
// its elements: ACCESSOR_MIN_MISMATCH, ACCESSOR_MAX_MISMATCH and
// ACCESSOR_ELEMENT_OUT_OF_MIN/MAX_BOUND. Facet reads no min or max: POSITION's bounds and
// framing come from the vertices themselves, and every other attribute and the indices are
// drawn as their elements are, so a wrong declaration is a note (docs/GLTF.md, "Validation
// rules").
void AccessorReader::checkDeclaredBounds(int accessorIndex, const std::string& usedAt,
                                         const AccessorRule& rule, const char* consequence) {
  if (!boundsChecked_.insert(accessorIndex).second) return;
  const tg::Accessor& accessor = model_.accessors[static_cast<std::size_t>(accessorIndex)];
  if (accessor.minValues.empty() && accessor.maxValues.empty()) return;
  AccessorView v = view(accessorIndex, usedAt, rule);
  v.normalized = false;  // min and max are in the stored values
  const auto n = static_cast<std::size_t>(v.components);
  std::vector<double> low(n, std::numeric_limits<double>::infinity());
  std::vector<double> high(n, -std::numeric_limits<double>::infinity());
  for (std::size_t e = 0; e < v.count; ++e) {
    for (std::size_t c = 0; c < n; ++c) {
      const double x = v.component(e, static_cast<int>(c));
      low[c] = std::min(low[c], x);
      high[c] = std::max(high[c], x);
    }
  }
  const std::string field = at(std::string("accessors"), static_cast<std::size_t>(accessorIndex));
  const auto list = [](const std::vector<double>& values) {
    std::string text = "[";
    for (std::size_t c = 0; c < values.size(); ++c)
      text += (c ? ", " : "") + geometry::numberText(values[c]);
    return text + "]";
  };
  const auto compare = [&](const std::vector<double>& declared, const std::vector<double>& actual,
                           const char* name, bool isMax) {
    if (declared.empty()) return;
    const std::string declaredField = at(field, name) + " = " + list(declared);
    const std::string after = " (" + usedAt + "): " + consequence;
    if (declared.size() != n) {
      warn(declaredField + ": expected " + std::to_string(n) + " numbers" + after);
      return;
    }
    bool outside = false, mismatch = false;
    for (std::size_t c = 0; c < n; ++c) {
      const auto d = static_cast<float>(declared[c]), a = static_cast<float>(actual[c]);
      if (isMax ? a > d : a < d)
        outside = true;
      else if (a != d)
        mismatch = true;
    }
    if (outside)
      warn(declaredField + ": elements lie " + (isMax ? "above" : "below") + " it (the elements' " +
           (isMax ? "maximum " : "minimum ") + list(actual) + ")" + after);
    else if (mismatch)
      warn(declaredField + ": not the elements' " + (isMax ? "maximum " : "minimum ") +
           list(actual) + after);
  };
  compare(accessor.minValues, low, "min", false);
  compare(accessor.maxValues, high, "max", true);
}

}  // namespace facet::gltf
