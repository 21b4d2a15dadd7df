#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "facet/errors.hpp"
#include "facet/image.hpp"
#include "image_io_module.hpp"
#include "image_module_loader.hpp"
#include "png_io.hpp"

namespace facet {

const char* toString(OutputFormat format) {
  switch (format) {
    case OutputFormat::Rgba8:
      return "rgba8";
    case OutputFormat::Rgba8Srgb:
      return "srgb8";
    case OutputFormat::Rgba32F:
      return "float";
  }
  return "?";
}

const char* toString(PngFilter filter) {
  switch (filter) {
    case PngFilter::Adaptive:
      return "adaptive";
    case PngFilter::None:
      return "none";
    case PngFilter::Sub:
      return "sub";
    case PngFilter::Up:
      return "up";
    case PngFilter::Average:
      return "average";
    case PngFilter::Paeth:
      return "paeth";
  }
  return "?";
}

namespace {

// OpenImageIO's "png:filter" takes libpng's PNG_FILTER_* bits; 0 leaves libpng's adaptive choice.
int pngFilterBits(PngFilter filter) {
  switch (filter) {
    case PngFilter::Adaptive:
      return 0;
    case PngFilter::None:
      return 0x08;
    case PngFilter::Sub:
      return 0x10;
    case PngFilter::Up:
      return 0x20;
    case PngFilter::Average:
      return 0x40;
    case PngFilter::Paeth:
      return 0x80;
  }
  return 0;
}

bool opaque(const Image& image) {
  for (std::size_t i = 3; i < image.bytes.size(); i += 4)
    if (image.bytes[i] != 255) return false;
  return true;
}

bool hasExtension(const std::filesystem::path& path, std::initializer_list<const char*> names) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* name : names)
    if (ext == name) return true;
  return false;
}

}  // namespace

bool writeNeedsImageModule(const std::filesystem::path& path, OutputFormat format) {
  return format == OutputFormat::Rgba32F || !hasExtension(path, {".png"});
}

std::optional<std::string> outputPathProblem(const std::string& path) {
  for (const char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (u == 0) return "a NUL character is not allowed in a file name";
    if (u < 0x20 || u == 0x7f) return "control characters are not allowed in a file name";
  }
  if (path.size() > kMaxPathBytes)
    return "the path is " + std::to_string(path.size()) + " bytes; the file system takes at most " +
           std::to_string(kMaxPathBytes);
  const std::filesystem::path whole(path);
  const std::string name = whole.filename().string();
  for (const std::filesystem::path& part : whole.parent_path()) {
    const std::string folder = part.string();
    if (folder.size() > kMaxFileNameBytes)
      return "the folder name \"" + folder + "\" is " + std::to_string(folder.size()) +
             " bytes; the file system takes at most " + std::to_string(kMaxFileNameBytes);
  }
  if (name.size() > kMaxOutputNameBytes)
    return "the file name \"" + name + "\" is " + std::to_string(name.size()) +
           " bytes; an output's name may have at most " + std::to_string(kMaxOutputNameBytes) +
           " (the file system takes " + std::to_string(kMaxFileNameBytes) +
           ", less the temporary's prefix .tmp-<pid>-)";
  return std::nullopt;
}

std::optional<std::string> outputFormatProblem(const std::filesystem::path& path,
                                               OutputFormat format) {
  if (format == OutputFormat::Rgba32F && hasExtension(path, {".png", ".jpg", ".jpeg"}))
    return "a float image needs .exr or .tif (PNG and JPEG hold 8 bits a channel)";
  return std::nullopt;
}

void writeImage(const std::filesystem::path& path, const Image& image) {
  writeImage(path, image, ImageWriteOptions{});
}

