// The scene Facet draws when given none: the three shading methods side by side, under one spot
// light and one point light, on a floor. Left a sphere drawn flat, middle the teapot drawn
// Gouraud, right the same sphere drawn Phong; shiny materials, so that the faceting, the
// per-vertex highlight and the per-fragment highlight are told apart at a glance. Framed for a
// 16:9 (or wider) image. Written in the scene format itself, so it doubles as an example.
#include <string>

#include "facet/scene_loader.hpp"

namespace facet {

const std::string& defaultSceneJson() {
  static const std::string text = R"json({
  "method": "phong",
  "background": [0.08, 0.09, 0.12],
  "ambient": [0.2, 0.2, 0.2],
  "camera": {
    "position": [0, 2.6, 7.5], "target": [0, 0.75, 0], "up": [0, 1, 0],
    "fov_y": 32, "near": 0.1, "far": 50
  },
  "materials": {
    "red_plastic": {"ambient": [0.6, 0.12, 0.1], "diffuse": [0.8, 0.15, 0.1],
                    "specular": [0.9, 0.9, 0.9], "shininess": 80},
    "gold":        {"ambient": [0.5, 0.4, 0.15], "diffuse": [0.85, 0.65, 0.25],
                    "specular": [1, 0.95, 0.8], "shininess": 100},
    "blue_plastic": {"ambient": [0.12, 0.25, 0.6], "diffuse": [0.15, 0.3, 0.85],
                     "specular": [0.9, 0.9, 0.9], "shininess": 80},
    "floor":       {"ambient": [0.3, 0.3, 0.3], "diffuse": [0.35, 0.35, 0.38],
                    "specular": [0.2, 0.2, 0.2], "shininess": 20}
  },
  "objects": [
    {"name": "floor", "shape": "plane", "size": 14, "material": "floor", "method": "phong"},
    {"name": "flat_sphere", "shape": "sphere", "segments": 32, "rings": 16, "radius": 0.8,
     "translate": [-2.6, 0.8, 0], "material": "red_plastic", "method": "flat"},
    {"name": "teapot", "shape": "teapot", "level": 6, "scale": 0.4, "rotate": [0, -25, 0],
     "material": "gold", "method": "gouraud"},
    {"name": "phong_sphere", "shape": "sphere", "segments": 32, "rings": 16, "radius": 0.8,
     "translate": [2.6, 0.8, 0], "material": "blue_plastic", "method": "phong"}
  ],
  "lights": [
    {"type": "spot", "position": [0, 6, 3], "spot_direction": [0, -5.5, -3],
     "spot_cutoff": 35, "spot_exponent": 4,
     "diffuse": [0.8, 0.78, 0.72], "specular": [1, 1, 1]},
    {"type": "point", "position": [-4, 4, 5],
     "diffuse": [0.45, 0.5, 0.55], "specular": [0.6, 0.6, 0.6]}
  ]
}
)json";
  return text;
}

}  // namespace facet
