// SPDX-License-Identifier: MIT
// Reading a glTF accessor: every byte range bounds-checked before an element is read (buffer
// views, strides, sparse indices and values), the type checked against its use
// (accessor_rules.hpp), normalised integers and KHR_mesh_quantization's types converted to
// floats, every value finite, and the model's vertex and index budgets spent as it reads.
// Declared min and max are compared with the elements (accessor_bounds.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gltf/accessor_rules.hpp"
#include "gltf/convert_context.hpp"

namespace facet::gltf {

// A checked window onto an accessor's elements: every byte it can reach is inside its buffer.
// A sparse accessor's substituted elements come from `sparseValues`, found by binary search in
// its strictly increasing `sparseIndices`.
struct AccessorView {
  const std::uint8_t* data = nullptr;  // null: no buffer view, every element is zero
  std::size_t count = 0;
  std::size_t stride = 0;
  int componentType = 0;
  int components = 0;
  bool normalized = false;
  std::vector<std::uint32_t> sparseIndices;
  const std::uint8_t* sparseValues = nullptr;  // sparseIndices.size() tightly packed elements

  // The bytes of one element, or null for an element that is zero.
  const std::uint8_t* element(std::size_t e) const {
    if (!sparseIndices.empty()) {
      const auto it = std::lower_bound(sparseIndices.begin(), sparseIndices.end(), e);
      if (it != sparseIndices.end() && *it == e) {
        const auto k = static_cast<std::size_t>(it - sparseIndices.begin());
        return sparseValues + k * static_cast<std::size_t>(components) *
                                  static_cast<std::size_t>(componentBytes(componentType));
      }
    }
    return data ? data + e * stride : nullptr;
  }

  double component(std::size_t e, int c) const {
    const std::uint8_t* base = element(e);
    if (!base) return 0.0;
    const std::uint8_t* p = base + static_cast<std::size_t>(c) * componentBytes(componentType);
    switch (componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return static_cast<double>(f);
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? *p / 255.0 : *p;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t u;
        std::memcpy(&u, p, 2);
        return normalized ? u / 65535.0 : u;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t u;
        std::memcpy(&u, p, 4);
        return u;
      }
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        std::int8_t s;
        std::memcpy(&s, p, 1);
        return normalized ? std::max(s / 127.0, -1.0) : s;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t s;
        std::memcpy(&s, p, 2);
        return normalized ? std::max(s / 32767.0, -1.0) : s;
      }
      default:
        return 0.0;
    }
  }
  std::uint32_t index(std::size_t e) const {
    const std::uint8_t* p = element(e);
    if (!p) return 0;
    switch (componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return *p;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t u;
        std::memcpy(&u, p, 2);
        return u;
      }
      default: {
        std::uint32_t u;
        std::memcpy(&u, p, 4);
        return u;
      }
    }
  }
};

class AccessorReader : ConvertPart {
 public:
  explicit AccessorReader(const ConvertContext& context);

  bool quantization() const { return quantization_; }

  // The checked view of accessor `accessorIndex` as used at `usedAt` (a field such as
  // "meshes[0].primitives[1].attributes.NORMAL") under `rule`.
  AccessorView view(int accessorIndex, const std::string& usedAt, const AccessorRule& rule) const;

  // The accessor's elements as N floats each (a VEC3 read into 4 gets w = 1), every value
  // finite; `vertexCount` > 0: one per position.
  template <int N>
  std::vector<glm::vec<N, float>> readVectors(int accessorIndex, const std::string& usedAt,
                                              const AccessorRule& rule, std::size_t vertexCount,
                                              const char* what);
  std::vector<glm::vec4> readColours(int accessorIndex, const std::string& usedAt,
                                     std::size_t vertexCount);
  std::vector<glm::vec4> readTangents(int accessorIndex, const std::string& usedAt,
                                      std::size_t vertexCount);
  // A primitive's indices, each below `vertexCount`, counted against the model's index budget.
  std::vector<std::uint32_t> readIndices(int accessorIndex, const std::string& usedAt,
                                         std::size_t vertexCount);

  // The accessor's declared min and max against its elements (accessor_bounds.cpp), once per
  // accessor, as `rule` reads it; a disagreement is a note ending in `consequence` (what
  // Facet uses instead).
  void checkDeclaredBounds(int accessorIndex, const std::string& usedAt, const AccessorRule& rule,
                           const char* consequence);

  // One note for the attributes glTF does not define and one for those of a format their
  // semantic does not allow, where Facet did not read them.
  void reportAttributes() const;

 private:
  void checkViewInBuffer(const tg::BufferView& bv, const std::string& viewField,
                         std::uint64_t bufferSize) const;
  const std::uint8_t* sparseBytes(int viewIndex, std::uint64_t offset, std::uint64_t bytes,
                                  const std::string& field) const;
  void applySparse(const tg::Accessor& accessor, const std::string& field,
                   std::uint64_t elementSize, AccessorView& v) const;
  void spendVertices(std::uint64_t count, const std::string& field);

  bool quantization_ = false;    // the file uses KHR_mesh_quantization
  std::set<int> boundsChecked_;  // accessors whose min and max were compared
  std::uint64_t verticesRead_ = 0;
  std::uint64_t indicesRead_ = 0;
};

}  // namespace facet::gltf
