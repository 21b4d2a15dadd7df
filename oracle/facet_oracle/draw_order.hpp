// The order the GPU renderer draws a scene's objects in, as the oracle understands the contract.
#pragma once

#include <vector>

#include "facet/scene.hpp"

namespace facet::oracle {

// Indices into scene.objects: first the opaque objects (material.diffuse.a >= 1) in scene
// order, then the translucent ones back to front by the eye-space z of their model's origin
// (View * model * (0,0,0,1); most negative z first; ties keep scene order). Objects whose mesh
// is null are left out, as the renderer skips them.
std::vector<int> drawOrder(const facet::Scene& scene);

}  // namespace facet::oracle
