#pragma once
// Helpers shared by the unit tests.

#include <string>
#include <vector>

#include "foon/formats/formats.h"

namespace foon::testing {

/// The diagnostics as a tool named "test" prints them.
inline std::vector<std::string> messages(const std::vector<Diagnostic>& diagnostics) {
  std::vector<std::string> lines;
  for (const auto& d : diagnostics) lines.push_back(format_diagnostic("test", d));
  return lines;
}

inline std::vector<std::string> messages(const ReadResult& result) {
  return messages(result.diagnostics);
}

}  // namespace foon::testing
