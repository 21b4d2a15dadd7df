// writeImage / readImage without a device: 8-bit PNG through libpng in the engine, the other
// formats through the image module (docs/ARCHITECTURE.md, "Image module"); and textures decoded
// from memory through the module (decodeTexture: PNG and JPEG to 8-bit RGBA, docs/GLTF.md).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "../support/gltf_writer.hpp"
#include "facet/errors.hpp"
#include "facet/image.hpp"

namespace facet {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("facet-image-io-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

// Every byte value in every channel, alpha not all 255 unless `opaque`.
Image pattern(int width, int height, bool opaque) {
  Image image;
  image.width = width;
  image.height = height;
  image.bytes.resize(static_cast<std::size_t>(width) * height * 4);
  for (std::size_t i = 0; i < image.bytes.size(); ++i)
    image.bytes[i] = static_cast<std::uint8_t>((i * 37 + i / 11) & 0xff);
  if (opaque)
    for (std::size_t i = 3; i < image.bytes.size(); i += 4) image.bytes[i] = 255;
  return image;
}

class ImageIo : public testing::Test {
 protected:
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(scratch("").parent_path(), ignored);
  }
};

std::vector<char> fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(ImageIo, PngRoundTripsExactlyWithEveryFilterAndLevel) {
  const Image image = pattern(37, 23, false);
  const PngFilter filters[] = {PngFilter::Adaptive, PngFilter::None,    PngFilter::Sub,
                               PngFilter::Up,       PngFilter::Average, PngFilter::Paeth};
  for (PngFilter filter : filters)
    for (int level : {0, 6, 9}) {
      ImageWriteOptions options;
      options.pngFilter = filter;
      options.pngCompressionLevel = level;
      const auto path = scratch("round.png");
      writeImage(path, image, options);
      const Image back = readImage(path);
      EXPECT_EQ(back.width, 37);
      EXPECT_EQ(back.height, 23);
      EXPECT_EQ(back.bytes, image.bytes) << toString(filter) << " level " << level;
    }
}

TEST_F(ImageIo, OpaquePngIsStoredAsRgbAndReadsBackAsRgba) {
  const Image image = pattern(16, 9, true);
  ImageWriteOptions rgb;
  rgb.dropOpaqueAlpha = true;
  writeImage(scratch("rgb.png"), image, rgb);
  writeImage(scratch("rgba.png"), image);
  const std::vector<char> a = fileBytes(scratch("rgb.png"));
  const std::vector<char> b = fileBytes(scratch("rgba.png"));
  ASSERT_GT(a.size(), 26u);
  EXPECT_EQ(a[25], 2) << "IHDR colour type RGB";
  EXPECT_EQ(b[25], 6) << "IHDR colour type RGBA";
  EXPECT_EQ(readImage(scratch("rgb.png")).bytes, image.bytes);
}

TEST_F(ImageIo, SrgbPngCarriesAnSrgbChunk) {
  Image image = pattern(8, 8, true);
  image.format = OutputFormat::Rgba8Srgb;
  writeImage(scratch("srgb.png"), image);
  const std::vector<char> bytes = fileBytes(scratch("srgb.png"));
  const std::string text(bytes.begin(), bytes.end());
  EXPECT_NE(text.find("sRGB"), std::string::npos);
  EXPECT_EQ(readImage(scratch("srgb.png")).bytes, image.bytes);
}

TEST_F(ImageIo, TiffAndExrGoThroughTheModuleAndRoundTrip) {
  const Image image = pattern(12, 7, false);
  writeImage(scratch("a.tif"), image);
  EXPECT_EQ(readImage(scratch("a.tif")).bytes, image.bytes);

  Image floats;
  floats.width = 5;
  floats.height = 3;
  floats.format = OutputFormat::Rgba32F;
  for (int i = 0; i < 5 * 3 * 4; ++i) floats.floats.push_back(0.1f * static_cast<float>(i) - 1);
  writeImage(scratch("a.exr"), floats);
  const Image back = readImage(scratch("a.exr"));
  EXPECT_EQ(back.format, OutputFormat::Rgba32F);
  EXPECT_EQ(back.floats, floats.floats);
}

TEST_F(ImageIo, AFileNamedPngThatIsNotOneIsReadByContent) {
  const Image image = pattern(6, 4, false);
  writeImage(scratch("b.tif"), image);
  std::filesystem::copy_file(scratch("b.tif"), scratch("really-a-tiff.png"),
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(readImage(scratch("really-a-tiff.png")).bytes, image.bytes);
}

TEST_F(ImageIo, TruncatedPngIsAnInputErrorNamingTheFile) {
  writeImage(scratch("whole.png"), pattern(64, 64, false));
  std::vector<char> bytes = fileBytes(scratch("whole.png"));
  bytes.resize(bytes.size() / 2);
  {
    std::ofstream out(scratch("half.png"), std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  try {
    readImage(scratch("half.png"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("half.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("decode failed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readImage(scratch("no-such-file.png")), InputError);
}

TEST(ImageIoRouting, OnlyNonPngOutputsNeedTheModule) {
  EXPECT_FALSE(writeNeedsImageModule("a.png", OutputFormat::Rgba8));
  EXPECT_FALSE(writeNeedsImageModule("a.PNG", OutputFormat::Rgba8Srgb));
  EXPECT_TRUE(writeNeedsImageModule("a.png", OutputFormat::Rgba32F));
  EXPECT_TRUE(writeNeedsImageModule("a.exr", OutputFormat::Rgba32F));
  EXPECT_TRUE(writeNeedsImageModule("a.jpg", OutputFormat::Rgba8));
}

// ---- Textures from memory ----------------------------------------------------------------

TextureImage decode(const std::string& bytes, const TextureLimits& limits = {}) {
  return decodeTexture(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "t",
                       limits);
}

std::string decodeError(const std::string& bytes, const TextureLimits& limits = {}) {
  try {
    decode(bytes, limits);
  } catch (const TextureDecodeError& e) {
    return e.what();
  }
  return "(no error)";
}

std::vector<std::uint8_t> bytesOf(std::initializer_list<int> values) {
  std::vector<std::uint8_t> out;
  for (int v : values) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

TEST(TextureDecode, RgbaPngIsReadExactlyTopRowFirst) {
  // 2 x 2: red, green / blue, half-transparent white. Alpha stays straight (not premultiplied).
  const std::string png = test::pngBytes(
      2, 2, 4, 8, {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128});
  const TextureImage image = decode(png);
  EXPECT_EQ(image.name, "t");
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.rgba,
            bytesOf({255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128}));
}

TEST(TextureDecode, GreyGreyAlphaAndRgbAreExpandedToRgba) {
  EXPECT_EQ(decode(test::pngBytes(2, 1, 1, 8, {10, 200})).rgba,
            bytesOf({10, 10, 10, 255, 200, 200, 200, 255}));
  EXPECT_EQ(decode(test::pngBytes(2, 1, 2, 8, {10, 20, 200, 0})).rgba,
            bytesOf({10, 10, 10, 20, 200, 200, 200, 0}));
  EXPECT_EQ(decode(test::pngBytes(1, 2, 3, 8, {1, 2, 3, 4, 5, 6})).rgba,
            bytesOf({1, 2, 3, 255, 4, 5, 6, 255}));
}

TEST(TextureDecode, SixteenBitChannelsAreRoundedToEight) {
  // v / 65535 * 255 rounded: 0x1234 = 4660 -> 18.13 -> 18; 0x8080 -> 128; 65535 -> 255.
  const TextureImage image = decode(test::pngBytes(1, 1, 4, 16, {0x1234, 0x8080, 65535, 0}));
  EXPECT_EQ(image.rgba, bytesOf({18, 128, 255, 0}));
  EXPECT_EQ(readImageHeader(
                reinterpret_cast<const std::uint8_t*>(test::pngBytes(1, 1, 1, 16, {1}).data()),
                test::pngBytes(1, 1, 1, 16, {1}).size())
                .bitsPerChannel,
            16);
}

TEST(TextureDecode, JpegIsDecodedCloseToWhatWasWritten) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("facet-texture-jpeg-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Image flat;
  flat.width = 16;
  flat.height = 8;
  for (int i = 0; i < 16 * 8; ++i) flat.bytes.insert(flat.bytes.end(), {200, 100, 50, 255});
  ImageWriteOptions options;
  options.jpegQuality = 100;
  writeImage(dir / "flat.jpg", flat, options);
  const std::vector<char> file = fileBytes(dir / "flat.jpg");
  std::filesystem::remove_all(dir);
  const std::string bytes(file.begin(), file.end());
  EXPECT_EQ(encodedImageType(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
            EncodedImageType::Jpeg);
  const TextureImage image = decode(bytes);
  ASSERT_EQ(image.width, 16);
  ASSERT_EQ(image.height, 8);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    EXPECT_NEAR(image.rgba[i], 200, 3);
    EXPECT_NEAR(image.rgba[i + 1], 100, 3);
    EXPECT_NEAR(image.rgba[i + 2], 50, 3);
    EXPECT_EQ(image.rgba[i + 3], 255);
  }
}

TEST(TextureDecode, TruncatedOrCorruptDataIsATextureDecodeError) {
  std::vector<std::uint16_t> noise;
  for (int i = 0; i < 64 * 64 * 3; ++i) noise.push_back(static_cast<std::uint16_t>(i * 7 % 251));
  const std::string png = test::pngBytes(64, 64, 3, 8, noise);
  // Cut anywhere: refused before the decoder reads past the end.
  EXPECT_EQ(decodeError(png.substr(0, png.size() / 2)),
            "the PNG data is truncated: chunk 33 needs " +
                std::to_string(64 * (64 * 3 + 1) + 12 + 11) + " bytes, " +
                std::to_string(png.size() / 2 - 33) + " remain");
  EXPECT_EQ(decodeError(png.substr(0, 20)),
            "the PNG data is truncated: chunk 8 needs 25 bytes, 12 remain");
  EXPECT_EQ(decodeError(png.substr(0, png.size() - 12)), "the PNG data is truncated: it ends (" +
                                                             std::to_string(png.size() - 12) +
                                                             " bytes) before its IEND chunk");
  // Whole chunks, but the compressed data inside is broken: the decoder says so.
  std::string corrupt = png;
  for (std::size_t i = 45; i < 60; ++i) corrupt[i] = '\x5a';
  EXPECT_EQ(decodeError(corrupt).rfind("the PNG ", 0), 0u) << decodeError(corrupt);
  // A JPEG signature with nothing of a JPEG after it.
  EXPECT_EQ(decodeError(std::string("\xff\xd8\xff\xe0garbage garbage garbage", 26))
                .rfind("the JPEG header cannot be read", 0),
            0u)
      << decodeError(std::string("\xff\xd8\xff\xe0garbage garbage garbage", 26));
}

TEST(TextureDecode, AbsurdDimensionsAreRefusedFromTheHeaderAlone) {
  // The header claims 100000 x 100000 texels over 1 x 1 of data: refused before any pixel.
  const std::string huge = test::pngBytes(1, 1, 4, 8, {1, 2, 3, 4}, 100000, 100000);
  EXPECT_EQ(decodeError(huge), "100000 x 100000 texels: over the limit of 16384 a side");
  const std::string wide = test::pngBytes(1, 1, 4, 8, {1, 2, 3, 4}, 16384, 8192);
  EXPECT_EQ(decodeError(wide), "16384 x 8192 texels: over the limit of 67108864 texels an image");
  TextureLimits small;
  small.maxSide = 2;
  EXPECT_EQ(decodeError(test::pngBytes(3, 1, 1, 8, {0, 0, 0}), small),
            "3 x 1 texels: over the limit of 2 a side");
  EncodedImageHeader empty;
  empty.width = 0;
  empty.height = 16;
  empty.channels = 4;
  EXPECT_EQ(textureSizeProblem(empty, {}), "0 x 16 texels: an image needs at least one texel");
}

TEST(TextureDecode, OnlyPngAndJpegAreRead) {
  EXPECT_EQ(decodeError("just some text, no image"),
            "not an image: the bytes are neither PNG nor JPEG");
  const std::string ktx2("\xabKTX 20\xbb\r\n\x1a\n\0\0\0\0", 16);
  EXPECT_EQ(encodedImageType(reinterpret_cast<const std::uint8_t*>(ktx2.data()), ktx2.size()),
            EncodedImageType::Ktx2);
  EXPECT_EQ(decodeError(ktx2), "a KTX2 image: only PNG and JPEG textures are read");
  EXPECT_EQ(decodeError("GIF89a......"), "a GIF image: only PNG and JPEG textures are read");
  EXPECT_EQ(decodeError(""), "not an image: the bytes are neither PNG nor JPEG");
}

TEST(TextureDecode, SeveralImagesDecodeAtOnce) {
  std::vector<std::string> pngs;
  for (int i = 0; i < 8; ++i)
    pngs.push_back(test::pngBytes(
        32, 32, 1, 8, std::vector<std::uint16_t>(32 * 32, static_cast<std::uint16_t>(i * 30))));
  std::vector<TextureImage> images(pngs.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < pngs.size(); ++i)
    threads.emplace_back([&, i] { images[i] = decode(pngs[i]); });
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < images.size(); ++i) {
    ASSERT_EQ(images[i].rgba.size(), 32u * 32u * 4u);
    EXPECT_EQ(images[i].rgba[0], i * 30);
    EXPECT_EQ(images[i].rgba[3], 255);
  }
}

}  // namespace
}  // namespace facet
