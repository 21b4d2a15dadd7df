// SPDX-License-Identifier: MIT
#include "gltf/accessors.hpp"

#include <cmath>
#include <limits>

namespace facet::gltf {

AccessorReader::AccessorReader(const ConvertContext& context) : ConvertPart(context) {
  const auto uses = [&](const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), "KHR_mesh_quantization") != names.end();
  };
  quantization_ = uses(model_.extensionsUsed) || uses(model_.extensionsRequired);
}

AccessorView AccessorReader::view(int accessorIndex, const std::string& usedAt,
                                  const AccessorRule& rule) const {
  if (accessorIndex < 0 || static_cast<std::size_t>(accessorIndex) >= model_.accessors.size())
    fail(usedAt, std::to_string(accessorIndex), "no such accessor");
  const tg::Accessor& accessor = model_.accessors[static_cast<std::size_t>(accessorIndex)];
  const std::string field = at(std::string("accessors"), static_cast<std::size_t>(accessorIndex));
  if (!contains(rule.types, accessor.type)) {
    std::string allowed;
    for (int t : rule.types) allowed += (allowed.empty() ? "" : " or ") + std::string(typeName(t));
    fail(at(field, "type"), typeName(accessor.type),
         "used as " + usedAt + ", which must be " + allowed);
  }
  const int type = accessor.componentType;
  const bool core = contains(rule.componentTypes, type);
  const bool quantized = contains(rule.quantizedComponentTypes, type);
  const bool coreOk = core && normalizationAllowed(rule.normalized, type, accessor.normalized);
  const bool quantizedOk =
      quantization_ && quantized &&
      normalizationAllowed(rule.quantizedNormalized, type, accessor.normalized);
  if (!coreOk && !quantizedOk) {
    if (!core && !quantized)
      fail(at(field, "componentType"), std::to_string(type),
           "not a component type allowed for " + usedAt);
    if (!core && !quantization_)
      fail(at(field, "componentType"), std::to_string(type),
           "allowed for " + usedAt +
               " only with KHR_mesh_quantization, which the file does not use (extensionsUsed)");
    const Normalized failed = core ? rule.normalized : rule.quantizedNormalized;
    if (failed == Normalized::Never)
      fail(at(field, "normalized"), "true", "not allowed for " + usedAt);
    fail(at(field, "normalized"), "false",
         usedAt + " with integer components must be normalized" +
             (quantized && !quantization_ ? " (or the file must use KHR_mesh_quantization)" : ""));
  }
  AccessorView v;
  v.count = accessor.count;
  v.componentType = accessor.componentType;
  v.components = componentsOf(accessor.type);
  v.normalized = accessor.normalized;
  if (v.count == 0) fail(at(field, "count"), "0", "must be at least 1");
  const std::uint64_t elementSize = static_cast<std::uint64_t>(v.components) *
                                    static_cast<std::uint64_t>(componentBytes(v.componentType));
  if (accessor.bufferView < 0) {
    v.stride = static_cast<std::size_t>(elementSize);
    // glTF: an accessor without a buffer view is all zeros, but for its sparse elements.
    if (accessor.sparse.isSparse) applySparse(accessor, field, elementSize, v);
    return v;
  }
  if (static_cast<std::size_t>(accessor.bufferView) >= model_.bufferViews.size())
    fail(at(field, "bufferView"), std::to_string(accessor.bufferView), "no such buffer view");
  const tg::BufferView& bv = model_.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  const std::string viewField =
      at(std::string("bufferViews"), static_cast<std::size_t>(accessor.bufferView));
  if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model_.buffers.size())
    fail(at(viewField, "buffer"), std::to_string(bv.buffer), "no such buffer");
  const std::vector<unsigned char>& data = model_.buffers[static_cast<std::size_t>(bv.buffer)].data;
  const std::uint64_t bufferSize = data.size();
  checkViewInBuffer(bv, viewField, bufferSize);
  const std::uint64_t stride = bv.byteStride ? bv.byteStride : elementSize;
  if (stride < elementSize) {
    fail(at(viewField, "byteStride"), std::to_string(bv.byteStride),
         "smaller than the element it strides over (" + std::to_string(elementSize) + " bytes)");
  }
  // The last element ends at offset + (count - 1) * stride + elementSize, inside the view.
  const std::uint64_t viewLength = bv.byteLength;
  const std::uint64_t offset = accessor.byteOffset;
  const bool fits =
      offset <= viewLength && elementSize <= viewLength - offset &&
      static_cast<std::uint64_t>(v.count - 1) <= (viewLength - offset - elementSize) / stride;
  if (!fits) {
    fail(field,
         "offset " + std::to_string(offset) + ", " + std::to_string(v.count) + " x " +
             std::to_string(elementSize) + " bytes every " + std::to_string(stride),
         "reads past the end of buffer view " + std::to_string(accessor.bufferView) + " (" +
             std::to_string(viewLength) + " bytes)");
  }
  v.data = data.data() + bv.byteOffset + offset;
  v.stride = static_cast<std::size_t>(stride);
  if (accessor.sparse.isSparse) applySparse(accessor, field, elementSize, v);
  return v;
}

