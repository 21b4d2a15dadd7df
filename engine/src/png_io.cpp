#include "png_io.hpp"

#include <libdeflate.h>
#include <png.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

namespace {

// libpng's filter bits (png.h), as EncodeOptions::filterBits carries them.
constexpr int kFilterNone = PNG_FILTER_NONE, kFilterSub = PNG_FILTER_SUB, kFilterUp = PNG_FILTER_UP,
              kFilterAvg = PNG_FILTER_AVG, kFilterPaeth = PNG_FILTER_PAETH;

void putU32(std::vector<unsigned char>& out, std::uint32_t value) {
  const unsigned char bytes[4] = {
      static_cast<unsigned char>(value >> 24), static_cast<unsigned char>(value >> 16),
      static_cast<unsigned char>(value >> 8), static_cast<unsigned char>(value)};
  out.insert(out.end(), bytes, bytes + 4);
}

void putChunk(std::vector<unsigned char>& out, const char type[4], const unsigned char* data,
              std::size_t length) {
  putU32(out, static_cast<std::uint32_t>(length));
  const std::size_t typeAt = out.size();
  out.insert(out.end(), type, type + 4);
  if (length != 0) out.insert(out.end(), data, data + length);
  putU32(out, static_cast<std::uint32_t>(libdeflate_crc32(0, out.data() + typeAt, length + 4)));
}

unsigned char paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return static_cast<unsigned char>(pa <= pb && pa <= pc ? a : (pb <= pc ? b : c));
}

// Filters one row of `length` bytes (`bpp` per pixel) with filter `Type` (0..4) into `out`.
// `prior` is the previous unfiltered row (zeros for the first). Returns libpng's heuristic cost:
// the sum of the filtered bytes taken as signed magnitudes. One loop per filter, so that the
// compiler vectorises each.
template <int Type>
std::uint64_t filterRowAs(const unsigned char* row, const unsigned char* prior, std::size_t length,
                          std::size_t bpp, unsigned char* out) {
  std::uint64_t cost = 0;
  for (std::size_t i = 0; i < length; ++i) {
    const int a = i >= bpp ? row[i - bpp] : 0;
    const int b = prior[i];
    int predicted = 0;
    if constexpr (Type == 1) predicted = a;
    if constexpr (Type == 2) predicted = b;
    if constexpr (Type == 3) predicted = (a + b) / 2;
    if constexpr (Type == 4) predicted = paeth(a, b, i >= bpp ? prior[i - bpp] : 0);
    const auto value = static_cast<unsigned char>(row[i] - predicted);
    out[i] = value;
    cost += value < 128 ? value : 256u - value;
  }
  return cost;
}

std::uint64_t filterRow(int type, const unsigned char* row, const unsigned char* prior,
                        std::size_t length, std::size_t bpp, unsigned char* out) {
  switch (type) {
    case 1:
      return filterRowAs<1>(row, prior, length, bpp, out);
    case 2:
      return filterRowAs<2>(row, prior, length, bpp, out);
    case 3:
      return filterRowAs<3>(row, prior, length, bpp, out);
    case 4:
      return filterRowAs<4>(row, prior, length, bpp, out);
    default:
      return filterRowAs<0>(row, prior, length, bpp, out);
  }
}

// One compressor per thread and level: libdeflate's are not thread-safe and cost ~1 MB each.
libdeflate_compressor* compressorFor(int level) {
  struct Owned {
    std::array<libdeflate_compressor*, 13> byLevel{};
    ~Owned() {
      for (libdeflate_compressor* c : byLevel)
        if (c != nullptr) libdeflate_free_compressor(c);
    }
  };
  thread_local Owned owned;
  libdeflate_compressor*& slot = owned.byLevel[static_cast<std::size_t>(level)];
  if (slot == nullptr) slot = libdeflate_alloc_compressor(level);
  return slot;
}

}  // namespace

