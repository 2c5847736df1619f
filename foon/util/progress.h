#pragma once
/// Progress of a long run, on standard error when it is a terminal: one line, redrawn at
/// most ten times a second and cleared at the end, so that a person at a terminal sees
/// that a merge of thousands of files or the reading of a large FOON is moving, and how
/// fast. When standard error is not a terminal (a log, a pipe, make's output in CI)
/// nothing at all is written.

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

namespace foon {

/// Called with what is done so far; the readers and the merge call it now and then.
using ProgressReport = std::function<void(std::size_t done, std::size_t units)>;

class Progress {
 public:
  /// TOOL: "foon-merge"; WHAT: what is counted ("files", or "bytes" of a file being read);
  /// TOTAL: how many there are. ENABLED: whether to draw at all (see on_terminal()).
  Progress(std::string tool, std::string what, std::size_t total, bool enabled = on_terminal());
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// DONE of the total, UNITS functional units so far.
  void update(std::size_t done, std::size_t units);
  /// update() as a ProgressReport, or an empty one when nothing is drawn (so that the
  /// caller pays nothing).
  ProgressReport report();

  /// Whether standard error is a terminal.
  static bool on_terminal();
  /// The line update() draws (without the carriage return), for tests.
  std::string line(std::size_t done, std::size_t units, double seconds) const;

 private:
  std::string tool_, what_;
  std::size_t total_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace foon
