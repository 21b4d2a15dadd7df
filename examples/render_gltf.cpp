// SPDX-License-Identifier: MIT
// Loads a glTF 2.0 model (.gltf or .glb), renders it with its own lights and camera (or Facet's
// defaults for them) and reads the pixels back: prints the colour at the image's centre and how
// many pixels the model covers.
//   render_gltf MODEL.glb [SIZE]
#include <cstdio>
#include <exception>
#include <string>

#include <facet/gltf.hpp>
#include <facet/image.hpp>
#include <facet/renderer.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: render_gltf MODEL.glb [SIZE]\n");
    return 2;
  }
  try {
    const facet::GltfModel model = facet::loadGltf(argv[1], facet::GltfOptions{});
    const int size = argc > 2 ? std::stoi(argv[2]) : 256;

    facet::Renderer renderer;
    const facet::Image image = renderer.render(model.scene, {.width = size, .height = size});

    // The clear colour is the scene's background; a pixel that differs from the corner's is
    // covered by the model.
    const auto pixel = [&](int x, int y) {
      const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
      return &image.bytes[i];
    };
    const unsigned char* corner = pixel(0, 0);
    long covered = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        for (int c = 0; c < 3; ++c)
          if (pixel(x, y)[c] != corner[c]) {
            ++covered;
            break;
          }
    const unsigned char* centre = pixel(image.width / 2, image.height / 2);
    std::printf("render_gltf: %s, %dx%d: centre pixel RGBA %d %d %d %d, %ld of %d pixels covered\n",
                argv[1], image.width, image.height, centre[0], centre[1], centre[2], centre[3],
                covered, image.width * image.height);
    return covered > 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_gltf: %s\n", e.what());
    return 1;
  }
}
