#pragma once
/// What the three tools' main() functions share: the usage error, and the one place where
/// errors become a diagnostic and an exit code.

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "foon/util/diagnostics.h"

namespace foon {

/// A bad command line: the message, then "Try 'TOOL --help'.", exit code 2.
struct UsageError {
  std::string message;
};

/// Runs a tool's body and turns what it throws into one diagnostic and an exit code:
/// UsageError and RequestError 2, WriteError 4, InputError 3 (and running out of memory, or past one of a
/// FOON's size limits), anything else 70 as an internal error: a bug, not bad input.
/// Standard output is flushed at the end: a closed or broken one is exit 4 too, and a
/// standard descriptor closed by the caller stays unusable (no file the tool opens takes
/// its number).
int run_tool(const std::string& tool, const std::function<int()>& body);

/// A tool's whole main(): parse the command line (nullopt when --help or --version was
/// answered), run, and let run_tool turn what is thrown into a diagnostic and an exit code.
template <class Arguments>
int tool_main(const std::string& tool, int argc, char** argv, std::optional<Arguments> (*parse)(int, char**),
              int (*run)(const Arguments&)) {
  return run_tool(tool, [&] {
    const auto arguments = parse(argc, argv);
    return arguments ? run(*arguments) : exit_code::success;
  });
}

}  // namespace foon