void writeImage(const std::filesystem::path& path, const Image& image,
                const ImageWriteOptions& options) {
  const std::string where = path.string();
  if (const auto problem = outputPathProblem(where))
    throw InputError(where, "output path", where, *problem);
  if (const auto problem = outputFormatProblem(path, image.format))
    throw InputError(where, "output path", where, *problem);
  if (image.width <= 0 || image.height <= 0)
    throw InputError(where, "image",
                     std::to_string(image.width) + "x" + std::to_string(image.height),
                     "empty image");
  const std::size_t values = static_cast<std::size_t>(image.width) * image.height * 4;
  const std::size_t given =
      image.format == OutputFormat::Rgba32F ? image.floats.size() : image.bytes.size();
  if (given != values)
    throw InputError(where, "image", std::to_string(given) + " values",
                     "expected width * height * 4 = " + std::to_string(values));
  const bool isFloat = image.format == OutputFormat::Rgba32F;
  const bool rgb = !isFloat && options.dropOpaqueAlpha &&
                   hasExtension(path, {".png", ".tif", ".tiff"}) && opaque(image);
  // Encoded in memory first: OpenImageIO's writers do not all report a short write (a full
  // disk), so the bytes are written here, where every write() is checked.
  std::vector<unsigned char> encoded;
  std::string error;
  if (!writeNeedsImageModule(path, image.format)) {
    png::EncodeOptions png;
    png.rgb = rgb;
    png.srgb = image.format == OutputFormat::Rgba8Srgb;
    png.compressionLevel = options.pngCompressionLevel;
    png.filterBits = pngFilterBits(options.pngFilter);
    if (!png::encode(image, png, encoded, error))
      throw InputError(where, "output path", where, "cannot encode: " + error);
  } else {
    const image_module::Table& module = imageModule();
    image_module::EncodeRequest request;
    request.path = where.c_str();
    request.width = image.width;
    request.height = image.height;
    request.format = image.format;
    request.pixels = isFloat ? static_cast<const void*>(image.floats.data())
                             : static_cast<const void*>(image.bytes.data());
    request.rgb = rgb;
    request.pngCompressionLevel = options.pngCompressionLevel;
    request.pngFilterBits = pngFilterBits(options.pngFilter);
    if (hasExtension(path, {".jpg", ".jpeg"})) request.jpegQuality = options.jpegQuality;
    switch (module.encode(request, encoded, error)) {
      case image_module::Status::Ok:
        break;
      case image_module::Status::NoWriter:
        throw InputError(where, "output path", where,
                         "no image writer for this extension (" + error + ")");
      default:
        throw InputError(where, "output path", where, "cannot encode: " + error);
    }
  }

  const std::filesystem::path temp =
      path.parent_path() / (".tmp-" + std::to_string(::getpid()) + "-" + path.filename().string());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int code = errno;
    throw InputError(where, "output path", where,
                     "cannot open for writing: " + std::string(std::strerror(code)));
  }
  auto failWrite = [&](int code) {
    ::close(fd);
    ::unlink(temp.c_str());
    throw InputError(where, "output path", where,
                     "write failed: " + std::string(std::strerror(code)) + " (nothing written)");
  };
  std::size_t done = 0;
  while (done < encoded.size()) {
    const ssize_t n = ::write(fd, encoded.data() + done, encoded.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) failWrite(n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const int code = errno;
    ::unlink(temp.c_str());
    throw InputError(where, "output path", where,
                     "write failed: " + std::string(std::strerror(code)) + " (nothing written)");
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int code = errno;
    ::unlink(temp.c_str());
    throw InputError(where, "output path", where,
                     "cannot move into place: " + std::string(std::strerror(code)));
  }
}

Image readImage(const std::filesystem::path& path) {
  const std::string where = path.string();
  Image image;
  std::string error;
  switch (png::decode(path, image, error)) {
    case png::DecodeResult::Decoded:
      return image;
    case png::DecodeResult::CannotOpen:
      throw InputError(where, "image", where, "cannot read: " + error);
    case png::DecodeResult::Failed:
      throw InputError(where, "image", where, "decode failed: " + error);
    case png::DecodeResult::NotHandled:
      break;
  }
  image = Image{};
  error.clear();
  const image_module::Table& module = imageModule();
  switch (module.decode(where.c_str(), image, error)) {
    case image_module::Status::Ok:
      break;
    case image_module::Status::CannotRead:
      throw InputError(where, "image", where, "cannot read: " + error);
    default:
      throw InputError(where, "image", where, "decode failed: " + error);
  }
  return image;
}

// ---- Texture images ---------------------------------------------------------------------------

