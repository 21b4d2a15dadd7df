// SPDX-License-Identifier: MIT
#include "io/scene_reader.hpp"
#include "scene_rules/scene_checks.hpp"

namespace facet::io {

namespace {

const Words kMaterialKeys = {"ambient", "diffuse", "specular", "emission", "shininess", "alpha"};

}  // namespace

Material SceneReader::material(const Json& value, const std::string& prefix) const {
  requireObject(value, prefix);
  checkKeys(value, prefix, kMaterialKeys);
  Material m;
  if (const Json* v = find(value, "ambient")) m.ambient = color(*v, jsonMember(prefix, "ambient"));
  if (const Json* v = find(value, "diffuse")) m.diffuse = color(*v, jsonMember(prefix, "diffuse"));
  if (const Json* v = find(value, "specular"))
    m.specular = color(*v, jsonMember(prefix, "specular"));
  if (const Json* v = find(value, "emission"))
    m.emission = color(*v, jsonMember(prefix, "emission"));
  if (const Json* v = find(value, "shininess")) {
    m.shininess = floatNumber(*v, jsonMember(prefix, "shininess"));
  }
  if (const Json* v = find(value, "alpha")) {
    const std::string field = jsonMember(prefix, "alpha");
    const Json* diffuse = find(value, "diffuse");
    if (diffuse && diffuse->is_array() && diffuse->size() == 4) {
      fail(field, *v, "diffuse already gives the alpha as its 4th number; give only one");
    }
    const float alpha = floatNumber(*v, field);
    if (alpha < 0.0f || alpha > 1.0f) fail(field, *v, "must be in [0, 1]");
    m.diffuse.a = alpha;
  }
  detail::checkMaterial(m, source(), prefix);
  return m;
}

void SceneReader::readMaterials(const Json& value, const std::string& prefix) {
  requireObject(value, prefix);
  for (const auto& [name, definition] : value.items()) {
    if (name.empty()) fail(prefix, value, "a material name must not be empty");
    materials_.emplace(name, material(definition, jsonMember(prefix, name)));
  }
}

// "name" of a material in "materials", or an inline material object.
Material SceneReader::materialReference(const Json& value, const std::string& field) const {
  if (value.is_string()) {
    const auto it = materials_.find(value.get_ref<const std::string&>());
    if (it == materials_.end()) {
      std::string known;
      for (const auto& [name, m] : materials_) known += (known.empty() ? "" : ", ") + name;
      fail(field, value,
           "no such material in \"materials\"" +
               (known.empty() ? std::string(" (none defined)") : " (defined: " + known + ")"));
    }
    return it->second;
  }
  if (!value.is_object()) {
    fail(field, value, "expected a material name or an inline material {...}");
  }
  return material(value, field);
}

}  // namespace facet::io
