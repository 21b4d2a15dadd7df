// SPDX-License-Identifier: MIT
// Renders a scene file (or Facet's embedded default scene) to a PNG.
//   render_scene [SCENE.json] [OUT.png]
#include <cstdio>
#include <exception>
#include <string>

#include <facet/renderer.hpp>
#include <facet/scene_loader.hpp>
#include <facet/version.hpp>

int main(int argc, char** argv) {
  try {
    const bool fromFile = argc > 1 && std::string(argv[1]) != "-";
    const facet::Scene scene = fromFile ? facet::loadSceneFile(argv[1]) : facet::defaultScene();
    const std::string output = argc > 2 ? argv[2] : "scene.png";

    facet::Renderer renderer;  // lavapipe unless FACET_DEVICE says otherwise
    const facet::Image image = renderer.render(scene, {.width = 1024, .height = 512});
    facet::writeImage(output, image);
    std::printf("render_scene (Facet %s): %dx%d on %s -> %s\n", facet::kVersion, image.width,
                image.height, renderer.deviceName().c_str(), output.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_scene: %s\n", e.what());
    return 1;
  }
}
