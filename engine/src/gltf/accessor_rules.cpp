// SPDX-License-Identifier: MIT
#include "gltf/accessor_rules.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace facet::gltf {

int componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int componentsOf(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    default:
      return 0;
  }
}

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    default:
      return "a matrix";
  }
}

const AccessorRule kPositionRule{{TINYGLTF_TYPE_VEC3},
                                 {kFloat},
                                 Normalized::ForIntegers,
                                 {kByte, kUnsignedByte, kShort, kUnsignedShort},
                                 Normalized::Either};
const AccessorRule kNormalRule{{TINYGLTF_TYPE_VEC3},
                               {kFloat},
                               Normalized::ForIntegers,
                               {kByte, kShort},
                               Normalized::ForIntegers};
const AccessorRule kTangentRule{{TINYGLTF_TYPE_VEC4},
                                {kFloat},
                                Normalized::ForIntegers,
                                {kByte, kShort},
                                Normalized::ForIntegers};
const AccessorRule kTexcoordRule{{TINYGLTF_TYPE_VEC2},
                                 {kFloat, kUnsignedByte, kUnsignedShort},
                                 Normalized::ForIntegers,
                                 {kByte, kUnsignedByte, kShort, kUnsignedShort},
                                 Normalized::Either};
const AccessorRule kColourRule{{TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                               {kFloat, kUnsignedByte, kUnsignedShort},
                               Normalized::ForIntegers,
                               {},
                               Normalized::Either};
const AccessorRule kIndexRule{{TINYGLTF_TYPE_SCALAR},
                              {kUnsignedByte, kUnsignedShort, kUnsignedInt},
                              Normalized::Never,
                              {},
                              Normalized::Never};

const AccessorRule kJointsRule{{TINYGLTF_TYPE_VEC4},
                               {kUnsignedByte, kUnsignedShort},
                               Normalized::Never,
                               {},
                               Normalized::Never};
const AccessorRule kWeightsRule{{TINYGLTF_TYPE_VEC4},
                                {kFloat, kUnsignedByte, kUnsignedShort},
                                Normalized::ForIntegers,
                                {},
                                Normalized::ForIntegers};

const AccessorRule* attributeRule(const std::string& name) {
  if (name == "POSITION") return &kPositionRule;
  if (name == "NORMAL") return &kNormalRule;
  if (name == "TANGENT") return &kTangentRule;
  const auto set = [&](const char* prefix) {
    const std::size_t n = std::strlen(prefix);
    if (name.compare(0, n, prefix) != 0 || name.size() == n) return false;
    if (name[n] == '0') return name.size() == n + 1;
    return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(n), name.end(),
                       [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
  };
  if (set("TEXCOORD_")) return &kTexcoordRule;
  if (set("COLOR_")) return &kColourRule;
  if (set("JOINTS_")) return &kJointsRule;
  if (set("WEIGHTS_")) return &kWeightsRule;
  return nullptr;
}

bool contains(const std::vector<int>& list, int value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

bool normalizationAllowed(Normalized rule, int componentType, bool normalized) {
  switch (rule) {
    case Normalized::Never:
      return !normalized;
    case Normalized::ForIntegers:
      return componentType == kFloat || normalized;
    case Normalized::Either:
      break;
  }
  return true;
}

bool accepts(const tinygltf::Accessor& accessor, const AccessorRule& rule, bool quantization) {
  if (!contains(rule.types, accessor.type)) return false;
  const int type = accessor.componentType;
  return (contains(rule.componentTypes, type) &&
          normalizationAllowed(rule.normalized, type, accessor.normalized)) ||
         (quantization && contains(rule.quantizedComponentTypes, type) &&
          normalizationAllowed(rule.quantizedNormalized, type, accessor.normalized));
}

}  // namespace facet::gltf