void AccessorReader::checkViewInBuffer(const tg::BufferView& bv, const std::string& viewField,
                                       std::uint64_t bufferSize) const {
  if (bv.byteOffset > bufferSize || bv.byteLength > bufferSize - bv.byteOffset) {
    fail(viewField,
         "bytes " + std::to_string(bv.byteOffset) + " + " + std::to_string(bv.byteLength),
         "past the end of buffer " + std::to_string(bv.buffer) + " (" + std::to_string(bufferSize) +
             " bytes)");
  }
}

// `bytes` bytes from `offset` into buffer view `viewIndex`, all checked to lie inside it.
const std::uint8_t* AccessorReader::sparseBytes(int viewIndex, std::uint64_t offset,
                                                std::uint64_t bytes,
                                                const std::string& field) const {
  if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model_.bufferViews.size())
    fail(at(field, "bufferView"), std::to_string(viewIndex), "no such buffer view");
  const tg::BufferView& bv = model_.bufferViews[static_cast<std::size_t>(viewIndex)];
  const std::string viewField = at(std::string("bufferViews"), static_cast<std::size_t>(viewIndex));
  if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model_.buffers.size())
    fail(at(viewField, "buffer"), std::to_string(bv.buffer), "no such buffer");
  const std::vector<unsigned char>& data = model_.buffers[static_cast<std::size_t>(bv.buffer)].data;
  checkViewInBuffer(bv, viewField, data.size());
  if (offset > bv.byteLength || bytes > bv.byteLength - offset)
    fail(field, "offset " + std::to_string(offset) + ", " + std::to_string(bytes) + " bytes",
         "reads past the end of buffer view " + std::to_string(viewIndex) + " (" +
             std::to_string(bv.byteLength) + " bytes)");
  return data.data() + bv.byteOffset + offset;
}

