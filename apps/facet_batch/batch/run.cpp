#include "batch/run.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "batch/outputs.hpp"
#include "facet/errors.hpp"
#include "facet/renderer.hpp"

namespace facet::batch {
namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Encodes and writes images on `count` threads. push() blocks while `capacity` images wait, so
// a slow disk holds the renderer back instead of filling memory.
class WriterPool {
 public:
  struct Task {
    const Job* job;
    Image image;
    std::filesystem::path path;  // where to write; empty: the job's output
  };

  WriterPool(int count, std::size_t capacity, const JobList& list, Progress& progress,
             Clock::time_point processStart)
      : capacity_(capacity), list_(list), progress_(progress), processStart_(processStart) {
    for (int i = 0; i < count; ++i) threads_.emplace_back([this] { work(); });
  }
  ~WriterPool() { finish(); }
  WriterPool(const WriterPool&) = delete;
  WriterPool& operator=(const WriterPool&) = delete;

  void push(Task task) {
    std::unique_lock lock(mutex_);
    spaceFree_.wait(lock, [&] { return queue_.size() < capacity_; });
    queue_.push_back(std::move(task));
    taskReady_.notify_one();
  }

  // Writes everything queued, then joins the threads.
  void finish() {
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
    }
    taskReady_.notify_all();
    for (std::thread& t : threads_)
      if (t.joinable()) t.join();
  }

  double firstImageSeconds() const {
    std::lock_guard lock(mutex_);
    return firstImage_;
  }

 private:
  void work() {
    for (;;) {
      std::optional<Task> task;
      {
        std::unique_lock lock(mutex_);
        taskReady_.wait(lock, [&] { return closing_ || !queue_.empty(); });
        if (queue_.empty()) return;
        task = std::move(queue_.front());
        queue_.pop_front();
        spaceFree_.notify_one();
      }
      write(*task);
    }
  }

  void write(const Task& task) {
    const Job& job = *task.job;
    try {
      writeImage(task.path.empty() ? job.output : task.path, task.image, job.encoding);
    } catch (const std::exception& e) {
      // writeImage names the path; the job file and the job come first.
      progress_.failed(list_.source + ": " + job.label + ": output = " + job.output.string() +
                       ": " + whyOf(e));
      return;
    }
    {
      std::lock_guard lock(mutex_);
      if (firstImage_ < 0) firstImage_ = secondsBetween(processStart_, Clock::now());
    }
    progress_.rendered();
  }

  static std::string whyOf(const std::exception& e) {
    if (const auto* input = dynamic_cast<const InputError*>(&e))
      return printable(input->why(), kPrintedReasonLimit);
    return e.what();
  }

  std::size_t capacity_;
  const JobList& list_;
  Progress& progress_;
  Clock::time_point processStart_;
  mutable std::mutex mutex_;
  std::condition_variable taskReady_;
  std::condition_variable spaceFree_;
  std::deque<Task> queue_;
  bool closing_ = false;
  double firstImage_ = -1.0;
  std::vector<std::thread> threads_;
};

