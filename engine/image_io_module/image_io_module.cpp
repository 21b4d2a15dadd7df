// libfacet_image_io.so: image encode and decode through OpenImageIO, loaded by the engine at
// run time (engine/src/image_io.cpp). Only this module links OpenImageIO.
#include <algorithm>
#include <exception>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "image_io_module.hpp"

namespace {

using facet::Image;
using facet::OutputFormat;
using facet::image_module::EncodeRequest;
using facet::image_module::Status;

Status encode(const EncodeRequest& request, std::vector<unsigned char>& encoded,
              std::string& error) {
  try {
    auto out = OIIO::ImageOutput::create(request.path);
    if (!out) {
      error = OIIO::geterror();
      return Status::NoWriter;
    }
    const bool isFloat = request.format == OutputFormat::Rgba32F;
    OIIO::ImageSpec spec(request.width, request.height, request.rgb ? 3 : 4,
                         isFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    if (request.format == OutputFormat::Rgba8Srgb) spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("png:compressionLevel", request.pngCompressionLevel);
    if (request.pngFilterBits != 0) spec.attribute("png:filter", request.pngFilterBits);
    if (request.jpegQuality > 0)
      spec.attribute("Compression", "jpeg:" + std::to_string(request.jpegQuality));

    // Encoded in memory: OpenImageIO's writers do not all report a short write (a full disk),
    // so the engine writes the bytes itself, checking every write().
    OIIO::Filesystem::IOVecOutput memory(encoded);
    if (!out->supports("ioproxy") || !out->set_ioproxy(&memory) || !out->open(request.path, spec)) {
      error = out->geterror();
      return Status::EncodeFailed;
    }
    // Four values per pixel in memory whatever is stored: the stride skips alpha for RGB.
    const bool ok =
        isFloat ? out->write_image(OIIO::TypeDesc::FLOAT, request.pixels)
                : out->write_image(OIIO::TypeDesc::UINT8, request.pixels, 4 * sizeof(std::uint8_t));
    if (!out->close() || !ok) {
      error = out->geterror();
      return Status::EncodeFailed;
    }
    return Status::Ok;
  } catch (const std::exception& e) {
    error = e.what();
    return Status::EncodeFailed;
  }
}

Status decode(const char* path, Image& image, std::string& error) {
  try {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
      error = OIIO::geterror();
      return Status::CannotRead;
    }
    const OIIO::ImageSpec& spec = in->spec();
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
    if (!ok) {
      error = in->geterror();
      return Status::DecodeFailed;
    }
    in->close();
    return Status::Ok;
  } catch (const std::exception& e) {
    error = e.what();
    return Status::DecodeFailed;
  }
}

const facet::image_module::Table kTable{facet::image_module::kVersion, &encode, &decode};

}  // namespace

extern "C" __attribute__((visibility("default"))) const facet::image_module::Table*
facet_image_module_table() {
  return &kTable;
}