// glTF's sparse accessors: `count` strictly increasing element indices, each below the
// accessor's count, and as many tightly packed elements that replace those of the base.
void AccessorReader::applySparse(const tg::Accessor& accessor, const std::string& field,
                                 std::uint64_t elementSize, AccessorView& v) const {
  const auto& sparse = accessor.sparse;
  const std::string sparseField = at(field, "sparse");
  if (sparse.count < 1 || static_cast<std::size_t>(sparse.count) > accessor.count)
    fail(at(sparseField, "count"), std::to_string(sparse.count),
         "must be in [1, the accessor's count " + std::to_string(accessor.count) + "]");
  const auto count = static_cast<std::uint64_t>(sparse.count);
  const int indexType = sparse.indices.componentType;
  if (indexType != kUnsignedByte && indexType != kUnsignedShort && indexType != kUnsignedInt)
    fail(at(sparseField, "indices.componentType"), std::to_string(indexType),
         "expected 5121, 5123 or 5125 (an unsigned integer type)");
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
    fail(sparseField, "a negative byteOffset", "byte offsets must be >= 0");
  const std::uint64_t indexBytes = static_cast<std::uint64_t>(componentBytes(indexType));
  const std::uint8_t* indices =
      sparseBytes(sparse.indices.bufferView, static_cast<std::uint64_t>(sparse.indices.byteOffset),
                  count * indexBytes, at(sparseField, "indices"));
  v.sparseValues =
      sparseBytes(sparse.values.bufferView, static_cast<std::uint64_t>(sparse.values.byteOffset),
                  count * elementSize, at(sparseField, "values"));
  v.sparseIndices.resize(static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < v.sparseIndices.size(); ++k) {
    const std::uint8_t* p = indices + k * indexBytes;
    std::uint32_t index = 0;
    if (indexType == kUnsignedByte) {
      index = *p;
    } else if (indexType == kUnsignedShort) {
      std::uint16_t u;
      std::memcpy(&u, p, 2);
      index = u;
    } else {
      std::memcpy(&index, p, 4);
    }
    if (index >= accessor.count)
      fail(at(sparseField, "indices"),
           "element " + std::to_string(k) + " = " + std::to_string(index),
           "out of range for the accessor's " + std::to_string(accessor.count) + " elements");
    if (k > 0 && index <= v.sparseIndices[k - 1])
      fail(at(sparseField, "indices"),
           "element " + std::to_string(k) + " = " + std::to_string(index),
           "sparse indices must be strictly increasing");
    v.sparseIndices[k] = index;
  }
}

void AccessorReader::spendVertices(std::uint64_t count, const std::string& field) {
  verticesRead_ += count;
  if (verticesRead_ > options_.limits.maxVertices) {
    fail(field, std::to_string(count) + " elements",
         "the model's vertices exceed the limit of " + std::to_string(options_.limits.maxVertices));
  }
}

template <int N>
std::vector<glm::vec<N, float>> AccessorReader::readVectors(int accessorIndex,
                                                            const std::string& usedAt,
                                                            const AccessorRule& rule,
                                                            std::size_t vertexCount,
                                                            const char* what) {
  const AccessorView v = view(accessorIndex, usedAt, rule);
  if (vertexCount > 0 && v.count != vertexCount)
    fail(usedAt, std::to_string(v.count) + " " + what,
         "needs one per position (" + std::to_string(vertexCount) + ")");
  spendVertices(v.count, usedAt);
  std::vector<glm::vec<N, float>> values(v.count, glm::vec<N, float>(1.0f));
  const int components = std::min(N, v.components);
  for (std::size_t e = 0; e < v.count; ++e) {
    for (int c = 0; c < components; ++c) {
      const double x = v.component(e, c);
      if (!std::isfinite(x) || std::abs(x) > static_cast<double>(std::numeric_limits<float>::max()))
        fail(at(std::string("accessors"), static_cast<std::size_t>(accessorIndex)),
             "element " + std::to_string(e), "not a finite number (" + usedAt + ")");
      values[e][c] = static_cast<float>(x);
    }
  }
  return values;
}

std::vector<glm::vec4> AccessorReader::readColours(int accessorIndex, const std::string& usedAt,
                                                   std::size_t vertexCount) {
  std::vector<glm::vec4> colours =
      readVectors<4>(accessorIndex, usedAt, kColourRule, vertexCount, "colours");
  for (std::size_t e = 0; e < colours.size(); ++e) {
    for (int k = 0; k < 4; ++k) {
      if (colours[e][k] < 0.0f || colours[e][k] > 1.0f)
        fail(at(std::string("accessors"), static_cast<std::size_t>(accessorIndex)),
             "element " + std::to_string(e), "a colour component must be in [0, 1]");
    }
  }
  return colours;
}

