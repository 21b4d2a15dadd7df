// Job files written to do harm: names that end early, outputs that climb out of the output
// folder, files that are not what they claim, and sizes that exhaust memory or time. Each is an
// InputError that names the job file, the job's field and the value, before anything is rendered.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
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

// A scratch folder of its own for each test, removed at the end.
class Scratch {
 public:
  explicit Scratch(const std::string& name)
      : root_(std::filesystem::temp_directory_path() /
              ("facet-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  ~Scratch() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }
  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path folder(const std::string& name) const {
    std::filesystem::create_directories(root_ / name);
    return root_ / name;
  }

 private:
  std::filesystem::path root_;
};

std::string errorIn(const std::string& text, const std::filesystem::path& jobFolder,
                    const JobFileOptions& options) {
  try {
    parseJobs(text, "jobs.json", false, jobFolder, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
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

// ---- Outputs stay under the output folder ---------------------------------------------

TEST(OutputConfinement, AbsolutePathsAndParentSegmentsAreRefusedByDefault) {
  EXPECT_EQ(errorOf(R"({"jobs": [{"scene": "@default", "output": "/tmp/x.png"}]})"),
            "jobs.json: jobs[0].output = \"/tmp/x.png\": \"/tmp/x.png\": absolute paths are not "
            "allowed: outputs lie under the output folder (--allow-outside-output allows them)");
  EXPECT_EQ(errorOf(R"({"jobs": [{"scene": "@default", "output": "a/../../x.png"}]})"),
            "jobs.json: jobs[0].output = \"a/../../x.png\": \"a/../../x.png\": \"..\" is not "
            "allowed: outputs lie under the output folder (--allow-outside-output allows it)");
}

TEST(OutputConfinement, AllowOutsideOutputLiftsTheRule) {
  JobFileOptions options{"/batch-out"};
  options.allowOutsideOutput = true;
  const JobList list = parseJobs(R"({"jobs": [{"scene": "@default", "output": "/tmp/x.png"},
      {"scene": "@default", "output": "../y.png"}]})",
                                 "jobs.json", false, kScenes, options);
  ASSERT_EQ(list.jobs.size(), 2u);
  EXPECT_EQ(list.jobs[0].output, "/tmp/x.png");
  EXPECT_EQ(list.jobs[1].output, "/y.png");
}

TEST(OutputConfinement, ASymbolicLinkThatLeadsOutIsRefused) {
  Scratch scratch("symlink-out");
  const auto out = scratch.folder("out");
  const auto elsewhere = scratch.folder("elsewhere");
  std::filesystem::create_directory_symlink(elsewhere, out / "link");
  std::filesystem::create_symlink(elsewhere / "victim.png", out / "file-link.png");
  JobFileOptions options{out};
  const std::string folder =
      errorIn(R"({"jobs": [{"scene": "@default", "output": "link/a.png"}]})", kScenes, options);
  EXPECT_TRUE(contains(folder,
                       "jobs.json: jobs[0].output = \"link/a.png\": \"link/a.png\" leads "
                       "out of the output folder"))
      << folder;
  EXPECT_TRUE(contains(folder, "through a symbolic link")) << folder;
  const std::string file =
      errorIn(R"({"jobs": [{"scene": "@default", "output": "file-link.png"}]})", kScenes, options);
  EXPECT_TRUE(contains(file, "leads out of the output folder")) << file;
  // A link that stays inside is fine.
  std::filesystem::create_directory_symlink(scratch.folder("out/real"), out / "inside");
  EXPECT_EQ(parseJobs(R"({"jobs": [{"scene": "@default", "output": "inside/a.png"}]})", "jobs.json",
                      false, kScenes, options)
                .jobs.size(),
            1u);
}

TEST(OutputConfinement, TwoJobsWritingOneFileThroughASymbolicLinkIsAnError) {
  Scratch scratch("symlink-twice");
  const auto out = scratch.folder("out");
  scratch.folder("out/a");
  std::filesystem::create_directory_symlink(out / "a", out / "b");
  const std::string error = errorIn(R"({"jobs": [{"scene": "@default", "output": "a/x.png"},
      {"scene": "@default", "output": "b/x.png"}]})",
                                    kScenes, JobFileOptions{out});
  EXPECT_EQ(error,
            "jobs.json: jobs[1].output = \"b/x.png\": \"b/x.png\" is also the output of jobs[0]; "
            "every job needs its own output (use {view}, {method}, {index}, ... in the path)");
}

