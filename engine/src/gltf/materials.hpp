// SPDX-License-Identifier: MIT
// glTF materials onto Facet's (docs/GLTF.md, "Materials"): each material's textureInfos and
// factors are read and checked once, its SurfaceMaterial (textures, factors, alpha mode) made
// once per combination of TEXCOORD sets a primitive has, and the lecture's Material fields
// derived from the factors.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <glm/glm.hpp>

#include "facet/scene.hpp"
#include "facet/texture.hpp"
#include "gltf/convert_context.hpp"
#include "gltf/textures.hpp"

namespace facet::gltf {

// The material's textures as the file names them (before any primitive is known), and which
// TEXCOORD sets they read.
enum TextureSlot { kBaseColor, kMetallicRoughness, kNormal, kOcclusion, kEmissive, kSlotCount };

struct MaterialPlan {
  std::array<std::optional<gltf::TextureUse>, kSlotCount> uses;
  std::array<std::string, kSlotCount> fields;
  float normalScale = 1.0f;
  float occlusionStrength = 1.0f;
  bool readsSet(int set) const {
    return std::any_of(uses.begin(), uses.end(),
                       [&](const auto& use) { return use && use->texCoord == set; });
  }
};

// A material's factors, checked once.
struct MaterialFactors {
  glm::dvec4 base{1.0};
  double metallic = 1.0;
  double roughness = 1.0;
  glm::dvec3 emissive{0.0};
  AlphaMode alphaMode = AlphaMode::Opaque;
  double alphaCutoff = 0.5;
  bool doubleSided = false;
};

// What a primitive's material becomes on the Object that draws it.
struct MappedMaterial {
  Material material;
  bool twoSided = false;
  CullMode cull = CullMode::Back;
};

class MaterialMapper : ConvertPart {
 public:
  MaterialMapper(const ConvertContext& context, TextureTable& textures)
      : ConvertPart(context), textures_(textures) {}

  // The material's textureInfos, parsed once per material (-1: glTF's default material).
  const MaterialPlan& materialPlan(int index, const std::string& usedAt);
  // The material's factors, checked once per material.
  const MaterialFactors& factors(int index, const std::string& usedAt);
  std::shared_ptr<const SurfaceMaterial> surfaceMaterial(int index, const MaterialPlan& plan,
                                                         const MaterialFactors& f, bool set0,
                                                         bool set1, const std::string& usedAt);
  bool mapMaterial(const MaterialFactors& f, std::shared_ptr<const SurfaceMaterial> surface,
                   bool perFragmentAlpha, MappedMaterial& out) const;

 private:
  const tg::Material& gltfMaterial(int index, const std::string& usedAt) const;
  static std::string materialField(int index);

  TextureTable& textures_;
  std::map<int, MaterialPlan> plans_;
  std::map<int, MaterialFactors> factors_;
  std::map<std::pair<int, int>, std::shared_ptr<const SurfaceMaterial>> surfaces_;
};

}  // namespace facet::gltf