bool encode(const Image& image, const EncodeOptions& options, std::vector<unsigned char>& out,
            std::string& error) {
  if (options.compressionLevel < 0 || options.compressionLevel > 12) {
    error = "compression level " + std::to_string(options.compressionLevel) + " not in [0, 12]";
    return false;
  }
  const std::size_t width = static_cast<std::size_t>(image.width);
  const std::size_t height = static_cast<std::size_t>(image.height);
  const std::size_t bpp = options.rgb ? 3 : 4;
  const std::size_t rowBytes = width * bpp;
  // The filters tried per row: one, or (several bits, or 0) the cheapest by libpng's heuristic.
  const int bits = options.filterBits == 0
                       ? kFilterNone | kFilterSub | kFilterUp | kFilterAvg | kFilterPaeth
                       : options.filterBits;
  const int filterBit[5] = {kFilterNone, kFilterSub, kFilterUp, kFilterAvg, kFilterPaeth};
  std::vector<unsigned char> filtered;
  std::vector<unsigned char> rgbRows;
  try {
    filtered.resize((rowBytes + 1) * height);
    if (options.rgb) rgbRows.resize(rowBytes * 2);
  } catch (const std::bad_alloc&) {
    error = "out of memory";
    return false;
  }
  std::vector<unsigned char> zeros(rowBytes, 0);
  std::vector<unsigned char> candidate(bits & (bits - 1) ? rowBytes : 0);
  const unsigned char* prior = zeros.data();
  for (std::size_t y = 0; y < height; ++y) {
    const unsigned char* rgba = image.bytes.data() + y * width * 4;
    const unsigned char* row = rgba;
    if (options.rgb) {  // strip the fourth byte of every pixel
      unsigned char* packed = rgbRows.data() + (y % 2) * rowBytes;
      for (std::size_t x = 0; x < width; ++x) std::memcpy(packed + 3 * x, rgba + 4 * x, 3);
      row = packed;
    }
    unsigned char* target = filtered.data() + y * (rowBytes + 1);
    int best = -1;
    std::uint64_t bestCost = 0;
    for (int type = 0; type < 5; ++type) {
      if ((bits & filterBit[type]) == 0) continue;
      if (best < 0) {
        bestCost = filterRow(type, row, prior, rowBytes, bpp, target + 1);
        best = type;
        continue;
      }
      const std::uint64_t cost = filterRow(type, row, prior, rowBytes, bpp, candidate.data());
      if (cost < bestCost) {
        bestCost = cost;
        best = type;
        std::memcpy(target + 1, candidate.data(), rowBytes);
      }
    }
    target[0] = static_cast<unsigned char>(best);
    prior = row;
  }

  libdeflate_compressor* compressor = compressorFor(options.compressionLevel);
  if (compressor == nullptr) {
    error = "out of memory";
    return false;
  }
  std::vector<unsigned char> idat;
  try {
    idat.resize(libdeflate_zlib_compress_bound(compressor, filtered.size()));
  } catch (const std::bad_alloc&) {
    error = "out of memory";
    return false;
  }
  const std::size_t compressed = libdeflate_zlib_compress(
      compressor, filtered.data(), filtered.size(), idat.data(), idat.size());
  if (compressed == 0) {
    error = "libdeflate could not compress the image";
    return false;
  }

  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  out.clear();
  out.reserve(compressed + 128);
  out.insert(out.end(), signature, signature + 8);
  std::vector<unsigned char> header;
  putU32(header, static_cast<std::uint32_t>(width));
  putU32(header, static_cast<std::uint32_t>(height));
  const unsigned char rest[5] = {8, static_cast<unsigned char>(options.rgb ? 2 : 6), 0, 0, 0};
  header.insert(header.end(), rest, rest + 5);
  putChunk(out, "IHDR", header.data(), header.size());
  if (options.srgb) {
    // As libpng's png_set_sRGB_gAMA_and_cHRM: sRGB (intent absolute), gAMA 1/2.2, cHRM BT.709.
    const unsigned char intent = PNG_sRGB_INTENT_ABSOLUTE;
    putChunk(out, "sRGB", &intent, 1);
    std::vector<unsigned char> gamma;
    putU32(gamma, 45455);
    putChunk(out, "gAMA", gamma.data(), gamma.size());
    std::vector<unsigned char> chromaticities;
    for (std::uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u})
      putU32(chromaticities, v);
    putChunk(out, "cHRM", chromaticities.data(), chromaticities.size());
  }
  putChunk(out, "IDAT", idat.data(), compressed);
  putChunk(out, "IEND", nullptr, 0);
  return true;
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
