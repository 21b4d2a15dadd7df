// SPDX-License-Identifier: MIT
#include "render/mesh_validator.hpp"

namespace facet::render {

bool MeshValidator::validated(const Mesh* mesh) const {
  const auto found = known_.find(mesh);
  return found != known_.end() && !found->second.expired();
}

void MeshValidator::validate(const Scene& scene, const std::string& source) {
  std::size_t known = 0;
  for (const Object& object : scene.objects) known += validated(object.mesh.get()) ? 1 : 0;
  if (known == 0) {
    validateScene(scene, source);
  } else {
    // The rules live in validateScene alone; a mesh that already passed them is
    // replaced by an empty one (which passes trivially), so its vertices are
    // not read again. Copying the scene costs per object, never per vertex.
    static const std::shared_ptr<const Mesh> standIn = std::make_shared<const Mesh>();
    Scene checked = scene;
    for (Object& object : checked.objects)
      if (validated(object.mesh.get())) object.mesh = standIn;
    validateScene(checked, source);
  }
  meshChecks_ += scene.objects.size() - known;
  for (const Object& object : scene.objects)
    if (!validated(object.mesh.get())) known_[object.mesh.get()] = object.mesh;
}

void MeshValidator::sweep() {
  std::erase_if(known_, [](const auto& entry) { return entry.second.expired(); });
}

}  // namespace facet::render
