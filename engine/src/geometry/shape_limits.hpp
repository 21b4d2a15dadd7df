// The ranges the procedural shapes accept, in one place, so that the shape builders and the
// scene loader (which reports the same rule against the scene file's field) agree. The upper
// caps only keep memory sane: each one allows far more triangles than a picture needs (a
// 4096 x 2048 sphere is 16.8 M triangles, about 400 MB of vertex and index data).
#pragma once

#include <string>

namespace facet::geometry {

struct IntRange {
  int min;
  int max;
};

inline constexpr IntRange kSphereSegments{3, 4096};
inline constexpr IntRange kSphereRings{2, 2048};
inline constexpr IntRange kPlaneDivisions{1, 2048};
inline constexpr IntRange kTorusMajorSegments{3, 4096};
inline constexpr IntRange kTorusMinorSegments{3, 2048};
inline constexpr IntRange kBezierLevel{1, 256};
// A patch set from a file may have more patches than the teapot; this bounds the tessellated
// vertex count so that 32-bit indices and memory stay safe.
inline constexpr long long kMaxTessellatedVertices = 1LL << 26;

// Throw facet::InputError(source, field, value, why) when the value is outside the rule.
void requireInRange(int value, IntRange range, const std::string& source, const std::string& field);
// Finite and > 0.
void requirePositive(float value, const std::string& source, const std::string& field);

}  // namespace facet::geometry
