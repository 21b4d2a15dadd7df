// Job files written to do harm: names that end early, outputs that climb out of the output
// folder, files that are not what they claim, and sizes that exhaust memory or time. Each is an
// InputError that names the job file, the job's field and the value, before anything is rendered.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "batch/job.hpp"
#include "facet/errors.hpp"

namespace facet::batch {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(FACET_SOURCE_DIR) / "scenes";

std::string errorOf(const std::string& text, const JobFileOptions& options = {"/batch-out"}) {
  try {
    parseJobs(text, "jobs.json", false, kScenes, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(HostileJobFile, NulInAnOutputTemplateIsRefusedNamingTheFieldAndValue) {
  // The NUL would end the name the system sees ("../victim.txt") after the extension check read
  // ".png".
  const std::string error = errorOf(
      R"({"jobs": [{"scene": "lecture_sphere.json", "output": "../victim.txt\u0000.png"}]})");
  EXPECT_EQ(error,
            "jobs.json: jobs[0].output = \"../victim.txt\\u0000.png\": a NUL character is not "
            "allowed in a file name");
}

TEST(HostileJobFile, ControlCharactersInAnOutputAreRefused) {
  for (const char* output :
       {R"(x\u001b[2J.png)", R"(a\nb.png)", R"(tab\there.png)", R"(del\u007f.png)"}) {
    const std::string error = errorOf(R"({"jobs": [{"scene": "lecture_sphere.json", "output": ")" +
                                      std::string(output) + R"("}]})");
    EXPECT_NE(error.find("jobs.json: jobs[0].output = "), std::string::npos) << error;
    EXPECT_NE(error.find("control characters are not allowed in a file name"), std::string::npos)
        << error;
  }
}

TEST(HostileJobFile, AControlCharacterInTheSceneFileNameNeverReachesAnOutput) {
  // {scene} is the scene file's stem: a file name with an escape sequence must not reach a path.
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("facet-hostile-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(kScenes / "minimal.json",
                             folder /
                                 "a\x1b"
                                 "b.json",
                             std::filesystem::copy_options::overwrite_existing);
  std::string error;
  try {
    parseJobs(R"({"jobs": [{"scene": "a\u001bb.json", "output": "{scene}.png"}]})", "jobs.json",
              false, folder, {"/batch-out"});
  } catch (const InputError& e) {
    error = e.what();
  }
  std::filesystem::remove_all(folder);
  EXPECT_NE(error.find("jobs.json: jobs[0]."), std::string::npos) << error;
  EXPECT_NE(error.find("control characters are not allowed"), std::string::npos) << error;
}

}  // namespace
}  // namespace facet::batch
