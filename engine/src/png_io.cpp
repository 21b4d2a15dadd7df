#include "png_io.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>

namespace facet::png {

namespace {

struct ErrorState {
  std::string* error;
};

extern "C" void onError(png_structp png, png_const_charp message) {
  auto* state = static_cast<ErrorState*>(png_get_error_ptr(png));
  if (state != nullptr && state->error != nullptr) *state->error = message;
  png_longjmp(png, 1);
}

extern "C" void onWarning(png_structp, png_const_charp) {}

struct Sink {
  std::vector<unsigned char>* out;
};

extern "C" void onWrite(png_structp png, png_bytep data, png_size_t length) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  try {
    sink->out->insert(sink->out->end(), data, data + length);
  } catch (const std::bad_alloc&) {
    png_error(png, "out of memory");
  }
}

extern "C" void onFlush(png_structp) {}

// The setjmp target holds only trivially destructible locals: libpng's errors longjmp here.
bool writeRows(png_structp png, png_infop info, const Image& image, const EncodeOptions& options,
               png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8,
               options.rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (options.srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
  png_set_compression_level(png, options.compressionLevel);
  if (options.filterBits != 0) png_set_filter(png, PNG_FILTER_TYPE_BASE, options.filterBits);
  png_write_info(png, info);
  // RGB from RGBA rows: libpng strips the fourth byte of every pixel.
  if (options.rgb) png_set_filler(png, 0, PNG_FILLER_AFTER);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

bool readRows(png_structp png, png_infop info, std::FILE* file, png_uint_32& width,
              png_uint_32& height, int& channels, bool& handled) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_read_info(png, info);
  int depth = 0, colour = 0, interlace = 0;
  png_get_IHDR(png, info, &width, &height, &depth, &colour, &interlace, nullptr, nullptr);
  handled = depth == 8 && (colour == PNG_COLOR_TYPE_RGB || colour == PNG_COLOR_TYPE_RGB_ALPHA) &&
            !png_get_valid(png, info, PNG_INFO_tRNS);
  channels = colour == PNG_COLOR_TYPE_RGB ? 3 : 4;
  if (handled && interlace != PNG_INTERLACE_NONE) png_set_interlace_handling(png);
  if (handled) png_read_update_info(png, info);
  return true;
}

bool readImageRows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  return true;
}

}  // namespace

bool encode(const Image& image, const EncodeOptions& options, std::vector<unsigned char>& out,
            std::string& error) {
  ErrorState state{&error};
  Sink sink{&out};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onError, onWarning);
  if (png == nullptr) {
    error = "libpng cannot start";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    error = "libpng cannot start";
    return false;
  }
  png_set_write_fn(png, &sink, onWrite, onFlush);
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y)
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(image.bytes.data() + static_cast<std::size_t>(y) *
                                                       static_cast<std::size_t>(image.width) * 4);
  const bool ok = writeRows(png, info, image, options, rows.data());
  png_destroy_write_struct(&png, &info);
  return ok;
}

DecodeResult decode(const std::filesystem::path& path, Image& image, std::string& error) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) {
    error = std::strerror(errno);
    return DecodeResult::CannotOpen;
  }
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0)
    return DecodeResult::NotHandled;
  ErrorState state{&error};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, onError, onWarning);
  if (png == nullptr) return DecodeResult::NotHandled;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return DecodeResult::NotHandled;
  }
  png_set_sig_bytes(png, sizeof signature);
  png_uint_32 width = 0, height = 0;
  int channels = 4;
  bool handled = false;
  if (!readRows(png, info, file.get(), width, height, channels, handled)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return DecodeResult::Failed;
  }
  if (!handled) {
    png_destroy_read_struct(&png, &info, nullptr);
    return DecodeResult::NotHandled;
  }
  const std::size_t w = width, h = height, c = static_cast<std::size_t>(channels);
  std::vector<unsigned char> pixels;
  std::vector<png_bytep> rows;
  try {
    pixels.resize(w * h * c);
    rows.resize(h);
  } catch (const std::bad_alloc&) {
    png_destroy_read_struct(&png, &info, nullptr);
    error = "image too large (" + std::to_string(w) + "x" + std::to_string(h) + ")";
    return DecodeResult::Failed;
  }
  for (std::size_t y = 0; y < h; ++y) rows[y] = pixels.data() + y * w * c;
  const bool ok = readImageRows(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) return DecodeResult::Failed;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.format = OutputFormat::Rgba8;
  image.floats.clear();
  image.bytes.assign(w * h * 4, 255);
  for (std::size_t i = 0; i < w * h; ++i) std::memcpy(&image.bytes[i * 4], &pixels[i * c], c);
  return DecodeResult::Decoded;
}

}  // namespace facet::png