// ---- Scene paths follow the rules of a glTF URI, relative to the job file ---------------

TEST(SceneConfinement, AbsoluteParentAndSchemePathsAreRefusedByDefault) {
  EXPECT_EQ(errorOf(R"({"jobs": [{"scene": "/etc/passwd", "output": "a.png"}]})"),
            "jobs.json: jobs[0].scene = \"/etc/passwd\": absolute paths are not allowed: a scene "
            "path is relative to the job file's folder (--allow-root DIR allows scene files in "
            "DIR)");
  EXPECT_EQ(errorOf(R"({"jobs": [{"scene": "../scenes/minimal.json", "output": "a.png"}]})"),
            "jobs.json: jobs[0].scene = \"../scenes/minimal.json\": \"..\" is not allowed: scene "
            "files must lie inside the job file's folder (--allow-root DIR allows scene files in "
            "DIR)");
  EXPECT_TRUE(contains(errorOf(R"({"jobs": [{"scene": "file:minimal.json", "output": "a.png"}]})"),
                       "URI schemes (file:) are not followed"));
  EXPECT_TRUE(contains(errorOf(R"({"jobs": [{"scene": "a\\b.json", "output": "a.png"}]})"),
                       "backslashes are not allowed"));
}

TEST(SceneConfinement, ASymbolicLinkThatLeadsOutOfTheJobFolderIsRefused) {
  Scratch scratch("scene-link");
  const auto jobs = scratch.folder("jobs");
  std::filesystem::create_symlink(kScenes / "minimal.json", jobs / "linked.json");
  const std::string error = errorIn(R"({"jobs": [{"scene": "linked.json", "output": "a.png"}]})",
                                    jobs, JobFileOptions{"/batch-out"});
  EXPECT_EQ(error,
            "jobs.json: jobs[0].scene = \"linked.json\": resolves outside the job file's folder "
            "(symbolic links are followed before the check)");
  JobFileOptions allowed{"/batch-out"};
  allowed.sceneRoots.push_back(kScenes);
  EXPECT_EQ(parseJobs(R"({"jobs": [{"scene": "linked.json", "output": "a.png"},
      {"scene": ")" + (kScenes / "minimal.json").string() +
                          R"(", "output": "b.png"},
      {"scene": "../jobs/linked.json", "output": "c.png"}]})",
                      "jobs.json", false, jobs, allowed)
                .jobs.size(),
            3u);
}

TEST(SceneConfinement, AFileThatIsNotJsonIsNotQuoted) {
  // Allowed to read it (--allow-root /), the error still must not show its first line.
  Scratch scratch("not-json");
  const auto jobs = scratch.folder("jobs");
  std::ofstream(jobs / "passwd") << "root:x:0:0:root:/root:/bin/bash\n";
  const std::string error = errorIn(R"({"jobs": [{"scene": "passwd", "output": "a.png"}]})", jobs,
                                    JobFileOptions{"/batch-out"});
  EXPECT_TRUE(contains(error, "jobs.json: jobs[0].scene = \"passwd\": cannot load the scene: "))
      << error;
  EXPECT_TRUE(contains(error, "passwd: line 1 = (not shown): not JSON")) << error;
  EXPECT_FALSE(contains(error, "root:")) << error;
  EXPECT_FALSE(contains(error, "/bin/bash")) << error;
}

// ---- Work is linear, and limits are checked before the work --------------------------

std::string jobsText(std::size_t n, bool lines) {
  std::string text = lines ? "" : R"({"jobs": [)";
  for (std::size_t i = 0; i < n; ++i) {
    const std::string job =
        R"({"scene": "@default", "size": 8, "output": "o/)" + std::to_string(i) + R"(.png"})";
    text += lines ? job + "\n" : (i ? "," : "") + job;
  }
  return lines ? text : text + "]}";
}

JobFileWork workOf(const std::string& text, bool lines, std::size_t* jobs = nullptr) {
  JobFileWork work;
  JobFileOptions options{"/batch-out"};
  options.work = &work;
  const JobList list = parseJobs(text, "jobs.json", lines, kScenes, options);
  if (jobs) *jobs = list.jobs.size();
  return work;
}

