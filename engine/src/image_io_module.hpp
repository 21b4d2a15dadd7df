// The interface between the engine and its image module (libfacet_image_io.so, built from
// engine/image_io_module/). The module holds everything that needs OpenImageIO, so that programs
// do not load OpenImageIO's ~250 shared libraries before main() but on a background thread,
// while the Vulkan device starts (docs/ARCHITECTURE.md, "Image module").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "facet/image.hpp"

namespace facet::image_module {

// Raised whenever Table, EncodeRequest or MemoryImage change; the engine refuses a module of
// another version. 2: decoding from memory (textures).
constexpr int kVersion = 2;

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

// An encoded image held in memory (a glTF texture). Only the decoder named by `format` is tried
// (OpenImageIO would otherwise try every format it knows on bytes that are not its own).
struct MemoryImage {
  const void* bytes = nullptr;
  std::size_t size = 0;
  const char* format = nullptr;  // "png" or "jpg"
};

// What an image's header says, read before any pixel is decoded.
struct MemoryImageHeader {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bitsPerChannel = 0;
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
  // Reads the header of an image in memory, no pixel; on failure sets `error`.
  Status (*probeMemory)(const MemoryImage& image, MemoryImageHeader& header, std::string& error);
  // Decodes an image in memory to 8-bit RGBA, width * height * 4 bytes into `rgba` (grey and
  // grey-alpha spread to RGB, RGB given alpha 255, 16 bits rounded to 8, alpha as stored). The
  // header must be `expected` (the caller checked its size before this allocates anything).
  Status (*decodeMemory)(const MemoryImage& image, const MemoryImageHeader& expected,
                         std::vector<unsigned char>& rgba, std::string& error);
};

}  // namespace facet::image_module

// The module's one exported symbol.
#define FACET_IMAGE_MODULE_ENTRY "facet_image_module_table"
using FacetImageModuleEntry = const facet::image_module::Table* (*)();
