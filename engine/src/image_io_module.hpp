// The interface between the engine and its image module (libfacet_image_io.so, built from
// engine/image_io_module/). The module holds everything that needs OpenImageIO, so that programs
// do not load OpenImageIO's ~250 shared libraries before main() but on a background thread,
// while the Vulkan device starts (docs/ARCHITECTURE.md, "Image module").
#pragma once

#include <string>
#include <vector>

#include "facet/image.hpp"

namespace facet::image_module {

// Raised whenever Table or EncodeRequest change; the engine refuses a module of another version.
constexpr int kVersion = 1;

struct EncodeRequest {
  const char* path = nullptr;  // the format follows its extension
  int width = 0;
  int height = 0;
  OutputFormat format = OutputFormat::Rgba8;
  const void* pixels = nullptr;  // width * height * 4 bytes or floats (by format)
  bool rgb = false;              // store three channels (8-bit only; alpha skipped)
  int pngCompressionLevel = 6;
  int pngFilterBits = 0;  // libpng's PNG_FILTER_* bits; 0: libpng's adaptive choice
  int jpegQuality = 0;    // > 0 for .jpg / .jpeg paths: the JPEG quality
};

enum class Status {
  Ok,
  NoWriter,      // no encoder for the path's extension
  EncodeFailed,  // the encoder refused the image or failed
  CannotRead,    // the file cannot be opened or is no known image
  DecodeFailed,  // the file opened but its pixels could not be decoded
};

struct Table {
  int version;
  // Encodes into `out` (nothing touches the file system); on failure sets `error`.
  Status (*encode)(const EncodeRequest& request, std::vector<unsigned char>& out,
                   std::string& error);
  // Decodes to RGBA (8-bit, or float for float and half files); on failure sets `error`.
  Status (*decode)(const char* path, Image& image, std::string& error);
};

}  // namespace facet::image_module

// The module's one exported symbol.
#define FACET_IMAGE_MODULE_ENTRY "facet_image_module_table"
using FacetImageModuleEntry = const facet::image_module::Table* (*)();
