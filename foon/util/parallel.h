#pragma once
/// Work items done on several threads, each item once, with results the caller keeps by
/// index: what is done does not depend on how many threads do it.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace foon {

/// Calls body(i) for every i in [0, count), on up to `threads` threads (the caller's
/// among them; 1 or fewer: all on the caller's, in order; fewer when the system gives no
/// more). Each item is taken by the next
/// free thread. When items throw, the one of the lowest index is rethrown, once all are
/// done, so that a failure too is the same for any number of threads.
template <class Body>
void parallel_for(std::size_t count, std::size_t threads, Body body) {
  threads = std::min(threads, count);
  if (threads <= 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> failures(count);
  const auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        body(i);
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  helpers.reserve(threads - 1);
  try {
    for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(work);
  } catch (const std::system_error&) {
    // No more threads to be had: those that started, and the caller's, do every item.
  }
  work();
  for (auto& helper : helpers) helper.join();
  for (const auto& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
}

}  // namespace foon
