// Renders a list of jobs with one renderer: the main thread records and submits frames while up
// to `framesInFlight` of them render, and a pool of writer threads encodes and writes the images
// that have come back. Jobs whose output is complete are skipped (unless `overwrite`); a job that
// fails is reported and the others go on. Device and Vulkan errors stop the run (they throw).
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "batch/job.hpp"
#include "batch/progress.hpp"

namespace facet::batch {

// facet_batch --measure: one side of the pipeline alone, for the benchmark
// (scripts/bench_batch.sh).
enum class Measure {
  Nothing,  // the real run
  Render,   // render and read back every job; nothing is encoded or written
  Encode,   // render the first job once; encode and write it once per job in a scratch folder
};

struct RunOptions {
  int writers = 2;             // encoding threads
  int framesInFlight = 3;      // RendererOptions::framesInFlight
  float maxAnisotropy = 0.0f;  // RendererOptions::maxAnisotropy
  bool overwrite = false;      // render even when the output is complete
  bool validation = false;
  std::string device;
  ProgressStyle progress = ProgressStyle::Lines;
  double progressInterval = 10.0;
  bool verbose = false;
  bool summary = true;
  Measure measure = Measure::Nothing;
  std::chrono::steady_clock::time_point processStart = std::chrono::steady_clock::now();
};

struct RunResult {
  std::size_t jobs = 0;  // in this shard
  std::size_t rendered = 0;
  std::size_t skipped = 0;
  std::size_t failed = 0;
  std::size_t replaced = 0;         // outputs that existed but were incomplete
  double seconds = 0.0;             // the whole run, from the process start
  double renderSeconds = 0.0;       // first submit to last image written
  double firstImageSeconds = -1.0;  // process start to the first image in place
  int interruptedBy = 0;            // the signal that stopped it, or 0
  std::string device;
};

// `stopSignal` is set (by a signal handler) to stop submitting; what is in flight is finished.
RunResult runJobs(const JobList& list, const std::vector<const Job*>& jobs,
                  const RunOptions& options, const std::atomic<int>& stopSignal);

}  // namespace facet::batch
