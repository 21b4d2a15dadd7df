// The figures in the title bar: the median time between presented frames over the last second,
// and how many frames that second presented.
#pragma once

#include <algorithm>
#include <chrono>
#include <deque>
#include <vector>

namespace facet::view {

class FrameClock {
 public:
  using Clock = std::chrono::steady_clock;

  void presented(Clock::time_point now) {
    times_.push_back(now);
    while (times_.size() > 1 && now - times_.front() > std::chrono::seconds(1)) times_.pop_front();
  }

  // Median of the intervals between the frames of the last second; 0 before two frames.
  double medianMs() const {
    if (times_.size() < 2) return 0.0;
    std::vector<double> intervals;
    for (std::size_t i = 1; i < times_.size(); ++i)
      intervals.push_back(
          std::chrono::duration<double, std::milli>(times_[i] - times_[i - 1]).count());
    const std::size_t middle = intervals.size() / 2;
    std::nth_element(intervals.begin(), intervals.begin() + static_cast<long>(middle),
                     intervals.end());
    double median = intervals[middle];
    if (intervals.size() % 2 == 0) {
      const double below =
          *std::max_element(intervals.begin(), intervals.begin() + static_cast<long>(middle));
      median = 0.5 * (median + below);
    }
    return median;
  }

  // Frames presented in the last second (the frames after the first of the window).
  double framesPerSecond() const {
    if (times_.size() < 2) return 0.0;
    const double span = std::chrono::duration<double>(times_.back() - times_.front()).count();
    return span > 0.0 ? static_cast<double>(times_.size() - 1) / span : 0.0;
  }

 private:
  std::deque<Clock::time_point> times_;
};

}  // namespace facet::view
