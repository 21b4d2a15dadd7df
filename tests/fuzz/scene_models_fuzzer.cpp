// SPDX-License-Identifier: MIT
// libFuzzer target for scene files that place glTF models ("models", docs/SCENE_FORMAT.md): the
// input is a scene file and up to two model files, separated by a line "--8<--". The parts are
// written to a scratch folder (each model part as m0 / m1 with the extensions .gltf, .glb and
// .bin, so that the scene may name either form and a .gltf may name the other part as its
// buffer) and the scene file is loaded from there. Any result is fine except a crash, a sanitizer
// report, a hang or an exception other than InputError.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "facet/scene_loader.hpp"
#include "fuzz_scratch.hpp"

extern "C" const char* __lsan_default_suppressions() {
  // As in loader_fuzzer.cpp: OpenImageIO's PNG and JPEG readers leak on corrupt files.
  return "leak:libOpenImageIO.so\n";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const facet::fuzz::Scratch scratch;
  constexpr std::string_view kSeparator = "\n--8<--\n";
  const std::string_view input(reinterpret_cast<const char*>(data), size);

  std::string_view parts[3];
  std::string_view rest = input;
  for (int i = 0; i < 3; ++i) {
    const std::size_t cut = i < 2 ? rest.find(kSeparator) : std::string_view::npos;
    parts[i] = rest.substr(0, cut);
    if (cut == std::string_view::npos) {
      rest = {};
      break;
    }
    rest.remove_prefix(cut + kSeparator.size());
  }
  scratch.write("scene.json", parts[0]);
  for (int i = 0; i < 2; ++i) {
    const std::string stem = "m" + std::to_string(i);
    for (const char* ext : {".gltf", ".glb", ".bin"}) scratch.write(stem + ext, parts[i + 1]);
  }

  facet::GltfOptions options;
  // Smaller caps than a user's (as in loader_fuzzer.cpp), so that one input cannot take seconds
  // or gigabytes.
  options.limits.maxVertices = 1u << 20;
  options.limits.maxTriangles = 1u << 20;
  options.limits.maxObjects = 4096;
  options.limits.maxTextureSide = 4096;
  options.limits.maxTextureTexels = 1u << 20;
  options.limits.maxTotalTexels = 4u << 20;
  try {
    facet::loadSceneFile(scratch.root() / "scene.json", options);
  } catch (const facet::InputError&) {
  }
  return 0;
}
