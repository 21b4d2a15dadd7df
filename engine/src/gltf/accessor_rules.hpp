// SPDX-License-Identifier: MIT
// Which accessors each use may read (docs/GLTF.md, "Accessors"): glTF's own types and component
// types per attribute semantic and for indices, those KHR_mesh_quantization adds, and whether
// integer components must be normalised; plus the sizes and names of glTF's types.
#pragma once

#include <string>
#include <vector>

#include "gltf/tinygltf_config.hpp"

namespace facet::gltf {

int componentBytes(int componentType);  // 0 for an unknown type
int componentsOf(int type);             // 0 for a matrix (never a vertex attribute Facet reads)
const char* typeName(int type);         // "SCALAR", "VEC2", ...

// How an accessor's integer components must be flagged for one use.
enum class Normalized {
  Never,        // indices
  ForIntegers,  // integer components must be normalized (colours, core texture coordinates)
  Either,       // normalized or not (KHR_mesh_quantization's positions and texture coordinates)
};

// The types and component types one use of an accessor allows: glTF's own, and those that
// KHR_mesh_quantization adds when the file uses it.
struct AccessorRule {
  std::vector<int> types;
  std::vector<int> componentTypes;
  Normalized normalized = Normalized::ForIntegers;
  std::vector<int> quantizedComponentTypes;
  Normalized quantizedNormalized = Normalized::Either;
};

inline constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
inline constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
inline constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
inline constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
inline constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
inline constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;

extern const AccessorRule kPositionRule;
extern const AccessorRule kNormalRule;
extern const AccessorRule kTangentRule;
extern const AccessorRule kTexcoordRule;
extern const AccessorRule kColourRule;
extern const AccessorRule kIndexRule;
extern const AccessorRule kJointsRule;
extern const AccessorRule kWeightsRule;

// glTF's attribute semantics: the names, and TEXCOORD_n, COLOR_n, JOINTS_n, WEIGHTS_n with n
// written without leading zeros; the rule of each (nullptr: a name glTF does not define, which
// is MESH_PRIMITIVE_INVALID_ATTRIBUTE; names starting with '_' are the application's own).
const AccessorRule* attributeRule(const std::string& name);

bool contains(const std::vector<int>& list, int value);
bool normalizationAllowed(Normalized rule, int componentType, bool normalized);

// Whether `accessor` has a type and component type that `rule` allows (what
// AccessorReader::view() checks); `quantization`: the file uses KHR_mesh_quantization.
bool accepts(const tinygltf::Accessor& accessor, const AccessorRule& rule, bool quantization);

}  // namespace facet::gltf
