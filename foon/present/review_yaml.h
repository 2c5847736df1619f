#pragma once
/// The annotation's YAML as a review page shows it beside the video: its lines, numbered
/// and escaped, each with the problems found on it, and the lines each unit was written on,
/// which the page highlights while the video plays that unit.

#include <string>
#include <string_view>
#include <vector>

#include "foon/annotation/annotation.h"
#include "foon/util/diagnostics.h"

namespace foon::annotate {

/// Lines numbered from 1, both ends included.
struct LineRange {
  std::size_t first = 0, last = 0;
  friend bool operator==(const LineRange&, const LineRange&) = default;
};

/// The lines of the text, without their line ends ("\n" or "\r\n"); a last line end ends
/// the last line, it does not start an empty one.
std::vector<std::string_view> text_lines_of(std::string_view text);

/// Each unit's lines: from the line its first key is on, through the lines indented at
/// least as deep as that key, up to the next unit; blank lines and comments at its end
/// belong to no unit.
std::vector<LineRange> unit_line_ranges(std::string_view text, const Annotation& annotation);

/// The text as an ordered list, one item a line ("yaml-N"), each escaped, and after each
/// line the problems found on it, marked by severity.
std::string yaml_listing(std::string_view text, const std::vector<Diagnostic>& diagnostics);

}  // namespace foon::annotate
