#include "facet_oracle/draw_order.hpp"

#include <algorithm>

#include "facet_oracle/transforms.hpp"

namespace facet::oracle {

std::vector<int> drawOrder(const facet::Scene& scene) {
  const glm::dmat4 view = viewMatrix(scene.camera);
  std::vector<int> opaque;
  std::vector<std::pair<double, int>> translucent;  // (eye z of the origin, object index)
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const facet::Object& object = scene.objects[i];
    if (!object.mesh) continue;
    const int index = static_cast<int>(i);
    if (object.translucent()) {
      const double z = (view * toDouble(object.model) * glm::dvec4(0.0, 0.0, 0.0, 1.0)).z;
      translucent.emplace_back(z, index);
    } else {
      opaque.push_back(index);
    }
  }
  // Farthest (most negative z) first; stable so that equal depths keep scene order.
  std::stable_sort(translucent.begin(), translucent.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& entry : translucent) opaque.push_back(entry.second);
  return opaque;
}

}  // namespace facet::oracle