// Two runs of the same jobs at once on one machine (the same command started twice, or a
// scheduler retrying a task that is still running) would render every job twice, and each would
// remove the other's temporaries as stale. The second run therefore waits for the first here,
// then finds its outputs complete and skips them. The lock is a file in the temporary folder
// named by a hash of the jobs' output paths (not in the output folder, where nothing is written
// before the device has accepted the jobs); flock is released when the process ends, also when
// it is killed. Runs of different shards lock different sets and never wait for each other.
class RunLock {
 public:
  explicit RunLock(const std::vector<const Job*>& jobs) {
    std::vector<std::string> outputs;
    for (const Job* job : jobs) outputs.push_back(job->output.string());
    std::sort(outputs.begin(), outputs.end());
    std::uint64_t hash = 1469598103934665603ull;
    for (const std::string& output : outputs) {
      for (unsigned char c : output) hash = (hash ^ c) * 1099511628211ull;
      hash = (hash ^ 0xffu) * 1099511628211ull;
    }
    char name[64];
    std::snprintf(name, sizeof name, "facet_batch-%016llx.lock",
                  static_cast<unsigned long long>(hash));
    path_ = std::filesystem::temp_directory_path() / name;
    bool told = false;
    for (;;) {
      fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
      if (fd_ < 0) return;  // no lock to be had (a read-only /tmp): run unguarded, as before
      if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        if (!told) {
          std::fprintf(stderr,
                       "facet_batch: another run of the same jobs is in progress; waiting for it "
                       "(%s)\n",
                       path_.c_str());
          told = true;
        }
        while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
        }
      }
      // The holder before us may have removed the file after we opened it: lock the file that
      // is at the path now.
      struct stat opened {};
      struct stat current {};
      if (::fstat(fd_, &opened) == 0 && ::stat(path_.c_str(), &current) == 0 &&
          opened.st_ino == current.st_ino && opened.st_dev == current.st_dev)
        return;
      ::close(fd_);
    }
  }
  ~RunLock() {
    if (fd_ < 0) return;
    ::unlink(path_.c_str());  // while still held: a waiting run then opens a new file
    ::close(fd_);
  }
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

// Which outputs are complete already, checked on `threads` threads (decoding is the cost).
std::vector<OutputCheck> checkOutputs(const std::vector<const Job*>& jobs, int threads) {
  std::vector<OutputCheck> checks(jobs.size());
  std::vector<std::size_t> existing;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    std::error_code error;
    if (std::filesystem::exists(std::filesystem::symlink_status(jobs[i]->output, error)))
      existing.push_back(i);
  }
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < existing.size();)
      checks[existing[k]] = checkOutput(*jobs[existing[k]]);
  };
  std::vector<std::thread> pool;
  const std::size_t count =
      std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), existing.size());
  for (std::size_t i = 1; i < count; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return checks;
}

}  // namespace

