// Input written to do harm, at the engine's API: file names that end early, carry control
// characters or are too long for the file system; messages that would print escape sequences;
// FIFOs and devices given as input files.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <string>

#include "facet/errors.hpp"
#include "facet/image.hpp"
#include "facet/scene_loader.hpp"
#include "facet/strict_json.hpp"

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

namespace facet {
namespace {

// ---- Messages print input text escaped and cut (docs/LIMITS.md, "Messages") ------------

TEST(Printable, ControlCharactersAndInvalidUtf8AreEscaped) {
  EXPECT_EQ(printable("plain text", 200), "plain text");
  EXPECT_EQ(printable("\x1b[2Jred", 200), "\\u001b[2Jred");
  EXPECT_EQ(printable(std::string("a\0b", 3), 200), "a\\u0000b");
  EXPECT_EQ(printable("tab\tnew\nline\x7f", 200), "tab\\u0009new\\u000aline\\u007f");
  EXPECT_EQ(printable("bad \xff byte", 200), "bad \\xff byte");
  EXPECT_EQ(printable("\xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82", 200),
            "\xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82");  // UTF-8 stays as it is
  EXPECT_EQ(printable("\xc0\xaf", 200), "\\xc0\\xaf");           // overlong '/'
  EXPECT_EQ(printable("\xed\xa0\x80", 200), "\\xed\\xa0\\x80");  // a surrogate
  EXPECT_EQ(printable("\xe2\x82", 200), "\\xe2\\x82");           // cut short
  EXPECT_EQ(printable("\xc2\x9b"
                      "31m",
                      200),
            "\\u009b31m");  // C1 CSI
  EXPECT_EQ(printable("abc\xe2\x80\xae"
                      "cba",
                      200),
            "abc\\u202ecba");  // right-to-left override
}

TEST(Printable, LongTextKeepsItsFirstCharactersAndSaysHowLongItWas) {
  EXPECT_EQ(printable(std::string(200, 'a'), 200), std::string(200, 'a'));
  EXPECT_EQ(printable(std::string(5000, 'a'), 200),
            std::string(200, 'a') + "... (5000 characters)");
  // Characters, not bytes: 201 two-byte characters.
  std::string accents;
  for (int i = 0; i < 201; ++i) accents += "\xc3\xa9";
  const std::string cut = printable(accents, 200);
  EXPECT_EQ(cut, accents.substr(0, 400) + "... (201 characters)");
}

TEST(Printable, PrintingTwiceChangesNothing) {
  const std::string once = printable("\x1b]0;title\x07 \xff", 200);
  EXPECT_EQ(printable(once, 200), once);
}

TEST(InputErrorMessage, NamesAndValuesAreEscapedAndCutOnce) {
  const InputError e("scene.json", "objects[0].\x1b[2J", std::string(5000, 'u'), "unknown field");
  const std::string what = e.what();
  EXPECT_EQ(what, "scene.json: objects[0].\\u001b[2J = " + std::string(200, 'u') +
                      "... (5000 characters): unknown field");
  EXPECT_EQ(what.find('\x1b'), std::string::npos);
  // The accessors keep the text as given, so a message built from them is escaped once.
  EXPECT_EQ(e.field(), "objects[0].\x1b[2J");
  EXPECT_EQ(e.value().size(), 5000u);
  EXPECT_EQ(e.why(), "unknown field");
  const InputError again("jobs.json", "jobs[0].scene", "\"s.json\"",
                         std::string("cannot load the scene: ") + e.what());
  EXPECT_NE(std::string(again.what()).find("objects[0].\\u001b[2J"), std::string::npos);
}

TEST(InputErrorMessage, TheReasonIsCutAtItsOwnLimit) {
  const InputError e("a", "b", "c", std::string(3000, 'r'));
  EXPECT_EQ(std::string(e.what()),
            "a: b = c: " + std::string(kPrintedReasonLimit, 'r') + "... (3000 characters)");
}

}  // namespace
}  // namespace facet

