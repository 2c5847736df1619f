#pragma once
/// Reading the merge's inputs on threads of their own, a few files ahead of the merge.

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <map>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "foon/formats/formats.h"

namespace foon::merge {

/// The merge's inputs, read by `readers` threads (none: each is read when it is asked
/// for), each file into a FOON of its own with its own label and node tables, and handed
/// over in the order given. What a file gives is the same however it is read, so the
/// merge is the same for any number of readers.
class ReadAhead {
 public:
  ReadAhead(const std::vector<std::string>& files, ObjectModel model, std::size_t readers)
      : files_(files), model_(model) {
    // More readers than files, or than the window holds, would only wait.
    readers = std::min({readers, files.size(), ahead});
    try {
      for (std::size_t i = 0; i < readers; ++i) threads_.emplace_back([this] { run(); });
    } catch (const std::system_error&) {
      // No more threads to be had (a process limit, memory): the readers that started
      // read for the merge, and without any it reads the files itself.
    }
  }
  ~ReadAhead() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    room_.notify_all();
    for (auto& thread : threads_) thread.join();
  }
  ReadAhead(const ReadAhead&) = delete;
  ReadAhead& operator=(const ReadAhead&) = delete;

  /// The next file's result, in the order given; rethrows what reading it threw.
  ReadResult next() {
    if (threads_.empty()) return read(files_[given_++]);
    std::unique_lock lock(mutex_);
    const std::size_t wanted = given_;
    waiting_for_ = wanted;
    ready_.wait(lock, [&] { return done_.count(wanted) > 0; });
    waiting_for_ = none;
    Done done = std::move(done_.at(wanted));
    done_.erase(wanted);
    ++given_;
    // Readers that found the window full wait until it is half empty, so that they are
    // woken once for many files, not once a file.
    const bool wake = readers_waiting_ > 0 && claimed_ <= given_ + ahead / 2;
    lock.unlock();
    if (wake) room_.notify_all();
    if (done.failure) std::rethrow_exception(done.failure);
    return std::move(done.result);
  }

 private:
  /// How many files may be read ahead of the merge (and at most as many readers): enough
  /// to keep the readers busy; at most this many input FOONs, plus those being read, are
  /// held at once, which for the videos' subgraphs is little memory (a pack or a large
  /// FOON among the inputs is held whole, as the merge would hold it anyway).
  static constexpr std::size_t ahead = 64;
  static constexpr std::size_t none = static_cast<std::size_t>(-1);

  struct Done {
    ReadResult result;
    std::exception_ptr failure;
  };

  ReadResult read(const std::string& file) const {
    // The merge copies the units of its inputs: their own indexes would go unused.
    return read_file(file, model_, {}, Indexing::skip);
  }

  void run() {
    for (;;) {
      std::size_t index = 0;
      {
        std::unique_lock lock(mutex_);
        if (claimed_ >= given_ + ahead) {
          ++readers_waiting_;
          room_.wait(lock, [&] { return stopping_ || claimed_ <= given_ + ahead / 2; });
          --readers_waiting_;
        }
        if (stopping_ || claimed_ >= files_.size()) return;
        index = claimed_++;
      }
      Done done;
      try {
        done.result = read(files_[index]);
      } catch (...) {
        done.failure = std::current_exception();
      }
      std::unique_lock lock(mutex_);
      done_.emplace(index, std::move(done));
      const bool wanted = waiting_for_ == index;
      lock.unlock();
      if (wanted) ready_.notify_one();
    }
  }

  const std::vector<std::string>& files_;
  ObjectModel model_;
  std::mutex mutex_;
  std::condition_variable ready_;  ///< the file the merge waits for is read
  std::condition_variable room_;   ///< the merge took a file: a reader may claim another
  std::map<std::size_t, Done> done_;
  std::size_t claimed_ = 0;  ///< files given to a reader
  std::size_t given_ = 0;    ///< files handed to the merge
  std::size_t waiting_for_ = none;
  std::size_t readers_waiting_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace foon::merge
