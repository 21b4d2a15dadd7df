#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <string>
#include <system_error>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "facet/errors.hpp"
#include "facet/image.hpp"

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

void writeImage(const std::filesystem::path& path, const Image& image) {
  writeImage(path, image, ImageWriteOptions{});
}

void writeImage(const std::filesystem::path& path, const Image& image,
                const ImageWriteOptions& options) {
  const std::string where = path.string();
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
  auto out = OIIO::ImageOutput::create(where);
  if (!out)
    throw InputError(where, "output path", where,
                     "no image writer for this extension (" + OIIO::geterror() + ")");
  const bool isFloat = image.format == OutputFormat::Rgba32F;
  const bool rgb = !isFloat && options.dropOpaqueAlpha &&
                   hasExtension(path, {".png", ".tif", ".tiff"}) && opaque(image);
  OIIO::ImageSpec spec(image.width, image.height, rgb ? 3 : 4,
                       isFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (image.format == OutputFormat::Rgba8Srgb) spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("png:compressionLevel", options.pngCompressionLevel);
  if (options.pngFilter != PngFilter::Adaptive)
    spec.attribute("png:filter", pngFilterBits(options.pngFilter));
  if (hasExtension(path, {".jpg", ".jpeg"}))
    spec.attribute("Compression", "jpeg:" + std::to_string(options.jpegQuality));

  // Encoded in memory first: OpenImageIO's writers do not all report a short write (a full
  // disk), so the bytes are written here, where every write() is checked.
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  if (!out->supports("ioproxy") || !out->set_ioproxy(&memory) || !out->open(where, spec))
    throw InputError(where, "output path", where, "cannot encode: " + out->geterror());
  // Four values per pixel in memory whatever is stored: the stride skips alpha for RGB.
  const bool ok = isFloat ? out->write_image(OIIO::TypeDesc::FLOAT, image.floats.data())
                          : out->write_image(OIIO::TypeDesc::UINT8, image.bytes.data(),
                                             4 * sizeof(std::uint8_t));
  if (!out->close() || !ok)
    throw InputError(where, "output path", where, "cannot encode: " + out->geterror());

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
  auto in = OIIO::ImageInput::open(where);
  if (!in) throw InputError(where, "image", where, "cannot read: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Image image;
  image.width = spec.width;
  image.height = spec.height;
  const std::size_t values = static_cast<std::size_t>(spec.width) * spec.height * 4;
  bool ok = false;
  if (spec.format == OIIO::TypeDesc::FLOAT || spec.format == OIIO::TypeDesc::HALF) {
    image.format = OutputFormat::Rgba32F;
    image.floats.assign(values, 1.0f);
    ok = in->read_image(0, 0, 0, std::min(spec.nchannels, 4), OIIO::TypeDesc::FLOAT,
                        image.floats.data(), 4 * sizeof(float));
  } else {
    image.format = OutputFormat::Rgba8;
    image.bytes.assign(values, 255);
    ok = in->read_image(0, 0, 0, std::min(spec.nchannels, 4), OIIO::TypeDesc::UINT8,
                        image.bytes.data(), 4);
  }
  if (!ok) throw InputError(where, "image", where, "decode failed: " + in->geterror());
  in->close();
  return image;
}

}  // namespace facet
