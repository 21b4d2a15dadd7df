// SPDX-License-Identifier: MIT
#include "render/mesh_validator.hpp"

#include "scene_rules/scene_checks.hpp"

namespace facet::render {

bool MeshValidator::validated(const Mesh* mesh) const {
  const auto found = known_.find(mesh);
  return found != known_.end() && !found->second.expired();
}

void MeshValidator::validate(const Scene& scene, const std::string& source) {
  std::size_t known = 0;
  for (const Object& object : scene.objects) known += validated(object.mesh.get()) ? 1 : 0;
  detail::validateScene(scene, source, [this](const Mesh* mesh) { return validated(mesh); });
  meshChecks_ += scene.objects.size() - known;
  for (const Object& object : scene.objects)
    if (!validated(object.mesh.get())) known_[object.mesh.get()] = object.mesh;
}

void MeshValidator::sweep() {
  std::erase_if(known_, [](const auto& entry) { return entry.second.expired(); });
}

}  // namespace facet::render
