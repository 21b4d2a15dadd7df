// 8-bit PNG through libpng, in the engine itself: the common case of writeImage and readImage,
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
  int compressionLevel = 6;
  int filterBits = 0;  // libpng's PNG_FILTER_* bits; 0: libpng's adaptive choice
};

// Encodes `image` (8-bit RGBA, width * height * 4 bytes) in memory. False and `error` set when
// libpng fails.
bool encode(const Image& image, const EncodeOptions& options, std::vector<unsigned char>& out,
            std::string& error);

enum class DecodeResult { Decoded, NotHandled, CannotOpen, Failed };
// Decodes an 8-bit RGB or RGBA PNG without a tRNS chunk into 8-bit RGBA. NotHandled for
// anything else (not a PNG, another bit depth or colour type): the module reads those.
DecodeResult decode(const std::filesystem::path& path, Image& image, std::string& error);

}  // namespace facet::png
