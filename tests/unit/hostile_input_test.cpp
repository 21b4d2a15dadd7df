// Input written to do harm, at the engine's API: file names that end early or carry control
// characters.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "facet/errors.hpp"
#include "facet/image.hpp"

namespace facet {
namespace {

Image tinyImage() {
  Image image;
  image.width = image.height = 2;
  image.bytes.assign(16, 200);
  return image;
}

TEST(OutputPath, ANulOrControlCharacterIsAProblem) {
  EXPECT_FALSE(outputPathProblem("out/a.png"));
  EXPECT_FALSE(outputPathProblem("out/\xc3\xa9t\xc3\xa9.png"));  // UTF-8 is fine
  EXPECT_EQ(outputPathProblem(std::string("../victim.txt\0.png", 18)),
            "a NUL character is not allowed in a file name");
  EXPECT_EQ(outputPathProblem("a\x1b[31m.png"),
            "control characters are not allowed in a file name");
  EXPECT_TRUE(outputPathProblem("a\nb.png"));
  EXPECT_TRUE(outputPathProblem("a\x7f.png"));
}

TEST(OutputPath, WriteImageRefusesANameWithANulAndWritesNothing) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("facet-nul-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::filesystem::path victim = folder / "victim.txt";
  std::ofstream(victim) << "precious\n";
  const std::string hostile = victim.string() + std::string(1, '\0') + ".png";
  EXPECT_THROW(writeImage(hostile, tinyImage()), InputError);
  std::ifstream in(victim);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "precious");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder),
                          std::filesystem::directory_iterator()),
            1);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace facet
