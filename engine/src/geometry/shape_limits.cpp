#include "geometry/shape_limits.hpp"

#include <cmath>

#include "facet/errors.hpp"
#include "geometry/number_text.hpp"

namespace facet::geometry {

void requireInRange(int value, IntRange range, const std::string& source,
                    const std::string& field) {
  if (value < range.min || value > range.max) {
    throw InputError(source, field, std::to_string(value),
                     "must be an integer in [" + std::to_string(range.min) + ", " +
                         std::to_string(range.max) + "]");
  }
}

void requirePositive(float value, const std::string& source, const std::string& field) {
  if (!std::isfinite(value) || !(value > 0.0f)) {
    throw InputError(source, field, numberText(value), "must be a finite number > 0");
  }
}

}  // namespace facet::geometry
