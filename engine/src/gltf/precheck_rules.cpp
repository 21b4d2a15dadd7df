// SPDX-License-Identifier: MIT
#include "gltf/precheck_rules.hpp"

#include <algorithm>
#include <iterator>

namespace facet::gltf::precheck {

namespace {

// Extensions that Facet implements; a file that requires any other one is refused, as the glTF
// specification asks.
const std::string_view kSupportedRequiredExtensions[] = {
    "KHR_lights_punctual",
    "KHR_materials_emissive_strength",
    "KHR_texture_transform",
    "KHR_mesh_quantization",
};

const std::string_view kAccessorTypes[] = {"SCALAR", "VEC2", "VEC3", "VEC4",
                                           "MAT2",   "MAT3", "MAT4"};

}  // namespace

bool isIntegerMember(std::string_view key) {
  static const std::string_view kMembers[] = {
      "buffer",     "bufferView", "byteLength",    "byteOffset",
      "byteStride", "camera",     "componentType", "count",
      "index",      "indices",    "input",         "inverseBindMatrices",
      "light",      "magFilter",  "material",      "mesh",
      "minFilter",  "mode",       "node",          "output",
      "sampler",    "scene",      "skeleton",      "skin",
      "source",     "target",     "texCoord",      "wrapS",
      "wrapT"};
  return std::find(std::begin(kMembers), std::end(kMembers), key) != std::end(kMembers);
}

bool isIntegerArray(std::string_view key) {
  return key == "children" || key == "nodes" || key == "joints";
}

Kind entryKind(std::string_view topLevelArray) {
  if (topLevelArray == "nodes") return Kind::Node;
  if (topLevelArray == "materials") return Kind::Material;
  if (topLevelArray == "meshes") return Kind::Mesh;
  if (topLevelArray == "textures") return Kind::Texture;
  if (topLevelArray == "buffers") return Kind::Buffer;
  if (topLevelArray == "bufferViews") return Kind::BufferView;
  return Kind::Other;
}

Kind memberKind(Kind owner, std::string_view key) {
  if (key == "attributes") return Kind::IndexMap;
  // The material extensions' textures (sheenColorTexture, clearcoatNormalTexture, ...) are
  // textureInfos, where KHR_texture_transform is in its place.
  constexpr std::string_view kTexture = "Texture";
  if (owner == Kind::MaterialExtension && key.size() > kTexture.size() &&
      key.substr(key.size() - kTexture.size()) == kTexture)
    return Kind::TextureInfo;
  if (owner == Kind::Material && key == "pbrMetallicRoughness") return Kind::PbrMetallicRoughness;
  if (owner == Kind::Material &&
      (key == "normalTexture" || key == "occlusionTexture" || key == "emissiveTexture"))
    return Kind::TextureInfo;
  if (owner == Kind::PbrMetallicRoughness &&
      (key == "baseColorTexture" || key == "metallicRoughnessTexture"))
    return Kind::TextureInfo;
  return Kind::Other;
}

Kind elementKind(Kind owner, std::string_view key) {
  if (owner == Kind::Root) return entryKind(key);
  if (owner == Kind::Mesh && key == "primitives") return Kind::Primitive;
  if (owner == Kind::Primitive && key == "targets") return Kind::IndexMap;
  return Kind::Other;
}

std::optional<std::vector<Kind>> extensionPlaces(std::string_view name) {
  using V = std::vector<Kind>;
  if (name == "KHR_lights_punctual") return V{Kind::Root, Kind::Node};
  if (name == "KHR_texture_transform") return V{Kind::TextureInfo};
  if (name == "KHR_mesh_quantization") return V{};
  if (name == "KHR_draco_mesh_compression") return V{Kind::Primitive};
  if (name == "KHR_texture_basisu" || name == "EXT_texture_webp") return V{Kind::Texture};
  if (name == "EXT_meshopt_compression") return V{Kind::Buffer, Kind::BufferView};
  // Variants list themselves at the root and map materials in the primitives.
  if (name == "KHR_materials_variants") return V{Kind::Root, Kind::Primitive};
  if (name.rfind("KHR_materials_", 0) == 0) return V{Kind::Material};
  return std::nullopt;
}

Kind extensionKind(std::string_view name, Kind owner) {
  if (owner == Kind::Material && name.rfind("KHR_materials_", 0) == 0)
    return Kind::MaterialExtension;
  return Kind::Other;
}

bool isAccessorType(const std::string& type) {
  return std::find(std::begin(kAccessorTypes), std::end(kAccessorTypes), type) !=
         std::end(kAccessorTypes);
}

bool isSupportedRequiredExtension(const std::string& name) {
  return std::find(std::begin(kSupportedRequiredExtensions), std::end(kSupportedRequiredExtensions),
                   name) != std::end(kSupportedRequiredExtensions);
}

std::string unsupportedExtensionReason(const std::string& name) {
  const std::string base = "a required extension that Facet does not implement";
  if (name == "KHR_draco_mesh_compression") return base + " (Draco-compressed meshes)";
  if (name == "EXT_meshopt_compression") return base + " (meshoptimizer-compressed buffers)";
  if (name == "KHR_texture_basisu") return base + " (KTX2 / Basis Universal textures)";
  if (name == "EXT_texture_webp") return base + " (WebP textures)";
  return base;
}

}  // namespace facet::gltf::precheck
