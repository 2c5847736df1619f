#pragma once
/// The records of a CSV text (RFC 4180): fields separated by commas, a field quoted with
/// '"' to hold commas, quotes (doubled) and line breaks. Each field knows the line and
/// column it starts at, so that a reader can point at it.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/util/diagnostics.h"

namespace foon::annotate {

struct CsvField {
  std::string text;  ///< unquoted: "" inside quotes is one '"'
  std::size_t line = 0, column = 0;
};

using CsvRecord = std::vector<CsvField>;

/// Reads one record at a time; the first problem ends the reading (a CSV whose quotes are
/// off cannot be read on reliably: every later field would shift).
class CsvReader {
 public:
  /// The longest field read (a narration of EPIC-KITCHENS is a few words; a 10 MB field
  /// is no segment's text).
  static constexpr std::size_t most_field_bytes = std::size_t{1} << 16;

  CsvReader(std::string_view text, std::string file);
  /// The next record, or nullopt at the end or at a problem (then problem() says it). Blank
  /// lines are skipped.
  std::optional<CsvRecord> next();
  const std::optional<Diagnostic>& problem() const { return problem_; }

 private:
  bool fail(std::size_t line, std::size_t column, std::string message);
  std::string_view text_;
  std::string file_;
  std::size_t at_ = 0;
  std::size_t line_ = 1, line_start_ = 0;
  std::optional<Diagnostic> problem_;
};

}  // namespace foon::annotate
