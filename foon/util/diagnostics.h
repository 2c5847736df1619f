#pragma once
/// Diagnostics: the one shape every tool reports problems in, and the exit-code convention.

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace foon {

enum class Severity { note, warning, error };

/// A problem found in an input, located 1-based; line 0 means "the whole file",
/// column 0 means "the whole line".
struct Diagnostic {
  std::string file;
  std::size_t line = 0;
  std::size_t column = 0;
  Severity severity = Severity::error;
  std::string message;

  friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

/// Where a library call says its diagnostics as it finds them (a tool prints each at once).
using DiagnosticSink = std::function<void(const Diagnostic&)>;

/// "tool: error: file:line:col: message" (the location shrinks to what is known).
std::string format_diagnostic(const std::string& tool, const Diagnostic& diagnostic);
/// "file:line:col: message": the diagnostic without the tool and the severity.
std::string located_message(const Diagnostic& diagnostic);
/// "note", "warning", "error".
const char* severity_name(Severity severity);

std::size_t count_errors(const std::vector<Diagnostic>& diagnostics);
std::size_t count_warnings(const std::vector<Diagnostic>& diagnostics);

/// Collects a reader's diagnostics with at most `limit` errors: the next error becomes
/// "too many errors: the rest are not reported" and later ones are dropped, so that a
/// file that is all wrong (a list of numbers, say) does not give an error a value.
class LimitedDiagnostics {
 public:
  explicit LimitedDiagnostics(std::vector<Diagnostic>& into, std::size_t limit = 20) : into_(into), limit_(limit) {}
  void add(Diagnostic diagnostic) {
    if (diagnostic.severity == Severity::error && ++errors_ > limit_) {
      if (errors_ > limit_ + 1) return;
      diagnostic.message = "too many errors: the rest are not reported";
    }
    into_.push_back(std::move(diagnostic));
  }

 private:
  std::vector<Diagnostic>& into_;
  std::size_t limit_;
  std::size_t errors_ = 0;
};

/// Exit codes shared by every tool.
namespace exit_code {
inline constexpr int success = 0;
inline constexpr int no_result = 1;     ///< retriever: no task tree (not a failure of the tool)
inline constexpr int usage = 2;         ///< bad command line
inline constexpr int bad_input = 3;     ///< an input file is malformed; nothing was written
inline constexpr int write_failed = 4;  ///< the output could not be written; the old one is intact
inline constexpr int internal = 70;     ///< a bug of the tool's own (EX_SOFTWARE), not of its input
}  // namespace exit_code

/// Thrown by library code for a problem that stops the whole operation; each main()
/// catches it once and prints it as a diagnostic.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostic diagnostic)
      : std::runtime_error(diagnostic.message), diagnostic_(std::move(diagnostic)) {}
  const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

/// Thrown by library code for a request it refuses: a number past its limit, options that
/// do not go together. The caller's mistake, not an input's: a tool reports it as a usage
/// error (exit 2), Python as a ValueError (pybind11's for std::invalid_argument).
class RequestError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Thrown when an output cannot be written (disk full, no permission).
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace foon