namespace facet {
namespace {

// ---- Names the file system cannot take, and formats a file type cannot hold ------------

TEST(OutputPath, NamesTheFileSystemCannotTakeAreAProblem) {
  EXPECT_FALSE(outputPathProblem("out/" + std::string(kMaxOutputNameBytes - 4, 'a') + ".png"));
  const auto name = outputPathProblem("out/" + std::string(kMaxOutputNameBytes - 3, 'a') + ".png");
  ASSERT_TRUE(name);
  EXPECT_NE(name->find("is 243 bytes; an output's name may have at most 242"), std::string::npos)
      << *name;
  const auto folder = outputPathProblem(std::string(256, 'f') + "/a.png");
  ASSERT_TRUE(folder);
  EXPECT_NE(folder->find("is 256 bytes; the file system takes at most 255"), std::string::npos);
  std::string deep;
  while (deep.size() <= kMaxPathBytes) deep += std::string(100, 'd') + "/";
  const auto path = outputPathProblem(deep + "a.png");
  ASSERT_TRUE(path);
  EXPECT_NE(path->find("the file system takes at most 4095"), std::string::npos);
}

TEST(OutputPath, AFloatImageNeedsExrOrTiff) {
  EXPECT_TRUE(outputFormatProblem("a.png", OutputFormat::Rgba32F));
  EXPECT_TRUE(outputFormatProblem("a.JPG", OutputFormat::Rgba32F));
  EXPECT_FALSE(outputFormatProblem("a.exr", OutputFormat::Rgba32F));
  EXPECT_FALSE(outputFormatProblem("a.tif", OutputFormat::Rgba32F));
  EXPECT_FALSE(outputFormatProblem("a.png", OutputFormat::Rgba8));
  Image floats;
  floats.width = floats.height = 1;
  floats.format = OutputFormat::Rgba32F;
  floats.floats = {0.5f, 0.5f, 0.5f, 1.0f};
  EXPECT_THROW(writeImage(std::filesystem::temp_directory_path() / "facet-float.png", floats),
               InputError);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::temp_directory_path() / "facet-float.png"));
}

// ---- FIFOs, devices and folders are refused before they are opened ---------------------

class SpecialFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ =
        std::filesystem::temp_directory_path() / ("facet-special-" + std::to_string(::getpid()));
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::filesystem::path fifo(const std::string& name) {
    const auto path = folder_ / name;
    EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0);
    return path;
  }
  // Runs `load` on a thread; if it has not returned within 10 s (it waits for a writer), opens
  // `pipe` for writing to let it go, and fails.
  std::string errorWithin(const std::function<void()>& load, const std::filesystem::path& pipe) {
    auto result = std::async(std::launch::async, [&] {
      try {
        load();
      } catch (const InputError& e) {
        return std::string(e.what());
      }
      return std::string("(no error)");
    });
    if (result.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
      const int fd = ::open(pipe.c_str(), O_WRONLY | O_NONBLOCK);
      ADD_FAILURE() << "blocked on " << pipe;
      if (fd >= 0) ::close(fd);
    }
    return result.get();
  }
  std::filesystem::path folder_;
};

TEST_F(SpecialFiles, AFifoSceneFileIsRefusedAtOnce) {
  const auto pipe = fifo("scene.json");
  const std::string error = errorWithin([&] { loadSceneFile(pipe); }, pipe);
  EXPECT_EQ(error, pipe.string() + ": file = " + pipe.string() +
                       ": is a FIFO (named pipe), not a scene file");
}

TEST_F(SpecialFiles, AFifoOrFolderAsAModelFileIsRefusedNamingTheField) {
  const auto pipe = fifo("model.gltf");
  std::filesystem::create_directory(folder_ / "folder.glb");
  std::ofstream(folder_ / "scene.json") << R"({"models": [{"file": "model.gltf"}]})";
  std::string error = errorWithin([&] { loadSceneFile(folder_ / "scene.json"); }, pipe);
  EXPECT_NE(error.find("scene.json: models[0].file = \"model.gltf\": is a FIFO (named pipe), not "
                       "a glTF file"),
            std::string::npos)
      << error;
  std::ofstream(folder_ / "scene.json") << R"({"models": [{"file": "folder.glb"}]})";
  error = errorWithin([&] { loadSceneFile(folder_ / "scene.json"); }, pipe);
  EXPECT_NE(error.find("models[0].file = \"folder.glb\": is a directory, not a glTF file"),
            std::string::npos)
      << error;
}

TEST_F(SpecialFiles, DevicesAreNamedForWhatTheyAre) {
  EXPECT_EQ(specialFileProblem("/dev/null", "scene file"),
            "is a character device, not a scene file");
  EXPECT_EQ(specialFileProblem(folder_, "scene file"), "is a directory, not a scene file");
  EXPECT_FALSE(specialFileProblem(folder_ / "missing.json", "scene file"));
  std::ofstream(folder_ / "plain.json") << "{}";
  EXPECT_FALSE(specialFileProblem(folder_ / "plain.json", "scene file"));
}

}  // namespace
}  // namespace facet
