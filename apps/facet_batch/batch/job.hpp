// A batch job file (docs/BATCH.md) read into the list of images to render. Everything here is
// plain CPU work: the file is parsed, its sweeps and turntables expanded, every scene loaded once
// and every override checked with the scene file's own rules, before any device exists. A bad
// file throws facet::InputError naming the job file, the job and the field.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "facet/image.hpp"
#include "facet/renderer.hpp"
#include "facet/scene.hpp"

namespace facet::batch {

enum class FileFormat { Png, Jpeg, Exr, Tiff };
const char* toString(FileFormat format);

struct Job {
  std::size_t index = 0;  // position in the file's expansion order; what shards divide
  std::string label;      // names the job in messages: "jobs[3]", "jobs[3] #5", "line 7 #2"
  std::shared_ptr<const Scene> scene;  // shared by every job of the same scene file
  Camera camera;                       // the scene's, with the job's overrides and view
  std::shared_ptr<const std::vector<Light>> lights;  // null: the scene's own
  RenderSettings settings;
  std::filesystem::path output;  // absolute and normalised
  FileFormat fileFormat = FileFormat::Png;
  ImageWriteOptions encoding;
};

struct JobList {
  std::string source;  // the job file as it was named
  std::vector<Job> jobs;
};

// What reading a job file did, counted for tests and benchmarks (each is linear in the file).
struct JobFileWork {
  std::size_t jsonValues = 0;      // values the JSON reader built
  std::size_t entriesCounted = 0;  // entries whose images were counted before any was expanded
  std::size_t imagesExpanded = 0;  // images made by expanding entries
};

struct JobFileOptions {
  // Relative output paths are resolved against this folder (empty: the current folder).
  std::filesystem::path outputDir;
  // By default every output lies under outputDir: no absolute path, no "..", no symbolic link
  // that leads out of it (docs/BATCH.md, "Where outputs and scenes may lie"). True lifts that.
  bool allowOutsideOutput = false;
  // By default a scene path follows the rules of a glTF URI, relative to the job file's folder:
  // no absolute path, no "..", no scheme, no control character, and its real path (symbolic
  // links resolved) inside that folder. Each folder here may hold scene files too; absolute
  // paths and ".." are then allowed when they resolve inside one of them.
  std::vector<std::filesystem::path> sceneRoots;
  // Frames rendering at once: the run's memory budget counts this many images at a time.
  int framesInFlight = 3;
  // When set, the work done is added here.
  JobFileWork* work = nullptr;
};

// Reads a job file: JSON Lines when the name ends in .jsonl or .ndjson, else JSON.
JobList loadJobFile(const std::filesystem::path& path, const JobFileOptions& options = {});
// The same from text; `source` names it in messages and scene paths are relative to `baseDir`.
JobList parseJobs(const std::string& text, const std::string& source, bool jsonLines,
                  const std::filesystem::path& baseDir, const JobFileOptions& options = {});

// The scene the job renders: its scene file with the camera and lights replaced.
Scene composeScene(const Job& job);

// At most this many images per job file (a sweep multiplies quickly).
constexpr std::size_t kMaxJobs = 1'000'000;

}  // namespace facet::batch
