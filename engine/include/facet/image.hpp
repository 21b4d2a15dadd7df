// CPU-side images: what the renderer reads back and what the tools write. Row 0 is the top row.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "facet/texture.hpp"

namespace facet {

enum class OutputFormat {
  Rgba8,      // UNORM, the shading value itself (no gamma) -- the default, as the lecture's shaders
  Rgba8Srgb,  // the shading value sRGB-encoded on store
  Rgba32F,    // float, for accuracy work (EXR on disk)
};
const char* toString(OutputFormat format);

struct Image {
  int width = 0;
  int height = 0;
  OutputFormat format = OutputFormat::Rgba8;
  std::vector<std::uint8_t> bytes;  // Rgba8 / Rgba8Srgb: width * height * 4
  std::vector<float> floats;        // Rgba32F: width * height * 4

  // Channel value in [0, 1] (8-bit formats divided by 255).
  double channel(int x, int y, int c) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4 + c;
    return format == OutputFormat::Rgba32F ? static_cast<double>(floats[i]) : bytes[i] / 255.0;
  }
};

// PNG row filters (libpng's): Adaptive lets libpng choose per row (smallest files, slowest);
// None is fastest and, on renders with large flat areas, often as small (docs/BATCH.md).
enum class PngFilter { Adaptive, None, Sub, Up, Average, Paeth };
const char* toString(PngFilter filter);

// How writeImage encodes. The defaults are OpenImageIO's own (and libpng's).
struct ImageWriteOptions {
  int pngCompressionLevel = 6;  // zlib level, 0 (none) .. 9 (smallest)
  PngFilter pngFilter = PngFilter::Adaptive;
  int jpegQuality = 98;  // 1 .. 100
  // PNG and TIFF: an 8-bit image whose alpha is 255 everywhere is stored as RGB (it reads back
  // as the same RGBA pixels, with a quarter less to compress). JPEG never stores alpha.
  bool dropOpaqueAlpha = false;
};

// 8-bit PNG is written and read by libpng in the engine. Every other format (and PNGs other
// than 8-bit RGB / RGBA) goes through OpenImageIO in Facet's image module, libfacet_image_io.so,
// loaded on first use from beside the program, from ../lib/facet next to it, from the build tree,
// or from the file $FACET_IMAGE_MODULE names (docs/ARCHITECTURE.md, "Image module"). Programs
// that will need it call preloadImageIo() early: it loads the module on a background thread
// (once; later calls do nothing), so the loading overlaps device start-up. A module that cannot
// be loaded makes writeImage and readImage throw std::runtime_error naming every place tried.
void preloadImageIo();
// Whether writeImage needs the module for this path and format (all but 8-bit .png).
bool writeNeedsImageModule(const std::filesystem::path& path, OutputFormat format);

// Why `path` may not be written as an image, or nothing: a NUL or other control character in
// the name (a NUL would end the name the system sees before the extension that was checked), a
// folder name longer than kMaxFileNameBytes, a file name longer than kMaxOutputNameBytes (its
// temporary ".tmp-<pid>-<name>" must fit too), or a path longer than kMaxPathBytes.
std::optional<std::string> outputPathProblem(const std::string& path);
// Why an image of `format` cannot be written to `path`'s file type, or nothing: a float image
// needs .exr or .tif (PNG and JPEG hold 8 bits a channel).
std::optional<std::string> outputFormatProblem(const std::filesystem::path& path,
                                               OutputFormat format);
inline constexpr std::size_t kMaxFileNameBytes = 255;  // NAME_MAX of Linux's file systems
inline constexpr std::size_t kMaxOutputNameBytes = kMaxFileNameBytes - 13;  // ".tmp-" pid "-"
inline constexpr std::size_t kMaxPathBytes = 4095;                          // PATH_MAX - 1

// The format follows the extension (.png, .exr, .jpg, .tif, ...). A path outputPathProblem
// refuses is an InputError.
// Writes to a temporary file beside `path` (".tmp-<pid>-<file name>") and renames it into
// place, so a failed or killed write never leaves a partial image under `path`. Throws
// InputError on an unwritable path or a failed write (a full disk), removing the temporary.
void writeImage(const std::filesystem::path& path, const Image& image);
void writeImage(const std::filesystem::path& path, const Image& image,
                const ImageWriteOptions& options);
// Reads an image written by writeImage (8-bit or float RGBA).
Image readImage(const std::filesystem::path& path);

// ---- Texture images (glTF's "images"): PNG or JPEG held in memory, decoded to TextureImage.

// What encoded image bytes are, by their signature (first bytes), whatever a name or MIME type
// says.
enum class EncodedImageType { Png, Jpeg, Ktx2, Webp, Gif, Bmp, Unknown };
EncodedImageType encodedImageType(const std::uint8_t* bytes, std::size_t size);
const char* toString(EncodedImageType type);  // "PNG", "JPEG", "KTX2", ..., "unknown"

// What one texture may be: checked on the header, before any pixel is decoded or any memory
// for them is taken (docs/GLTF.md, "Hostile input").
struct TextureLimits {
  int maxSide = 16384;                    // texels along either side
  std::uint64_t maxTexels = 64ull << 20;  // width * height (64 Mi: 256 MiB decoded)
};

struct EncodedImageHeader {
  EncodedImageType type = EncodedImageType::Unknown;
  int width = 0;
  int height = 0;
  int channels = 0;        // as stored: 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  int bitsPerChannel = 0;  // as stored: 8 or 16
};

// A texture that cannot be read. what() is the reason alone ("the data is truncated: ...",
// "0 x 16 texels: an image needs at least one texel"), for the caller to name the file and field.
class TextureDecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The header of a PNG or JPEG (nothing else is read), through the image module. Throws
// TextureDecodeError for bytes that are no PNG or JPEG or whose header cannot be read, and
// std::runtime_error when the image module cannot be loaded.
EncodedImageHeader readImageHeader(const std::uint8_t* bytes, std::size_t size);

// Why an image of this header is refused under `limits`, or nothing.
std::optional<std::string> textureSizeProblem(const EncodedImageHeader& header,
                                              const TextureLimits& limits);

// Decodes a PNG or JPEG to 8-bit RGBA: grey becomes (g, g, g, 255), grey + alpha (g, g, g, a),
// RGB gets alpha 255, 16-bit channels are rounded to 8, alpha is kept as stored (straight, never
// premultiplied), row 0 is the top row. The header is read and checked against `limits` first.
// `name` becomes the image's name. Several images may be decoded at once on different threads.
// Throws as readImageHeader, and TextureDecodeError for truncated or corrupt pixel data.
TextureImage decodeTexture(const std::uint8_t* bytes, std::size_t size, std::string name,
                           const TextureLimits& limits = {});

}  // namespace facet
