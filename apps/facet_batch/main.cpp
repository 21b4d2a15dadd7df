// facet_batch: renders every job of a batch file (docs/BATCH.md) with one engine, several frames
// in flight and the images encoded on writer threads; safe to kill and to run again (complete
// outputs are skipped), and shardable across machines.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "batch/job.hpp"
#include "batch/progress.hpp"
#include "batch/run.hpp"
#include "batch/shard.hpp"
#include "command_line.hpp"
#include "exit_codes.hpp"
#include "facet/errors.hpp"
#include "facet/image.hpp"

namespace {

using facet::cli::badFlag;
using facet::cli::parseInteger;
using facet::cli::parseNumber;

using facet::cli::kExitOk;
using facet::cli::kExitPartialFailure;  // some jobs failed (each reported); the others are done

constexpr const char* kUsage = R"(usage: facet_batch JOBS.json|JOBS.jsonl [options]

Renders every job of a batch file (docs/BATCH.md). Outputs that are already complete are skipped,
so a killed or failed run is resumed by running the same command again.

options:
  -o, --output-dir DIR     relative output paths are resolved here (default: the current folder)
      --allow-outside-output  outputs may lie outside the output folder (absolute paths, "..",
                           symbolic links that lead out); by default each lies under it
      --allow-root DIR     scene files may also lie in DIR (repeatable); by default a scene path
                           is relative to the job file's folder and lies inside it
      --overwrite          render every job, even those whose output is complete
      --shard I/N          render the I-th of N parts of the job list (I from 0); without it,
                           JOB_COMPLETION_INDEX (Kubernetes) or SLURM_ARRAY_TASK_ID (Slurm) choose
      --shard-count N      the number of parts for JOB_COMPLETION_INDEX (or FACET_SHARD_COUNT)
      --list               print this shard's jobs (index and output) and exit; no device needed
  -j, --writers N          threads that encode and write images (default: one per CPU)
      --frames-in-flight N frames rendering at once, 1..8 (default 3)
      --anisotropy N       textures' most anisotropic filtering, 1 (off) .. 16 (default: 8 on
                           GPUs, off on CPU devices, where it halves a textured frame's rate)
      --shader-cache DIR   Mesa's shader cache folder (default: $MESA_SHADER_CACHE_DIR if set,
                           else $XDG_CACHE_HOME/facet/shader-cache or ~/.cache/facet/shader-cache)
  -d, --device SEL         Vulkan device by index or name substring (default: $FACET_DEVICE,
                           else lavapipe)
      --validation         Khronos validation layer on; any message stops the run (exit 1)
      --progress STYLE     auto (a bar on a terminal, else lines) | bar | lines | none
      --progress-interval S  seconds between progress lines (default 10)
  -q, --quiet              errors only (no progress, no summary)
  -v, --verbose            the device, the shader cache and replaced outputs too
      --measure WHAT       a benchmark of one side of the pipeline; no output is touched:
                           render (render and read back every job, encode nothing) or encode
                           (encode and write the first job's image once per job, in a scratch
                           folder, on the writer threads)
  -h, --help               this text

exit status: 0 every job rendered or already complete; 1 Vulkan/device failure (the run stopped,
the images finished before it are whole); 2 bad input (flag, job file, scene, size, output
folder: nothing rendered); 3 some jobs failed (each reported, the others done); 5 out of memory;
128+N stopped by signal N (SIGINT, SIGTERM) after writing what was in flight. The same in every
Facet tool (README.md, "Exit status")
)";

