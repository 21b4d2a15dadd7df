#include <unistd.h>

#include <cstdio>
#include <string>
#include <system_error>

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

void writeImage(const std::filesystem::path& path, const Image& image) {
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
  // The temporary keeps the real extension so that OpenImageIO picks the right writer.
  const std::filesystem::path temp =
      path.parent_path() / (".tmp-" + std::to_string(::getpid()) + "-" + path.filename().string());
  auto out = OIIO::ImageOutput::create(where);
  if (!out)
    throw InputError(where, "output path", where,
                     "no image writer for this extension (" + OIIO::geterror() + ")");
  const bool isFloat = image.format == OutputFormat::Rgba32F;
  OIIO::ImageSpec spec(image.width, image.height, 4,
                       isFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (image.format == OutputFormat::Rgba8Srgb) spec.attribute("oiio:ColorSpace", "sRGB");
  if (!out->open(temp.string(), spec))
    throw InputError(where, "output path", where, "cannot open for writing: " + out->geterror());
  const bool ok = isFloat ? out->write_image(OIIO::TypeDesc::FLOAT, image.floats.data())
                          : out->write_image(OIIO::TypeDesc::UINT8, image.bytes.data());
  const bool closed = out->close();
  if (!ok || !closed) {
    const std::string why = out->geterror();
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw InputError(where, "output path", where, "write failed: " + why);
  }
  std::error_code error;
  std::filesystem::rename(temp, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw InputError(where, "output path", where, "cannot move into place: " + error.message());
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
