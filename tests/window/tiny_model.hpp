// A small glTF model for the viewer's tests, written with the suite's glTF writer: a sphere
// (node "ball", material "Red") and, when asked, a cube beside it (node "box", material "Grey"),
// without lights, so that the viewer adds its headlight.
#pragma once

#include <filesystem>

#include "../support/gltf_writer.hpp"
#include "facet/scene.hpp"

namespace facet::test {

inline void writeTinyModel(const std::filesystem::path& path, bool withBox = false) {
  GltfWriter writer;
  Shape sphere;
  sphere.segments = 24;
  sphere.rings = 12;
  sphere.radius = 0.8f;
  const int red = writer.addMaterial({"Red", {0.8f, 0.2f, 0.1f, 1.0f}, 0.0f, 0.5f});
  const int ball = writer.addMesh(*buildMesh(sphere), red);
  writer.addNode("ball", {}, ball);
  if (withBox) {
    Shape cube;
    cube.kind = ShapeKind::Cube;
    cube.size = 0.6f;
    const int grey = writer.addMaterial({"Grey", {0.6f, 0.6f, 0.6f, 1.0f}, 0.0f, 0.8f});
    writer.addNode("box", {{1.4f, 0.0f, 0.0f}}, writer.addMesh(*buildMesh(cube), grey));
  }
  writer.write(path);
}

}  // namespace facet::test