struct Options {
  std::optional<std::string> jobFile;
  std::optional<std::string> outputDir;
  std::optional<std::string> shard;
  std::optional<std::string> shardCount;
  std::optional<std::string> shaderCache;
  bool overwrite = false;
  bool allowOutsideOutput = false;
  std::vector<std::string> sceneRoots;
  bool list = false;
  facet::batch::Measure measure = facet::batch::Measure::Nothing;
  int writers = 0;
  int framesInFlight = 3;
  float maxAnisotropy = 0.0f;
  std::string device;
  bool validation = false;
  std::string progress = "auto";
  double progressInterval = 10.0;
  bool quiet = false;
  bool verbose = false;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) badFlag(arg, "", "needs a value");
      return argv[++i];
    };
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(kExitOk);
    } else if (arg == "-o" || arg == "--output-dir") {
      o.outputDir = value();
    } else if (arg == "--overwrite") {
      o.overwrite = true;
    } else if (arg == "--allow-outside-output") {
      o.allowOutsideOutput = true;
    } else if (arg == "--allow-root") {
      o.sceneRoots.push_back(value());
      if (o.sceneRoots.back().empty()) badFlag(arg, "", "needs a folder");
    } else if (arg == "--shard") {
      o.shard = value();
    } else if (arg == "--shard-count") {
      o.shardCount = value();
    } else if (arg == "--list") {
      o.list = true;
    } else if (arg == "-j" || arg == "--writers") {
      o.writers = static_cast<int>(parseInteger(arg, value(), 1, 256));
    } else if (arg == "--anisotropy") {
      o.maxAnisotropy = static_cast<float>(parseInteger(arg, value(), 1, 16));
    } else if (arg == "--frames-in-flight") {
      o.framesInFlight = static_cast<int>(parseInteger(arg, value(), 1, facet::kMaxFramesInFlight));
    } else if (arg == "--shader-cache") {
      o.shaderCache = value();
      if (o.shaderCache->empty()) badFlag(arg, "", "needs a folder");
    } else if (arg == "-d" || arg == "--device") {
      o.device = value();
    } else if (arg == "--validation") {
      o.validation = true;
    } else if (arg == "--progress") {
      o.progress = value();
      if (o.progress != "auto" && o.progress != "bar" && o.progress != "lines" &&
          o.progress != "none")
        badFlag(arg, o.progress, "expected auto, bar, lines or none");
    } else if (arg == "--progress-interval") {
      const std::string text = value();
      o.progressInterval = parseNumber(arg, text);
      if (!(o.progressInterval > 0.0) || o.progressInterval > 86400.0)
        badFlag(arg, text, "expected seconds > 0");
    } else if (arg == "-q" || arg == "--quiet") {
      o.quiet = true;
    } else if (arg == "-v" || arg == "--verbose") {
      o.verbose = true;
    } else if (arg == "--measure") {
      const std::string what = value();
      if (what == "render")
        o.measure = facet::batch::Measure::Render;
      else if (what == "encode")
        o.measure = facet::batch::Measure::Encode;
      else
        badFlag(arg, what, "expected render or encode");
    } else if (!arg.empty() && arg[0] == '-') {
      badFlag(arg, arg, "unknown option (see --help)");
    } else if (o.jobFile) {
      badFlag("JOBS", arg, "only one job file may be given");
    } else {
      o.jobFile = arg;
    }
  }
  if (!o.jobFile) badFlag("JOBS", "", "give a job file (see --help)");
  return o;
}

// Mesa keeps compiled shaders in this folder, so a second run does not compile them again. Set
// before the Vulkan instance exists; a folder the user chose (flag or variable) wins.
std::string chooseShaderCache(const Options& o) {
  if (o.shaderCache) return *o.shaderCache;
  if (const char* set = std::getenv("MESA_SHADER_CACHE_DIR"); set && *set) return set;
  std::string base;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    base = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home)
    base = std::string(home) + "/.cache";
  if (base.empty()) return "";
  return base + "/facet/shader-cache";
}

volatile std::sig_atomic_t gSignal = 0;
std::atomic<int> gStop{0};

extern "C" void onSignal(int signal) {
  gSignal = signal;
  gStop.store(signal);
}

