// libfacet_image_io.so: image encode and decode through OpenImageIO, loaded by the engine at
// run time (engine/src/image_io.cpp). Only this module links OpenImageIO.
#include <algorithm>
#include <cstdint>
#include <exception>
#include <memory>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "image_io_module.hpp"

namespace {

using facet::Image;
using facet::OutputFormat;
using facet::image_module::EncodeRequest;
using facet::image_module::MemoryImage;
using facet::image_module::MemoryImageHeader;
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

// The reader of `image.format` alone, reading from `proxy`, opened (its header read). Alpha is
// kept as stored: OpenImageIO would otherwise premultiply a PNG's alpha, and glTF's is straight.
std::unique_ptr<OIIO::ImageInput> openMemory(const MemoryImage& image,
                                             OIIO::Filesystem::IOMemReader& proxy,
                                             OIIO::ImageSpec& spec, Status& status,
                                             std::string& error) {
  const std::string name = std::string("texture.") + (image.format ? image.format : "");
  // The proxy goes in the configuration too: open() takes it from there (without it there, it
  // would look for a file of that name).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::Filesystem::IOProxy* pointer = &proxy;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &pointer);
  auto in = OIIO::ImageInput::create(name, false, &config, &proxy);
  if (!in) {
    error = OIIO::geterror();
    status = Status::CannotRead;
    return nullptr;
  }
  if (!in->supports("ioproxy")) {
    error = std::string("the ") + in->format_name() + " reader cannot read from memory";
    status = Status::CannotRead;
    return nullptr;
  }
  if (!in->open(name, spec, config)) {
    error = in->geterror();
    if (error.empty()) error = OIIO::geterror();
    status = Status::CannotRead;
    return nullptr;
  }
  return in;
}

int bitsOf(const OIIO::ImageSpec& spec) {
  return static_cast<int>(spec.format.size()) * 8;
}

Status probeMemory(const MemoryImage& image, MemoryImageHeader& header, std::string& error) {
  try {
    OIIO::Filesystem::IOMemReader proxy(image.bytes, image.size);
    OIIO::ImageSpec spec;
    Status status = Status::Ok;
    auto in = openMemory(image, proxy, spec, status, error);
    if (!in) return status;
    header.width = spec.width;
    header.height = spec.height;
    header.channels = spec.nchannels;
    header.bitsPerChannel = bitsOf(spec);
    in->close();
    return Status::Ok;
  } catch (const std::exception& e) {
    error = e.what();
    return Status::CannotRead;
  }
}

Status decodeMemory(const MemoryImage& image, const MemoryImageHeader& expected,
                    std::vector<unsigned char>& rgba, std::string& error) {
  try {
    OIIO::Filesystem::IOMemReader proxy(image.bytes, image.size);
    OIIO::ImageSpec spec;
    Status status = Status::Ok;
    auto in = openMemory(image, proxy, spec, status, error);
    if (!in) return status;
    if (spec.width != expected.width || spec.height != expected.height ||
        spec.nchannels != expected.channels || spec.nchannels < 1 || spec.depth != 1) {
      error = "the header read differently the second time";
      return Status::DecodeFailed;
    }
    const int channels = std::min(spec.nchannels, 4);
    const std::size_t texels = static_cast<std::size_t>(spec.width) * spec.height;
    std::vector<unsigned char> stored(texels * static_cast<std::size_t>(channels));
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, stored.data())) {
      error = in->geterror();
      if (error.empty()) error = "the pixels could not be decoded";
      return Status::DecodeFailed;
    }
    in->close();
    rgba.resize(texels * 4);
    for (std::size_t i = 0; i < texels; ++i) {
      const unsigned char* s = stored.data() + i * static_cast<std::size_t>(channels);
      unsigned char* d = rgba.data() + i * 4;
      switch (channels) {
        case 1:  // grey
          d[0] = d[1] = d[2] = s[0];
          d[3] = 255;
          break;
        case 2:  // grey and alpha
          d[0] = d[1] = d[2] = s[0];
          d[3] = s[1];
          break;
        case 3:
          d[0] = s[0];
          d[1] = s[1];
          d[2] = s[2];
          d[3] = 255;
          break;
        default:
          std::copy(s, s + 4, d);
          break;
      }
    }
    return Status::Ok;
  } catch (const std::exception& e) {
    error = e.what();
    return Status::DecodeFailed;
  }
}

const facet::image_module::Table kTable{facet::image_module::kVersion, &encode, &decode,
                                        &probeMemory, &decodeMemory};

}  // namespace

extern "C" __attribute__((visibility("default"))) const facet::image_module::Table*
facet_image_module_table() {
  return &kTable;
}
