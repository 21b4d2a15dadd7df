// writeImage / readImage without a device: 8-bit PNG through libpng in the engine, the other
// formats through the image module (docs/ARCHITECTURE.md, "Image module").
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace facet