int run(int argc, char** argv, std::chrono::steady_clock::time_point start) {
  const Options options = parse(argc, argv);

  facet::batch::JobFileOptions fileOptions;
  if (options.outputDir) fileOptions.outputDir = *options.outputDir;
  fileOptions.allowOutsideOutput = options.allowOutsideOutput;
  fileOptions.framesInFlight = options.framesInFlight;
  for (const std::string& root : options.sceneRoots) fileOptions.sceneRoots.emplace_back(root);
  const facet::batch::JobList list = facet::batch::loadJobFile(*options.jobFile, fileOptions);
  const facet::batch::Shard shard = facet::batch::chooseShard(options.shard, options.shardCount,
                                                              facet::batch::processEnvironment());
  std::vector<const facet::batch::Job*> mine;
  for (const facet::batch::Job& job : list.jobs)
    if (shard.owns(job.index)) mine.push_back(&job);

  if (options.list) {
    for (const facet::batch::Job* job : mine)
      std::printf("%zu\t%s\n", job->index, job->output.string().c_str());
    return kExitOk;
  }
  // Outputs other than PNG need the image module: it loads while the device starts.
  for (const facet::batch::Job* job : mine)
    if (facet::writeNeedsImageModule(job->output, job->settings.format)) {
      facet::preloadImageIo();
      break;
    }

  const std::string cache = chooseShaderCache(options);
  if (!cache.empty()) {
    std::error_code error;
    std::filesystem::create_directories(cache, error);
    if (error && !options.quiet)
      std::fprintf(stderr, "facet_batch: shader cache %s unavailable (%s); shaders are compiled\n",
                   cache.c_str(), error.message().c_str());
    ::setenv("MESA_SHADER_CACHE_DIR", cache.c_str(), 1);
  }

  facet::batch::RunOptions runOptions;
  runOptions.writers = options.writers > 0
                           ? options.writers
                           : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  runOptions.framesInFlight = options.framesInFlight;
  runOptions.maxAnisotropy = options.maxAnisotropy;
  runOptions.overwrite = options.overwrite;
  runOptions.measure = options.measure;
  runOptions.validation = options.validation;
  runOptions.device = options.device;
  runOptions.verbose = options.verbose && !options.quiet;
  runOptions.progressInterval = options.progressInterval;
  runOptions.processStart = start;
  using facet::batch::ProgressStyle;
  if (options.quiet || options.progress == "none")
    runOptions.progress = ProgressStyle::None;
  else if (options.progress == "bar" || (options.progress == "auto" && ::isatty(2)))
    runOptions.progress = ProgressStyle::Bar;
  else
    runOptions.progress = ProgressStyle::Lines;

  if (runOptions.verbose)
    std::fprintf(stderr, "facet_batch: %s: %zu jobs%s; shader cache %s\n", list.source.c_str(),
                 list.jobs.size(),
                 shard.origin.empty() ? ""
                                      : (", this shard " + std::to_string(shard.index) + "/" +
                                         std::to_string(shard.count) + " (" + shard.origin +
                                         "): " + std::to_string(mine.size()))
                                            .c_str(),
                 cache.empty() ? "(Mesa's default)" : cache.c_str());

  struct sigaction action {};
  action.sa_handler = onSignal;
  action.sa_flags = SA_RESETHAND;  // a second signal stops at once
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  const facet::batch::RunResult r = facet::batch::runJobs(list, mine, runOptions, gStop);

  if (!options.quiet) {
    std::string scope = std::to_string(r.jobs) + " jobs";
    if (!shard.origin.empty())
      scope = "shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + ": " +
              std::to_string(r.jobs) + " of " + std::to_string(list.jobs.size()) + " jobs";
    const double rate = r.renderSeconds > 0 ? static_cast<double>(r.rendered) / r.renderSeconds : 0;
    std::fprintf(stderr,
                 "facet_batch: %s: %zu rendered, %zu skipped (complete), %zu failed%s in %.2f s "
                 "(%.1f images/s)",
                 scope.c_str(), r.rendered, r.skipped, r.failed,
                 r.interruptedBy ? ", stopped by a signal" : "", r.seconds, rate);
    if (r.firstImageSeconds >= 0)
      std::fprintf(stderr, "; first image after %.3f s", r.firstImageSeconds);
    std::fprintf(stderr, "\n");
    if (runOptions.verbose) std::fprintf(stderr, "facet_batch: device %s\n", r.device.c_str());
  }
  if (r.interruptedBy) return 128 + r.interruptedBy;
  return r.failed > 0 ? kExitPartialFailure : kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto done = facet::cli::handleVersion(argc, argv, "facet_batch")) return *done;
  const auto start = std::chrono::steady_clock::now();
  return facet::cli::runMain("facet_batch", [&] { return run(argc, argv, start); });
}
