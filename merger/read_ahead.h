#pragma once
/// Reading the merge's inputs on a thread of their own, a few files ahead of the merge.

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "foon/formats/formats.h"

namespace foon::merge {

/// Files read on a thread of their own, in order, a few ahead of the merge: on two cores
/// reading and merging overlap. What a file gives is the same however it is read.
class ReadAhead {
 public:
  ReadAhead(const std::vector<std::string>& files, ObjectModel model) : files_(files), model_(model) {
    thread_ = std::thread([this] { run(); });
  }
  ~ReadAhead() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  ReadAhead(const ReadAhead&) = delete;
  ReadAhead& operator=(const ReadAhead&) = delete;

  /// The next file's result, in the order given; rethrows what reading it threw.
  ReadResult next() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !ready_.empty() || failure_; });
    if (ready_.empty()) std::rethrow_exception(failure_);
    ReadResult result = std::move(ready_.front());
    ready_.pop_front();
    changed_.notify_all();
    return result;
  }

 private:
  static constexpr std::size_t ahead = 64;

  void run() {
    try {
      for (const auto& file : files_) {
        // The merge copies the units of its inputs: their own indexes would go unused.
        ReadResult read = read_file(file, model_, {}, Indexing::skip);
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return ready_.size() < ahead || stopping_; });
        if (stopping_) return;
        ready_.push_back(std::move(read));
        changed_.notify_all();
      }
    } catch (...) {
      std::lock_guard lock(mutex_);
      failure_ = std::current_exception();
      changed_.notify_all();
    }
  }

  const std::vector<std::string>& files_;
  ObjectModel model_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<ReadResult> ready_;
  std::exception_ptr failure_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace foon::merge
