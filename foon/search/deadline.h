#pragma once
/// A search's time limit (--time-limit), checked every so often; and the one limit that a
/// goal's searches share (TimeBudget).

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>

namespace foon::search {

class Deadline {
 public:
  /// seconds <= 0: no limit.
  explicit Deadline(double seconds)
      : unlimited_(seconds <= 0),
        end_(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                    std::chrono::duration<double>(unlimited_ ? 0 : seconds))) {}
  /// Looks at the clock once every 1024 calls: cheap enough for an inner loop.
  bool passed() {
    if (unlimited_ || ++calls_ % 1024 != 0) return passed_;
    passed_ = std::chrono::steady_clock::now() > end_;
    return passed_;
  }
  /// The seconds left, for a solver that keeps its own clock: nullopt when there is no
  /// limit, 0 once it has passed.
  std::optional<double> seconds_left() const {
    if (unlimited_) return std::nullopt;
    const double left = std::chrono::duration<double>(end_ - std::chrono::steady_clock::now()).count();
    return left > 0 ? left : 0.0;
  }

 private:
  bool unlimited_;
  std::chrono::steady_clock::time_point end_;
  std::size_t calls_ = 0;
  bool passed_ = false;
};

/// One time limit for every search a goal starts (the tree, each number of steps handed
/// over, each choice of substitutes): each search gets the time that is left, and none
/// starts once it is spent. The clock is a parameter so that a test can move it.
class TimeBudget {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;

  /// seconds <= 0: no limit.
  explicit TimeBudget(double seconds, Clock now = std::chrono::steady_clock::now)
      : seconds_(seconds), now_(std::move(now)), start_(now_()) {}

  /// The time limit for a search started now (0: none, as in Options), or nullopt when the
  /// time is spent.
  std::optional<double> for_next_search() const {
    if (seconds_ <= 0) return 0.0;
    const double left = seconds_ - std::chrono::duration<double>(now_() - start_).count();
    if (left <= 0) return std::nullopt;
    return left;
  }

 private:
  double seconds_;
  Clock now_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace foon::search
