// The FOON text reader: one pass over the lines, a small state machine per unit (each
// kind of line is read in text_line_readers.cc).

#include "foon/formats/detail/text_reader.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "foon/core/demonstration.h"
#include "foon/formats/label_rule.h"
#include "foon/util/text_util.h"

namespace foon {
namespace detail {

ReadResult TextReader::read(std::string_view content, const ProgressReport& progress) {
  if (content.substr(0, 3) == "\xEF\xBB\xBF") content.remove_prefix(3);
  result_.foon.reserve_for_text(content.size());
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start < content.size()) {
    auto end = content.find('\n', start);
    if (end == std::string_view::npos) end = content.size();
    std::string_view line = content.substr(start, end - start);
    while (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF, and stray CRs
    ++line_number;
    // A line with a bad byte is still read, so that the lines after it make sense; its
    // own other faults would only repeat the news.
    if (const std::size_t special = fields_.scan(line); special != std::string_view::npos) {
      if (const auto fault = find_text_fault(line.substr(special))) {
        error(line_number, special + fault->offset + 1, fault->what);
        faulty_line_ = line_number;
      }
    }
    read_line(line, line_number);
    start = end + 1;
    if (line_number % 65536 == 0 && progress) progress(start, result_.foon.unit_count());
    if (errors_ >= max_errors) {
      error(line_number, 0, "too many errors: the rest of the file is not read");
      break;
    }
  }
  finish_unit();
  report_carried_at_end();
  result_.foon.trailing_comments = std::move(pending_comments_);
  result_.foon.leading_separator = saw_leading_separator_ || result_.foon.unit_count() == 0;
  if (saw_ids_) {
    result_.format = Format::lab;
  } else if (saw_flags_or_times_ || result_.foon.unit_count() == 0) {
    result_.format = Format::idless;
  } else {
    result_.format = Format::assignment;
  }
  if (result_.foon.unit_count() == 0 && count_errors(result_.diagnostics) == 0) {
    warn(0, 0, "the file holds no functional unit");
  }
  return std::move(result_);
}

void TextReader::error(std::size_t line, std::size_t column, std::string message) {
  if (faulty_line_ != 0 && line == faulty_line_) return;
  ++errors_;
  result_.diagnostics.push_back({file_, line, column, Severity::error, std::move(message)});
}

void TextReader::warn(std::size_t line, std::size_t column, std::string message) {
  if (faulty_line_ != 0 && line == faulty_line_) return;
  result_.diagnostics.push_back({file_, line, column, Severity::warning, std::move(message)});
}

void TextReader::read_line(std::string_view line, std::size_t number) {
  if (trim(line).empty()) return;
  if (line.front() == '#') {
    if (!started_any_unit_ && !in_unit()) {
      result_.foon.header_comments.emplace_back(line);
    } else {
      pending_comments_.emplace_back(line);
    }
    return;
  }
  if (line.substr(0, 2) == "//") {
    if (!started_any_unit_ && !in_unit()) saw_leading_separator_ = true;
    if (!trim(line.substr(2)).empty()) {
      warn(number, 3, "text after '//' is not part of any unit: '" + std::string(trim(line.substr(2))) + "'");
    }
    finish_unit();
    return;
  }
  fields_.split_line(line);
  switch (line.front()) {
    case 'O':
      read_object(fields_, number);
      return;
    case 'S':
      read_state(fields_, number);
      return;
    case 'M':
      read_motion(fields_, number);
      return;
    default:
      error(number, 1,
            "a line must start with O (object), S (state), M (motion), '//' (end of unit) or "
            "'#' (comment)");
  }
}

void TextReader::carry_nodes(std::size_t first) {
  finish_node();
  std::size_t states_before = 0;
  for (std::size_t i = 0; i < first; ++i) states_before += result_.foon.node(draft_.nodes[i]).state_count;
  carried_.nodes.assign(draft_.nodes.begin() + static_cast<std::ptrdiff_t>(first), draft_.nodes.end());
  carried_.node_lines.assign(draft_.node_lines.begin() + static_cast<std::ptrdiff_t>(first), draft_.node_lines.end());
  carried_.state_lines.assign(draft_.state_lines.begin() + static_cast<std::ptrdiff_t>(states_before),
                              draft_.state_lines.end());
}

void TextReader::report_carried_at_end() {
  if (carried_from_ == 0 || carried_.nodes.empty()) return;
  warn(carried_from_, 0,
       "functional unit has no motion line; its " + std::to_string(carried_.nodes.size()) +
           " object(s) are not read: no unit follows to take them as inputs");
  carried_.clear();
  carried_from_ = 0;
}

void TextReader::start_unit_if_needed(std::size_t number) {
  if (unit_started_) return;
  if (!started_any_unit_) {
    const std::string_view video = video_source_of(result_.foon.header_comments);
    if (!video.empty()) video_source_ = intern(video);
  }
  unit_started_ = true;
  started_any_unit_ = true;
  draft_.clear();
  if (carried_from_ != 0) {
    warn(carried_from_, 0,
         "functional unit has no motion line; its " + std::to_string(carried_.nodes.size()) +
             " object(s) are read as inputs of the next unit (line " + std::to_string(number) +
             "), as the lab's tools read them");
    carried_from_ = 0;
  }
  draft_.nodes = std::move(carried_.nodes);
  draft_.node_lines = std::move(carried_.node_lines);
  draft_.state_lines = std::move(carried_.state_lines);
  carried_.clear();
  for (const auto& comment : pending_comments_) draft_.comments.push_back(result_.foon.intern(comment));
  pending_comments_.clear();
  draft_.sources.push_back({file_label_, video_label_, number});
  has_motion_ = false;
  has_node_ = false;
}

void TextReader::finish_node() {
  if (!has_node_) return;
  has_node_ = false;
  draft_.nodes.push_back(result_.foon.intern_node(node_));
}

void TextReader::finish_unit() {
  if (!unit_started_) return;
  finish_node();
  unit_started_ = false;
  const std::size_t line = draft_.sources.front().line;
  if (!has_motion_) {
    // A motion line is missing (0083): its objects become inputs of the next unit, as
    // FGA and the lab's merge read them; said when that unit starts (or the file ends).
    carry_nodes(0);
    carried_from_ = line;
    return;
  }
  if (draft_.input_count == 0) warn(line, 0, "functional unit has no input object");
  if (draft_.nodes.size() == draft_.input_count) warn(line, 0, "functional unit has no output object");
  DemonstrationRecord seen = seen_at_times_of(draft_.motion);  // in the file's video
  seen.video = video_source_;
  draft_.demonstrations.assign(1, seen);
  result_.foon.add_unit(draft_);
}

}  // namespace detail

ReadResult read_text(std::string_view content, const std::string& file_name, ObjectModel model,
                     const ProgressReport& progress, Indexing indexing) {
  ReadResult result = detail::TextReader(file_name, model).read(content, progress);
  if (indexing == Indexing::build) result.foon.build_index();
  return result;
}

}  // namespace foon
