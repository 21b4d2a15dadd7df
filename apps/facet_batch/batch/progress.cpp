#include "batch/progress.hpp"

#include <cmath>

namespace facet::batch {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds < 60) {
    char text[16];
    std::snprintf(text, sizeof text, "%.1fs", seconds);
    return text;
  }
  const long long s = std::llround(seconds);
  char text[32];
  if (s < 3600)
    std::snprintf(text, sizeof text, "%lldm%02llds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%lldh%02lldm", s / 3600, (s / 60) % 60);
  return text;
}

Progress::Progress(std::size_t total, ProgressStyle style, double lineIntervalSeconds,
                   std::FILE* out)
    : total_(total), style_(style), interval_(lineIntervalSeconds), out_(out) {}

void Progress::skipped(std::size_t count) {
  std::lock_guard lock(mutex_);
  skipped_ += count;
}

void Progress::started() {
  std::lock_guard lock(mutex_);
  if (renderStart_ == Clock::time_point{}) renderStart_ = Clock::now();
}

void Progress::rendered() {
  std::lock_guard lock(mutex_);
  ++rendered_;
  lastImage_ = Clock::now();
  maybeDraw(rendered_ + skipped_ + failed_ == total_);
}

void Progress::failed(const std::string& message) {
  std::lock_guard lock(mutex_);
  ++failed_;
  failures_.push_back(message);
  clearBar();
  std::fprintf(out_, "facet_batch: failed: %s\n", message.c_str());
  maybeDraw(true);
}

void Progress::note(const std::string& message) {
  std::lock_guard lock(mutex_);
  clearBar();
  std::fprintf(out_, "facet_batch: %s\n", message.c_str());
  maybeDraw(true);
}

void Progress::stop() {
  std::lock_guard lock(mutex_);
  clearBar();
  stopped_ = true;
}

std::size_t Progress::renderedCount() const {
  std::lock_guard lock(mutex_);
  return rendered_;
}
std::size_t Progress::skippedCount() const {
  std::lock_guard lock(mutex_);
  return skipped_;
}
std::size_t Progress::failedCount() const {
  std::lock_guard lock(mutex_);
  return failed_;
}
std::vector<std::string> Progress::failures() const {
  std::lock_guard lock(mutex_);
  return failures_;
}

double Progress::secondsSinceStart() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

double Progress::renderSeconds() const {
  std::lock_guard lock(mutex_);
  if (renderStart_ == Clock::time_point{} || lastImage_ == Clock::time_point{}) return 0.0;
  return std::chrono::duration<double>(lastImage_ - renderStart_).count();
}

void Progress::maybeDraw(bool force) {
  if (stopped_ || style_ == ProgressStyle::None) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - lastDraw_).count();
  const double every = style_ == ProgressStyle::Bar ? 0.1 : interval_;
  if (!force && since < every) return;
  if (style_ == ProgressStyle::Lines && force && since < every &&
      rendered_ + skipped_ + failed_ != total_)
    return;  // lines are periodic; failures are printed on their own
  lastDraw_ = now;
  draw();
}

void Progress::draw() {
  const std::size_t done = rendered_ + skipped_ + failed_;
  const double elapsed = renderStart_ == Clock::time_point{}
                             ? 0.0
                             : std::chrono::duration<double>(Clock::now() - renderStart_).count();
  const double rate = elapsed > 0 ? static_cast<double>(rendered_) / elapsed : 0.0;
  const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : -1.0;
  char stats[160];
  std::snprintf(stats, sizeof stats, "%zu/%zu  %.1f images/s  %s left%s", done, total_, rate,
                left < 0 ? "?" : formatDuration(left).c_str(),
                failed_ ? ("  " + std::to_string(failed_) + " failed").c_str() : "");
  if (style_ == ProgressStyle::Bar) {
    constexpr int kWidth = 30;
    const int filled =
        total_ ? static_cast<int>(static_cast<double>(kWidth) * static_cast<double>(done) /
                                  static_cast<double>(total_))
               : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    std::fprintf(out_, "\r\x1b[K[%s] %s", bar.c_str(), stats);
    barShown_ = true;
  } else {
    std::fprintf(out_, "facet_batch: %s\n", stats);
  }
  std::fflush(out_);
}

void Progress::clearBar() {
  if (barShown_) {
    std::fputs("\r\x1b[K", out_);
    barShown_ = false;
  }
}

}  // namespace facet::batch
