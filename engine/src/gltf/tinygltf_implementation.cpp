// tinygltf's implementation, compiled once, without image decoding (Facet records images and
// never decodes them), without image writing and without reading external images. Built as its
// own target without Facet's warning flags: it is third-party code (engine/CMakeLists.txt).
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
