// SPDX-License-Identifier: MIT
#include "gltf/materials.hpp"

#include <cmath>

#include "geometry/number_text.hpp"

namespace facet::gltf {

const tg::Material& MaterialMapper::gltfMaterial(int index, const std::string& usedAt) const {
  static const tg::Material kDefault;
  if (index >= static_cast<int>(model_.materials.size()))
    fail(at(usedAt, "material"), std::to_string(index), "no such material");
  return index < 0 ? kDefault : model_.materials[static_cast<std::size_t>(index)];
}

std::string MaterialMapper::materialField(int index) {
  return index < 0 ? std::string("(default material)")
                   : at(std::string("materials"), static_cast<std::size_t>(index));
}

const MaterialPlan& MaterialMapper::materialPlan(int index, const std::string& usedAt) {
  const tg::Material& m = gltfMaterial(index, usedAt);
  auto [it, inserted] = plans_.try_emplace(index);
  if (!inserted) return it->second;
  MaterialPlan& plan = it->second;
  const std::string field = materialField(index);
  const tg::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
  const auto use = [&](TextureSlot slot, const std::string& name, int texture, int texCoord,
                       const tg::ExtensionMap& extensions) {
    plan.fields[slot] = at(field, name);
    plan.uses[slot] = textures_.use(texture, texCoord, extensions, plan.fields[slot]);
  };
  use(kBaseColor, "pbrMetallicRoughness.baseColorTexture", pbr.baseColorTexture.index,
      pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions);
  use(kMetallicRoughness, "pbrMetallicRoughness.metallicRoughnessTexture",
      pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
      pbr.metallicRoughnessTexture.extensions);
  use(kNormal, "normalTexture", m.normalTexture.index, m.normalTexture.texCoord,
      m.normalTexture.extensions);
  use(kOcclusion, "occlusionTexture", m.occlusionTexture.index, m.occlusionTexture.texCoord,
      m.occlusionTexture.extensions);
  use(kEmissive, "emissiveTexture", m.emissiveTexture.index, m.emissiveTexture.texCoord,
      m.emissiveTexture.extensions);
  if (plan.uses[kNormal]) {
    const double scale = m.normalTexture.scale;
    if (!std::isfinite(scale) || std::abs(scale) > 1e6)
      fail(at(plan.fields[kNormal], "scale"), geometry::numberText(scale),
           "must be finite (at most 1e6)");
    plan.normalScale = static_cast<float>(scale);
  }
  if (plan.uses[kOcclusion]) {
    const double strength = m.occlusionTexture.strength;
    if (!std::isfinite(strength) || strength < 0.0 || strength > 1.0)
      fail(at(plan.fields[kOcclusion], "strength"), geometry::numberText(strength),
           "must be in [0, 1]");
    plan.occlusionStrength = static_cast<float>(strength);
  }
  return plan;
}

const MaterialFactors& MaterialMapper::factors(int index, const std::string& usedAt) {
  const tg::Material& m = gltfMaterial(index, usedAt);
  auto [it, inserted] = factors_.try_emplace(index);
  if (!inserted) return it->second;
  MaterialFactors& f = it->second;
  const std::string field = materialField(index);
  const tg::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
  auto unit = [&](double v, const std::string& name) {
    if (!std::isfinite(v) || v < 0.0 || v > 1.0)
      fail(name, geometry::numberText(v), "must be in [0, 1]");
    return v;
  };
  if (pbr.baseColorFactor.size() != 4)
    fail(at(field, "pbrMetallicRoughness.baseColorFactor"),
         std::to_string(pbr.baseColorFactor.size()) + " numbers", "expected 4");
  for (int c = 0; c < 4; ++c)
    f.base[c] = unit(pbr.baseColorFactor[static_cast<std::size_t>(c)],
                     at(field, "pbrMetallicRoughness.baseColorFactor"));
  f.metallic = unit(pbr.metallicFactor, at(field, "pbrMetallicRoughness.metallicFactor"));
  f.roughness = unit(pbr.roughnessFactor, at(field, "pbrMetallicRoughness.roughnessFactor"));
  if (!m.emissiveFactor.empty()) {
    if (m.emissiveFactor.size() != 3)
      fail(at(field, "emissiveFactor"), std::to_string(m.emissiveFactor.size()) + " numbers",
           "expected 3");
    for (int c = 0; c < 3; ++c)
      f.emissive[c] =
          unit(m.emissiveFactor[static_cast<std::size_t>(c)], at(field, "emissiveFactor"));
  }
  if (const auto strength = m.extensions.find("KHR_materials_emissive_strength");
      strength != m.extensions.end() && strength->second.Has("emissiveStrength") &&
      strength->second.Get("emissiveStrength").IsNumber()) {
    const double s = strength->second.Get("emissiveStrength").GetNumberAsDouble();
    if (!std::isfinite(s) || s < 0.0)
      fail(at(field, "extensions.KHR_materials_emissive_strength.emissiveStrength"),
           geometry::numberText(s), "must be >= 0");
    f.emissive *= s;
    if (glm::any(glm::greaterThan(f.emissive, glm::dvec3(1.0)))) {
      warn(field + ": emission over 1 is clamped to 1 (the lecture's colours are in [0, 1])");
      f.emissive = glm::min(f.emissive, glm::dvec3(1.0));
    }
  }
  if (m.alphaMode == "BLEND") {
    f.alphaMode = AlphaMode::Blend;
  } else if (m.alphaMode == "MASK") {
    if (!std::isfinite(m.alphaCutoff) || m.alphaCutoff < 0.0)
      fail(at(field, "alphaCutoff"), geometry::numberText(m.alphaCutoff), "must be >= 0");
    f.alphaMode = AlphaMode::Mask;
    f.alphaCutoff = m.alphaCutoff;
  } else if (m.alphaMode != "OPAQUE") {
    fail(at(field, "alphaMode"), "\"" + m.alphaMode + "\"", "expected OPAQUE, MASK or BLEND");
  }
  f.doubleSided = m.doubleSided;
  return f;
}

// The surface material of glTF material `index` for a primitive with (or without) each
// TEXCOORD set, made once and shared: a texture whose set the primitive lacks is dropped.
std::shared_ptr<const SurfaceMaterial> MaterialMapper::surfaceMaterial(int index,
                                                                       const MaterialPlan& plan,
                                                                       const MaterialFactors& f,
                                                                       bool set0, bool set1,
                                                                       const std::string& usedAt) {
  auto& cached = surfaces_[{index, (set0 ? 1 : 0) | (set1 ? 2 : 0)}];
  if (cached) return cached;
  auto surface = std::make_shared<SurfaceMaterial>();
  surface->baseColorFactor = glm::vec4(f.base);
  surface->metallicFactor = static_cast<float>(f.metallic);
  surface->roughnessFactor = static_cast<float>(f.roughness);
  surface->emissiveFactor = glm::vec3(f.emissive);
  surface->normalScale = plan.normalScale;
  surface->occlusionStrength = plan.occlusionStrength;
  surface->alphaMode = f.alphaMode;
  surface->alphaCutoff = static_cast<float>(f.alphaCutoff);
  std::optional<TextureBinding>* slots[kSlotCount] = {&surface->baseColor,
                                                      &surface->metallicRoughness, &surface->normal,
                                                      &surface->occlusion, &surface->emissive};
  for (int slot = 0; slot < kSlotCount; ++slot) {
    const std::optional<gltf::TextureUse>& use = plan.uses[static_cast<std::size_t>(slot)];
    if (!use) continue;
    const std::string& field = plan.fields[static_cast<std::size_t>(slot)];
    if (!(use->texCoord == 0 ? set0 : set1)) {
      warn(field + " reads TEXCOORD_" + std::to_string(use->texCoord) + ", which " + usedAt +
           " lacks: drawn without this texture");
      continue;
    }
    *slots[slot] = textures_.bind(*use, field);
  }
  cached = std::move(surface);
  return cached;
}

// The lecture's fields from the factors (docs/GLTF.md, "Materials"); with a surface material
// COLOR_0 is applied per fragment and not averaged in. Returns false when the primitive is
// not drawn: MASK with one alpha per primitive under the cut-off.
bool MaterialMapper::mapMaterial(const MaterialFactors& f,
                                 std::shared_ptr<const SurfaceMaterial> surface,
                                 bool perFragmentAlpha, MappedMaterial& out) const {
  const glm::dvec4 base = f.base;
  Material& material = out.material;
  // F0 = k_s; the diffuse keeps what the Fresnel term leaves (docs/GLTF.md, "Materials").
  const glm::dvec3 specular = glm::mix(glm::dvec3(0.04), glm::dvec3(base), f.metallic);
  const glm::dvec3 diffuse = glm::dvec3(base) * (1.0 - f.metallic) * (glm::dvec3(1.0) - specular);
  material.diffuse = glm::vec4(glm::vec3(diffuse), 1.0f);
  material.ambient = glm::vec4(glm::vec3(diffuse), 1.0f);
  material.specular = glm::vec4(glm::vec3(specular), 1.0f);
  material.emission = glm::vec4(glm::vec3(f.emissive), 1.0f);
  material.shininess = shininessFromRoughness(static_cast<float>(f.roughness));
  material.surface = std::move(surface);
  if (f.alphaMode == AlphaMode::Blend) {
    material.diffuse.a = static_cast<float>(base.a);
  } else if (f.alphaMode == AlphaMode::Mask && !perFragmentAlpha) {
    // One alpha for the whole primitive: all of it passes the cut-off or none of it does.
    if (base.a < f.alphaCutoff) return false;
  }
  out.twoSided = f.doubleSided;
  out.cull = f.doubleSided ? CullMode::None : CullMode::Back;
  return true;
}

}  // namespace facet::gltf
