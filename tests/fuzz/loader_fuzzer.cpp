// libFuzzer target for the loaders: every input is given to the glTF loader (as .gltf text or
// .glb bytes) and to the scene-file loader. Any result is fine except a crash, a sanitizer
// report, a hang or an exception other than InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "facet/scene_loader.hpp"

// OpenImageIO's PNG and JPEG readers leave a corrupt file by libpng's and libjpeg's longjmp,
// past the destructors of their own strings: leaks inside the library (not in Facet, whose
// allocations never pass through it), which LeakSanitizer is told to ignore.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOpenImageIO.so\n";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  facet::GltfOptions options;
  // Smaller caps than a user's, so that one input cannot take seconds or gigabytes.
  options.limits.maxVertices = 1u << 20;
  options.limits.maxTriangles = 1u << 20;
  options.limits.maxObjects = 4096;
  // Textures are decoded (PNG, JPEG through the image module); a header may claim anything.
  options.limits.maxTextureSide = 4096;
  options.limits.maxTextureTexels = 1u << 20;
  options.limits.maxTotalTexels = 4u << 20;
  options.missingNormals = size % 2 ? facet::GltfNormals::Smooth : facet::GltfNormals::Flat;
  options.lightFalloff = size % 3 ? facet::LightFalloff::Lecture : facet::LightFalloff::Gltf;
  try {
    // No base folder: a glTF in memory may read no external file.
    facet::parseGltf(data, size, "fuzz.gltf", {}, options);
  } catch (const facet::InputError&) {
  }
  try {
    facet::parseScene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const facet::InputError&) {
  }
  return 0;
}
