#include "foon/present/review_yaml.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "foon/present/html.h"

namespace foon::annotate {

namespace {

/// Whether a line holds nothing of the document: blank, or a comment alone.
bool is_blank_or_comment(std::string_view line) {
  const auto first = line.find_first_not_of(" \t");
  return first == std::string_view::npos || line[first] == '#';
}

std::size_t indentation(std::string_view line) {
  return std::min(line.find_first_not_of(' '), line.size());
}

}  // namespace

std::vector<std::string_view> text_lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    std::string_view line = text.substr(0, end);
    if (line.ends_with('\r')) line.remove_suffix(1);
    lines.push_back(line);
    text.remove_prefix(std::min(end + 1, text.size()));
  }
  return lines;
}

std::vector<LineRange> unit_line_ranges(std::string_view text, const Annotation& annotation) {
  const auto lines = text_lines_of(text);
  std::vector<std::size_t> starts;  // every unit's first line, in order
  for (const auto& unit : annotation.units) starts.push_back(unit.line);
  std::sort(starts.begin(), starts.end());
  std::vector<LineRange> ranges;
  for (const auto& unit : annotation.units) {
    LineRange range{unit.line, unit.line};
    if (unit.line == 0 || unit.line > lines.size()) {
      ranges.push_back(range);
      continue;
    }
    // The unit's keys stand at its first key's column (a block map), so a line indented
    // less is no longer the unit's; nor is the next unit's first line.
    const auto next = std::upper_bound(starts.begin(), starts.end(), unit.line);
    const std::size_t stop = next == starts.end() ? lines.size() + 1 : *next;
    const std::size_t key_indentation = unit.column > 0 ? unit.column - 1 : 0;
    for (std::size_t line = unit.line + 1; line < stop; ++line) {
      const std::string_view row = lines[line - 1];
      if (is_blank_or_comment(row)) continue;
      if (indentation(row) < key_indentation) break;
      range.last = line;
    }
    ranges.push_back(range);
  }
  return ranges;
}

std::string yaml_listing(std::string_view text, const std::vector<Diagnostic>& diagnostics) {
  std::map<std::size_t, std::vector<const Diagnostic*>> on_line;
  for (const auto& d : diagnostics) on_line[d.line].push_back(&d);
  const auto lines = text_lines_of(text);
  std::ostringstream out;
  out << "<ol class=\"yaml\" id=\"yaml\">\n";
  for (std::size_t n = 1; n <= lines.size(); ++n) {
    const auto problems = on_line.find(n);
    out << "<li id=\"yaml-" << n << "\"" << (problems == on_line.end() ? "" : " class=\"has-problem\"") << "><code>"
        << html_escape(lines[n - 1]) << "</code>";
    if (problems != on_line.end()) {
      for (const Diagnostic* d : problems->second) {
        out << "<div class=\"line-problem " << severity_name(d->severity) << "\">" << severity_name(d->severity) << ": "
            << html_escape(d->message) << "</div>";
      }
    }
    out << "</li>\n";
  }
  out << "</ol>\n";
  return out.str();
}

}  // namespace foon::annotate