TEST(JobFileWork, AJsonArrayOfJobsIsReadInWorkLinearInItsLength) {
  for (const bool lines : {false, true}) {
    std::size_t jobs = 0;
    const JobFileWork small = workOf(jobsText(1'000, lines), lines, &jobs);
    EXPECT_EQ(jobs, 1'000u);
    const JobFileWork large = workOf(jobsText(10'000, lines), lines, &jobs);
    EXPECT_EQ(jobs, 10'000u);
    // Each job is 4 values (the object, scene, size, output); the array and {"jobs"} add 2.
    EXPECT_EQ(large.jsonValues, 40'000u + (lines ? 0 : 2)) << lines;
    EXPECT_EQ(small.jsonValues, 4'000u + (lines ? 0 : 2)) << lines;
    EXPECT_EQ(large.entriesCounted, 10'000u);
    EXPECT_EQ(large.imagesExpanded, 10'000u);
  }
}

TEST(JobFileWork, AFileOverTheImageLimitIsRefusedBeforeExpandingAny) {
  // 1,001 entries of 1,000 views each: 1,001,000 images.
  std::string text = R"({"jobs": [)";
  for (int i = 0; i < 1'001; ++i)
    text += std::string(i ? "," : "") + R"({"scene": "@default", "output": "e)" +
            std::to_string(i) + R"(/{view}.png", "turntable": {"views": 1000}})";
  text += "]}";
  JobFileWork work;
  JobFileOptions options{"/batch-out"};
  options.work = &work;
  try {
    parseJobs(text, "jobs.json", false, kScenes, options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "jobs.json: jobs[1000] = (1000000 images before it, 1000 in it): the file makes "
              "more than 1000000 images (counted before expanding any)");
  }
  EXPECT_EQ(work.entriesCounted, 1'001u);
  EXPECT_EQ(work.imagesExpanded, 0u);
  // A sweep that multiplies past it, and views from the defaults, are counted the same way.
  EXPECT_TRUE(contains(
      errorOf(R"({"defaults": {"turntable": {"views": 1000}}, "jobs": [{"scene": "@default",
        "output": "{view}_{index}.png", "sweep": {"size": )" +
              [] {
                std::string sizes = "[";
                for (int i = 1; i <= 1001; ++i) sizes += (i > 1 ? "," : "") + std::to_string(i);
                return sizes + "]";
              }() +
              "}}]}"),
      "jobs[0] = (0 images before it, more than 1000000 in it): the file makes more than 1000000 "
      "images"));
}

TEST(JobFileWork, AnImageOverTheMemoryBudgetIsRefusedBeforeExpanding) {
  JobFileWork work;
  JobFileOptions options{"/batch-out"};
  options.work = &work;
  try {
    parseJobs(R"({"jobs": [{"scene": "@default", "output": "big.png", "size": 16384}]})",
              "jobs.json", false, kScenes, options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "jobs.json: jobs[0].size = 16384x16384: needs about 5121 MiB (5120 MiB for the "
              "rgba8 image, 1 MiB for the scene's meshes); one image may use at most 4096 MiB "
              "(docs/LIMITS.md)");
  }
  EXPECT_EQ(work.imagesExpanded, 0u);
  // Float at 8192 x 8192 is over it too; 8-bit at 8192 x 8192 is within it.
  EXPECT_TRUE(
      contains(errorOf(R"({"jobs": [{"scene": "@default", "output": "f.exr", "size": 8192}]})"),
               "needs about"));
  EXPECT_EQ(parseJobs(R"({"jobs": [{"scene": "@default", "output": "a.png", "size": 8192}]})",
                      "jobs.json", false, kScenes, JobFileOptions{"/batch-out"})
                .jobs.size(),
            1u);
}

TEST(JobFileWork, FramesInFlightOfTheLargestImageCountAgainstTheRunsBudget) {
  // 7000 x 7000 float is 3178 MiB: one fits an image's budget, three in flight do not fit a run's.
  const std::string text = R"({"jobs": [{"scene": "@default", "output": "f.exr", "size": 7000}]})";
  const std::string error = errorOf(text);
  EXPECT_TRUE(contains(error, "jobs.json: jobs = 1 scenes: the run needs about")) << error;
  EXPECT_TRUE(contains(error,
                       "for 3 frames in flight of the largest image); one run may use at "
                       "most 8192 MiB"))
      << error;
  JobFileOptions one{"/batch-out"};
  one.framesInFlight = 1;
  EXPECT_EQ(parseJobs(text, "jobs.json", false, kScenes, one).jobs.size(), 1u);
}

}  // namespace
}  // namespace facet::batch
