// 8-bit PNG in the engine itself: written by Facet's own encoder (row filters here, DEFLATE by
// libdeflate, which is several times faster than zlib at the same size), read by libpng: the common case of writeImage and readImage,
// which then needs neither OpenImageIO nor the image module (docs/ARCHITECTURE.md, "Image
// module"). Every other format, and PNGs this does not handle, go through the module.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "facet/image.hpp"

namespace facet::png {

struct EncodeOptions {
  bool rgb = false;   // store RGB (alpha dropped) instead of RGBA
  bool srgb = false;  // write sRGB (intent absolute, as OpenImageIO), gAMA and cHRM chunks
  int compressionLevel = 6;  // libdeflate's level, 0 (stored) .. 12 (smallest)
  // libpng's PNG_FILTER_* bits: the filters tried on each row, the cheapest kept by libpng's
  // heuristic (smallest sum of signed magnitudes); 0: all five (adaptive).
  int filterBits = 0;
};

// Encodes `image` (8-bit RGBA, width * height * 4 bytes) in memory. False and `error` set on
// failure (out of memory, a level outside [0, 12]).
bool encode(const Image& image, const EncodeOptions& options, std::vector<unsigned char>& out,
            std::string& error);

enum class DecodeResult { Decoded, NotHandled, CannotOpen, Failed };
// Decodes an 8-bit RGB or RGBA PNG without a tRNS chunk into 8-bit RGBA. NotHandled for
// anything else (not a PNG, another bit depth or colour type): the module reads those.
DecodeResult decode(const std::filesystem::path& path, Image& image, std::string& error);

}  // namespace facet::png