namespace {

bool startsWith(const std::uint8_t* bytes, std::size_t size, std::initializer_list<int> prefix,
                std::size_t at = 0) {
  if (size < at + prefix.size()) return false;
  std::size_t i = at;
  for (int b : prefix)
    if (bytes[i++] != static_cast<std::uint8_t>(b)) return false;
  return true;
}

// OpenImageIO's messages may run over several lines; a message here is one.
std::string oneLine(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  for (std::size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
  return text.empty() ? "no reason given" : text;
}

// A PNG's chunks must all lie inside its bytes, up to IEND. A read past the end inside
// OpenImageIO's PNG reader leaves by libpng's longjmp (leaking what was on the way), so
// truncation is found here, before the module sees the bytes.
std::optional<std::string> pngTruncation(const std::uint8_t* bytes, std::size_t size) {
  std::size_t at = 8;  // the signature
  for (;;) {
    if (size - at < 12)
      return "the PNG data is truncated: it ends (" + std::to_string(size) +
             " bytes) before its IEND chunk";
    const std::uint32_t length = static_cast<std::uint32_t>(bytes[at]) << 24 |
                                 static_cast<std::uint32_t>(bytes[at + 1]) << 16 |
                                 static_cast<std::uint32_t>(bytes[at + 2]) << 8 | bytes[at + 3];
    const std::string type(reinterpret_cast<const char*>(bytes + at + 4), 4);
    if (length > size - at - 12)
      return "the PNG data is truncated: chunk " + std::to_string(at) + " needs " +
             std::to_string(length + 12ull) + " bytes, " + std::to_string(size - at) + " remain";
    at += 12 + static_cast<std::size_t>(length);
    if (type == "IEND") return std::nullopt;
  }
}

const char* moduleFormat(EncodedImageType type) {
  return type == EncodedImageType::Png ? "png" : "jpg";
}

EncodedImageHeader headerOf(const std::uint8_t* bytes, std::size_t size,
                            image_module::MemoryImage& memory) {
  EncodedImageHeader header;
  header.type = encodedImageType(bytes, size);
  if (header.type != EncodedImageType::Png && header.type != EncodedImageType::Jpeg) {
    if (header.type == EncodedImageType::Unknown)
      throw TextureDecodeError("not an image: the bytes are neither PNG nor JPEG");
    throw TextureDecodeError(std::string("a ") + toString(header.type) +
                             " image: only PNG and JPEG textures are read");
  }
  if (header.type == EncodedImageType::Png) {
    if (const auto truncated = pngTruncation(bytes, size)) throw TextureDecodeError(*truncated);
  }
  memory.bytes = bytes;
  memory.size = size;
  memory.format = moduleFormat(header.type);
  image_module::MemoryImageHeader read;
  std::string error;
  if (imageModule().probeMemory(memory, read, error) != image_module::Status::Ok)
    throw TextureDecodeError(
        std::string("the ") + toString(header.type) +
        " header cannot be read (truncated or corrupt data): " + oneLine(error));
  header.width = read.width;
  header.height = read.height;
  header.channels = read.channels;
  header.bitsPerChannel = read.bitsPerChannel;
  return header;
}

}  // namespace

EncodedImageType encodedImageType(const std::uint8_t* bytes, std::size_t size) {
  if (startsWith(bytes, size, {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a}))
    return EncodedImageType::Png;
  if (startsWith(bytes, size, {0xff, 0xd8, 0xff})) return EncodedImageType::Jpeg;
  if (startsWith(bytes, size, {0xab, 'K', 'T', 'X', ' ', '2', '0', 0xbb, 0x0d, 0x0a, 0x1a, 0x0a}))
    return EncodedImageType::Ktx2;
  if (startsWith(bytes, size, {'R', 'I', 'F', 'F'}) &&
      startsWith(bytes, size, {'W', 'E', 'B', 'P'}, 8))
    return EncodedImageType::Webp;
  if (startsWith(bytes, size, {'G', 'I', 'F', '8'})) return EncodedImageType::Gif;
  if (startsWith(bytes, size, {'B', 'M'})) return EncodedImageType::Bmp;
  return EncodedImageType::Unknown;
}

const char* toString(EncodedImageType type) {
  switch (type) {
    case EncodedImageType::Png:
      return "PNG";
    case EncodedImageType::Jpeg:
      return "JPEG";
    case EncodedImageType::Ktx2:
      return "KTX2";
    case EncodedImageType::Webp:
      return "WebP";
    case EncodedImageType::Gif:
      return "GIF";
    case EncodedImageType::Bmp:
      return "BMP";
    case EncodedImageType::Unknown:
      break;
  }
  return "unknown";
}

EncodedImageHeader readImageHeader(const std::uint8_t* bytes, std::size_t size) {
  image_module::MemoryImage memory;
  return headerOf(bytes, size, memory);
}

std::optional<std::string> textureSizeProblem(const EncodedImageHeader& header,
                                              const TextureLimits& limits) {
  const std::string size = std::to_string(header.width) + " x " + std::to_string(header.height);
  if (header.width <= 0 || header.height <= 0)
    return size + " texels: an image needs at least one texel";
  if (header.width > limits.maxSide || header.height > limits.maxSide)
    return size + " texels: over the limit of " + std::to_string(limits.maxSide) + " a side";
  const std::uint64_t texels =
      static_cast<std::uint64_t>(header.width) * static_cast<std::uint64_t>(header.height);
  if (texels > limits.maxTexels)
    return size + " texels: over the limit of " + std::to_string(limits.maxTexels) +
           " texels an image";
  if (header.channels < 1 || header.channels > 4)
    return std::to_string(header.channels) + " channels: expected 1 to 4";
  return std::nullopt;
}

TextureImage decodeTexture(const std::uint8_t* bytes, std::size_t size, std::string name,
                           const TextureLimits& limits) {
  image_module::MemoryImage memory;
  const EncodedImageHeader header = headerOf(bytes, size, memory);
  if (const auto problem = textureSizeProblem(header, limits)) throw TextureDecodeError(*problem);
  image_module::MemoryImageHeader expected;
  expected.width = header.width;
  expected.height = header.height;
  expected.channels = header.channels;
  expected.bitsPerChannel = header.bitsPerChannel;
  TextureImage image;
  image.name = std::move(name);
  image.width = header.width;
  image.height = header.height;
  std::string error;
  if (imageModule().decodeMemory(memory, expected, image.rgba, error) != image_module::Status::Ok)
    throw TextureDecodeError(std::string("the ") + toString(header.type) +
                             " data cannot be decoded (truncated or corrupt): " + oneLine(error));
  if (image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw TextureDecodeError("the decoder returned " + std::to_string(image.rgba.size()) +
                             " bytes for " + std::to_string(image.width) + " x " +
                             std::to_string(image.height) + " texels");
  return image;
}

}  // namespace facet
