// What a batch run tells its user on stderr while it works: a bar on a terminal (done / total,
// images per second, time left), a plain line every few seconds otherwise, failures as they
// happen, and the summary at the end. Thread-safe: the writer threads report into it.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

namespace facet::batch {

enum class ProgressStyle { Bar, Lines, None };

class Progress {
 public:
  using Clock = std::chrono::steady_clock;

  Progress(std::size_t total, ProgressStyle style, double lineIntervalSeconds, std::FILE* out);

  void skipped(std::size_t count);
  void started();  // the first frame is submitted: images per second count from here
  void rendered();
  void failed(const std::string& message);  // printed at once, whatever the style
  // Any other message, printed above the bar.
  void note(const std::string& message);
  // Clears the bar; no more drawing.
  void stop();

  std::size_t total() const { return total_; }
  std::size_t renderedCount() const;
  std::size_t skippedCount() const;
  std::size_t failedCount() const;
  double secondsSinceStart() const;
  // Seconds from the first submit to the last image written (0 before any).
  double renderSeconds() const;
  // Failure messages, in the order they happened.
  std::vector<std::string> failures() const;

 private:
  void maybeDraw(bool force);  // with mutex_ held
  void draw();
  void clearBar();

  std::size_t total_;
  ProgressStyle style_;
  double interval_;
  std::FILE* out_;
  mutable std::mutex mutex_;
  std::size_t rendered_ = 0;
  std::size_t skipped_ = 0;
  std::size_t failed_ = 0;
  std::vector<std::string> failures_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point renderStart_{};
  Clock::time_point lastImage_{};
  Clock::time_point lastDraw_{};
  bool barShown_ = false;
  bool stopped_ = false;
};

std::string formatDuration(double seconds);

}  // namespace facet::batch
