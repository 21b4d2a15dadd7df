// SPDX-License-Identifier: MIT
// validateScene for every frame, reading each mesh's vertex data once: a mesh that passed once
// is remembered (by address, with a weak_ptr so that a freed mesh whose address is reused is
// checked again) and not read in later frames (detail::validateScene's knownValid). Everything
// else of the scene is checked every frame, in validateScene's own order and with its messages,
// so a bad mesh gives exactly the error validateScene gives. Meshes are immutable once drawn (the
// renderer's GPU copy is made once too). Pure CPU: no device.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>

#include "facet/scene.hpp"

namespace facet::render {

class MeshValidator {
 public:
  // validateScene(scene, source); afterwards every mesh of the scene counts as
  // validated.
  void validate(const Scene& scene, const std::string& source);
  bool validated(const Mesh* mesh) const;
  // Forgets meshes nobody holds any more.
  void sweep();
  // How often a mesh's data has been read, over the validator's life (for
  // tests).
  std::uint64_t meshChecks() const { return meshChecks_; }

 private:
  std::unordered_map<const Mesh*, std::weak_ptr<const Mesh>> known_;
  std::uint64_t meshChecks_ = 0;
};

}  // namespace facet::render
