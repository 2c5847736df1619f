#pragma once
/// A search's time limit (--time-limit), checked every so often.

#include <chrono>
#include <cstddef>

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

 private:
  bool unlimited_;
  std::chrono::steady_clock::time_point end_;
  std::size_t calls_ = 0;
  bool passed_ = false;
};

}  // namespace foon::search
