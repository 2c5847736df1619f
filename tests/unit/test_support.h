#pragma once
// Helpers shared by the unit tests.

#include <ostream>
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

namespace foon {

/// A source as a failing test shows it: its file and line, video id, video and times.
inline void PrintTo(const Provenance& source, std::ostream* out) {
  *out << "{" << source.file << ":" << source.line << ", " << source.video << ", '" << source.video_source << "',";
  for (const auto& field : source.time_fields) *out << " '" << field << "'";
  *out << "}";
}

}  // namespace foon