// TANGENT: xyz made unit length (a zero one stays zero: the shader then uses the normal), w
// reduced to its sign (glTF: +-1).
std::vector<glm::vec4> AccessorReader::readTangents(int accessorIndex, const std::string& usedAt,
                                                    std::size_t vertexCount) {
  std::vector<glm::vec4> tangents =
      readVectors<4>(accessorIndex, usedAt, kTangentRule, vertexCount, "tangents");
  for (glm::vec4& t : tangents) {
    const glm::vec3 xyz(t);
    const float length = glm::length(xyz);
    const glm::vec3 unit = length > 0.0f && std::isfinite(length) ? xyz / length : glm::vec3(0.0f);
    t = glm::vec4(unit, t.w < 0.0f ? -1.0f : 1.0f);
  }
  return tangents;
}

template std::vector<glm::vec<2, float>> AccessorReader::readVectors<2>(int, const std::string&,
                                                                        const AccessorRule&,
                                                                        std::size_t, const char*);
template std::vector<glm::vec<3, float>> AccessorReader::readVectors<3>(int, const std::string&,
                                                                        const AccessorRule&,
                                                                        std::size_t, const char*);
template std::vector<glm::vec<4, float>> AccessorReader::readVectors<4>(int, const std::string&,
                                                                        const AccessorRule&,
                                                                        std::size_t, const char*);

std::vector<std::uint32_t> AccessorReader::readIndices(int accessorIndex, const std::string& usedAt,
                                                       std::size_t vertexCount) {
  const AccessorView v = view(accessorIndex, usedAt, kIndexRule);
  indicesRead_ += v.count;
  if (indicesRead_ > 3 * options_.limits.maxTriangles + 2)
    fail(usedAt, std::to_string(v.count) + " indices",
         "the model's indices exceed the limit of 3 x " +
             std::to_string(options_.limits.maxTriangles));
  std::vector<std::uint32_t> order;
  order.reserve(v.count);
  for (std::size_t e = 0; e < v.count; ++e) {
    order.push_back(v.index(e));
    if (order[e] >= vertexCount)
      fail(at(std::string("accessors"), static_cast<std::size_t>(accessorIndex)),
           "element " + std::to_string(e) + " = " + std::to_string(order[e]),
           "index out of range for " + std::to_string(vertexCount) + " positions (" + usedAt + ")");
  }
  return order;
}

// Attributes that glTF does not define (MESH_PRIMITIVE_INVALID_ATTRIBUTE) or whose format its
// semantic does not allow, where Facet did not read them (a read one was refused by view()):
// one note each kind, listing them.
void AccessorReader::reportAttributes() const {
  std::vector<std::string> unknown, badFormat;
  for (std::size_t m = 0; m < model_.meshes.size(); ++m) {
    const std::string meshField = at(std::string("meshes"), m);
    for (std::size_t p = 0; p < model_.meshes[m].primitives.size(); ++p) {
      const std::string prefix = at(at(meshField, "primitives"), p) + ".attributes.";
      for (const auto& [name, index] : model_.meshes[m].primitives[p].attributes) {
        if (!name.empty() && name[0] == '_') continue;  // the application's own
        const AccessorRule* rule = attributeRule(name);
        if (!rule) {
          unknown.push_back(prefix + name);
          continue;
        }
        const tg::Accessor& accessor = model_.accessors[static_cast<std::size_t>(index)];
        if (!accepts(accessor, *rule, quantization_))
          badFormat.push_back(prefix + name + " (" + typeName(accessor.type) + ", " +
                              std::to_string(accessor.componentType) +
                              (accessor.normalized ? " normalized" : "") + ")");
      }
    }
  }
  const auto listed = [](const std::vector<std::string>& items) {
    std::string text;
    for (std::size_t i = 0; i < items.size() && i < 8; ++i) text += (i ? ", " : "") + items[i];
    if (items.size() > 8) text += " and " + std::to_string(items.size() - 8) + " more";
    return text;
  };
  if (!unknown.empty())
    warn("attributes glTF does not define (not read; custom ones start with '_'): " +
         listed(unknown));
  if (!badFormat.empty())
    warn("attributes of a type glTF does not allow for them (not read): " + listed(badFormat));
}

}  // namespace facet::gltf