RunResult runJobs(const JobList& list, const std::vector<const Job*>& jobs,
                  const RunOptions& options, const std::atomic<int>& stopSignal) {
  RunResult result;
  result.jobs = jobs.size();

  // The outputs are checked (read only) while the device starts; nothing is written before the
  // device has accepted every job's size.
  std::vector<OutputCheck> checks(jobs.size());
  const bool measuring = options.measure != Measure::Nothing;
  std::optional<RunLock> lock;
  if (!measuring) lock.emplace(jobs);
  std::thread scan;
  if (!options.overwrite && !measuring)
    scan = std::thread([&] { checks = checkOutputs(jobs, std::max(options.writers, 1)); });
  struct JoinOnExit {
    std::thread& t;
    ~JoinOnExit() {
      if (t.joinable()) t.join();
    }
  } joinScan{scan};

  RendererOptions rendererOptions;
  rendererOptions.device = options.device;
  rendererOptions.validation = options.validation;
  rendererOptions.framesInFlight = options.framesInFlight;
  rendererOptions.maxAnisotropy = options.maxAnisotropy;
  // Counted here, not only by the renderer, so that what the layer reports while the device and
  // the instance are destroyed at the end of the run fails the run too (below).
  auto validationMessages = std::make_shared<std::atomic<std::uint64_t>>(0);
  rendererOptions.onValidationMessage = [validationMessages](const std::string& message) {
    validationMessages->fetch_add(1);
    std::fprintf(stderr, "facet_batch: validation: %s\n", message.c_str());
  };
  auto ownedRenderer = std::make_unique<Renderer>(rendererOptions);
  Renderer& renderer = *ownedRenderer;
  result.device = renderer.deviceName();

  const int limit = renderer.maxImageDimension();
  for (const Job* job : jobs) {
    const RenderSettings& s = job->settings;
    if (s.width > limit || s.height > limit)
      throw InputError(list.source, job->label + ": size",
                       std::to_string(s.width) + "x" + std::to_string(s.height),
                       "larger than this device allows (" + std::to_string(limit) +
                           " pixels a side on " + result.device + ")");
  }
  if (scan.joinable()) scan.join();
  if (!measuring) {
    prepareOutputFolders(list.source, jobs);
    removeStaleTemporaries(jobs);
  }
  // --measure encode writes here, and removes it at the end.
  std::filesystem::path scratch;
  if (options.measure == Measure::Encode) {
    scratch =
        std::filesystem::temp_directory_path() / ("facet-measure-" + std::to_string(::getpid()));
    std::filesystem::create_directories(scratch);
  }
  struct RemoveOnExit {
    const std::filesystem::path& path;
    ~RemoveOnExit() {
      std::error_code ignored;
      if (!path.empty()) std::filesystem::remove_all(path, ignored);
    }
  } removeScratch{scratch};

  Progress progress(jobs.size(), options.progress, options.progressInterval, stderr);
  std::vector<const Job*> todo;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (checks[i].state == OutputState::Complete) {
      ++result.skipped;
      continue;
    }
    if (checks[i].state == OutputState::Incomplete) {
      ++result.replaced;
      if (options.verbose)
        progress.note(jobs[i]->label + ": " + jobs[i]->output.string() + " is incomplete (" +
                      checks[i].why + "); rendering it again");
    }
    todo.push_back(jobs[i]);
  }
  progress.skipped(result.skipped);

  {
    WriterPool writers(std::max(options.writers, 1),
                       2 * static_cast<std::size_t>(std::max(options.writers, 1)), list, progress,
                       options.processStart);
    struct InFlight {
      FrameId frame;
      const Job* job;
    };
    std::deque<InFlight> inFlight;
    auto collectOldest = [&] {
      const InFlight oldest = inFlight.front();
      inFlight.pop_front();
      Image image = renderer.collect(oldest.frame);
      if (renderer.validationMessageCount() > 0)
        throw VulkanError(std::to_string(renderer.validationMessageCount()) +
                          " validation message(s) while rendering " + oldest.job->label +
                          "; its image is not written");
      if (options.measure == Measure::Render)
        progress.rendered();
      else
        writers.push({oldest.job, std::move(image), {}});
    };
    if (options.measure == Measure::Encode && !todo.empty()) {
      const Image image = renderer.render(composeScene(*todo.front()), todo.front()->settings);
      std::size_t n = 0;
      for (const Job* job : todo) {
        if (stopSignal.load() != 0) break;
        progress.started();
        writers.push(
            {job, image, scratch / (std::to_string(n++) + job->output.extension().string())});
      }
      todo.clear();
    }
    try {
      for (const Job* job : todo) {
        if (stopSignal.load() != 0) break;
        if (!renderer.hasFreeFrame()) collectOldest();
        const Scene scene = composeScene(*job);
        progress.started();
        try {
          inFlight.push_back({renderer.submit(scene, job->settings), job});
        } catch (const InputError& e) {
          progress.failed(list.source + ": " + job->label + ": " + e.what());
        }
      }
      while (!inFlight.empty()) collectOldest();
    } catch (...) {
      // Finish the images that are rendered before reporting the device failure.
      try {
        renderer.waitIdle();
      } catch (...) {
        // the device is gone; the first error is the one to report
      }
      writers.finish();
      progress.stop();
      throw;
    }
    writers.finish();
    result.firstImageSeconds = writers.firstImageSeconds();
  }
  progress.stop();
  ownedRenderer.reset();  // teardown: the device and the instance report here too
  if (validationMessages->load() > 0)
    throw VulkanError(std::to_string(validationMessages->load()) +
                      " validation message(s) during the run or its teardown");
  result.interruptedBy = stopSignal.load();
  result.rendered = progress.renderedCount();
  result.failed = progress.failedCount();
  result.renderSeconds = progress.renderSeconds();
  result.seconds = secondsBetween(options.processStart, Clock::now());
  return result;
}

}  // namespace facet::batch
