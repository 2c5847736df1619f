// The FOON text reader: one pass over the lines, a small state machine per unit.

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "foon/core/demonstration.h"
#include "foon/formats/detail/text_fields.h"
#include "foon/formats/formats.h"
#include "foon/formats/label_rule.h"
#include "foon/util/text_util.h"

namespace foon {

namespace {

using detail::Fields;

/// A file that is not FOON at all (a binary, another format) would otherwise give an
/// error a line: past this many, the reader stops.
constexpr std::size_t max_errors = 20;

class TextReader {
 public:
  TextReader(const std::string& file_name, ObjectModel model)
      : file_(file_name), video_(video_id_of(file_name)), result_{Foon(model), Format::idless, {}} {
    result_.foon.keep_lines(true);
    file_label_ = result_.foon.intern(file_);
    video_label_ = result_.foon.intern(video_);
  }

  ReadResult read(std::string_view content, const ProgressReport& progress) {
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

 private:
  void error(std::size_t line, std::size_t column, std::string message) {
    if (faulty_line_ != 0 && line == faulty_line_) return;
    ++errors_;
    result_.diagnostics.push_back({file_, line, column, Severity::error, std::move(message)});
  }
  void warn(std::size_t line, std::size_t column, std::string message) {
    if (faulty_line_ != 0 && line == faulty_line_) return;
    result_.diagnostics.push_back({file_, line, column, Severity::warning, std::move(message)});
  }

  void read_line(std::string_view line, std::size_t number) {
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

  bool in_unit() const { return unit_started_; }

  /// Keeps the draft's nodes from `first` on (with their lines) for the next unit's inputs.
  void carry_nodes(std::size_t first) {
    finish_node();
    std::size_t states_before = 0;
    for (std::size_t i = 0; i < first; ++i) states_before += result_.foon.node(draft_.nodes[i]).state_count;
    carried_.nodes.assign(draft_.nodes.begin() + static_cast<std::ptrdiff_t>(first), draft_.nodes.end());
    carried_.node_lines.assign(draft_.node_lines.begin() + static_cast<std::ptrdiff_t>(first), draft_.node_lines.end());
    carried_.state_lines.assign(draft_.state_lines.begin() + static_cast<std::ptrdiff_t>(states_before),
                                draft_.state_lines.end());
  }

  /// Objects of a block without a motion line that no unit took: said at the end.
  void report_carried_at_end() {
    if (carried_from_ == 0 || carried_.nodes.empty()) return;
    warn(carried_from_, 0,
         "functional unit has no motion line; its " + std::to_string(carried_.nodes.size()) +
             " object(s) are not read: no unit follows to take them as inputs");
    carried_.clear();
    carried_from_ = 0;
  }

  void start_unit_if_needed(std::size_t number) {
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

  /// The object being read is complete: it is stored, and the unit refers to it.
  void finish_node() {
    if (!has_node_) return;
    has_node_ = false;
    draft_.nodes.push_back(result_.foon.intern_node(node_));
  }

  LabelId intern(std::string_view text) { return result_.foon.intern(text); }

  /// The id after the line's kind letter: none, or a number.
  std::int64_t read_id(const Fields& fields, std::size_t number, const char* kind) {
    const std::string_view digits = fields.text[0].substr(1);
    if (digits.empty()) return no_id;
    saw_ids_ = true;
    const bool numeric = digits.size() < 12 &&
                         std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); });
    if (!numeric) {
      error(number, 2, std::string(kind) + " id '" + std::string(digits) + "' is not a number");
      return no_id;
    }
    return std::stol(std::string(digits));
  }

  /// The label field of an O, S or M line; nullopt (reported) when it is missing or blank.
  std::optional<std::string_view> label_field(const Fields& fields, std::size_t number, const char* kind) {
    if (fields.size() >= 2 && !trim(fields.text[1]).empty()) return fields.text[1];
    error(number, fields.size() < 2 ? fields.column[0] + fields.text[0].size() : fields.column[1],
          std::string(kind) + " line has no label");
    return std::nullopt;
  }

  void read_object(const Fields& fields, std::size_t number) {
    start_unit_if_needed(number);
    finish_node();
    node_.clear();
    has_node_ = true;
    NodeRecord& object = node_.node;
    draft_.node_lines.push_back(static_cast<std::uint32_t>(number));
    object.id = read_id(fields, number, "object");
    const auto label = label_field(fields, number, "object");
    object.label = intern(label ? *label : std::string_view());
    if (fields.size() >= 3) {
      saw_flags_or_times_ = true;
      const std::string_view flag = fields.text[2];
      if (flag == "0" || flag == "1") {
        object.motion_flag = flag[0] - '0';
      } else if (!flag.empty() && flag.size() < 6 && flag.find_first_not_of("0123456789") == std::string::npos &&
                 std::stoi(std::string(flag)) <= 1) {
        object.motion_flag = flag.back() - '0';
        warn(number, fields.column[2],
             "the motion identifier '" + std::string(flag) + "' is read as " + std::string(1, flag.back()));
      } else {
        error(number, fields.column[2], "the motion identifier must be 0 or 1, not '" + std::string(flag) + "'");
      }
    }
    if (fields.size() >= 4 && !fields.text[3].empty()) object.marker = intern(fields.text[3]);
    if (fields.size() > 4) {
      error(
          number, fields.column[4],
          "object line has " + std::to_string(fields.size()) + " fields; expected at most 4 (O, label, flag, marker)");
    }
  }

  void read_state(const Fields& fields, std::size_t number) {
    StateRecord state;
    state.id = read_id(fields, number, "state");
    if (!has_node_) {
      error(number, 1,
            has_motion_ && unit_started_ ? "state line after the motion line belongs to no object"
                                         : "state line before any object");
      return;
    }
    const auto label = label_field(fields, number, "state");
    if (!label) return;
    state.label = intern(*label);
    if (fields.size() >= 3) {
      const std::string_view extra = fields.text[2];
      const std::size_t column = fields.column[2];
      if (extra.empty()) {
        error(number, column, "a state's third field is empty");
        return;
      }
      if (extra.front() == '[') {
        if (extra.back() != ']' || extra.size() < 2) {
          error(number, column, "unclosed '[' in related object '" + std::string(extra) + "'");
          return;
        }
        const std::string_view related = extra.substr(1, extra.size() - 2);
        if (trim(related).empty()) {  // "on\t[]" (0005): no object, and no empty label
          warn(number, column, "empty related object '" + std::string(extra) + "' is not kept");
        } else {
          state.related = intern(related);
        }
      } else if (extra.front() == '{') {
        if (extra.back() != '}' || extra.size() < 2) {
          error(number, column, "unclosed '{' in ingredients '" + std::string(extra) + "'");
          return;
        }
        const std::string_view inside = extra.substr(1, extra.size() - 2);
        state.ingredients_begin = static_cast<std::uint32_t>(node_.ingredients.size());
        if (!inside.empty()) {
          std::size_t start = 0;
          while (true) {  // split on ',', nothing trimmed (" peanut butter" stays as written)
            const auto comma = inside.find(',', start);
            const std::string_view ingredient =
                inside.substr(start, comma == std::string_view::npos ? comma : comma - start);
            if (trim(ingredient).empty()) {  // "{salt,,pepper}", "{...,whipped cream,}" (0071, 0083)
              warn(number, column + 1 + start, "empty ingredient in '" + std::string(extra) + "' is not kept");
            } else {
              node_.ingredients.push_back(intern(ingredient));
            }
            if (comma == std::string_view::npos) break;
            start = comma + 1;
          }
        }
        state.ingredient_count = static_cast<std::uint32_t>(node_.ingredients.size() - state.ingredients_begin);
      } else {
        error(number, column,
              "a state's third field must be [related object] or {ingredients}, not '" + std::string(extra) + "'");
        return;
      }
    }
    if (fields.size() > 3) {
      error(number, fields.column[3],
            "state line has " + std::to_string(fields.size()) + " fields; expected at most 3");
    }
    node_.states.push_back(state);
    draft_.state_lines.push_back(static_cast<std::uint32_t>(number));
  }

  void read_motion(const Fields& fields, std::size_t number) {
    start_unit_if_needed(number);
    finish_node();
    if (has_motion_) {
      // A '//' is missing (0032). Read as two units, nothing lost: the objects between the
      // motions are the outputs of the first and the inputs of the second. (The lab's
      // merge keeps only the second motion, with every object before it as an input.)
      warn(number, 1,
           "second motion line in one functional unit (the first is on line " + std::to_string(motion_line_) +
               "); a '//' is probably missing: read as two units, the objects between the motions being the "
               "outputs of the first and the inputs of the second");
      carry_nodes(draft_.input_count);
      finish_unit();
      start_unit_if_needed(number);
    }
    has_motion_ = true;
    motion_line_ = number;
    draft_.input_count = static_cast<std::uint32_t>(draft_.nodes.size());
    MotionRecord& motion = draft_.motion;
    draft_.motion_line = static_cast<std::uint32_t>(number);
    motion.id = read_id(fields, number, "motion");
    std::string_view label;
    if (const auto field = label_field(fields, number, "motion")) {
      label = *field;
      if (label.size() > 1 && label.back() == '*') {
        motion.composite = 1;
        label.remove_suffix(1);
        saw_flags_or_times_ = true;  // the assignment's files have no '*' either
      }
    }
    motion.label = intern(label);
    std::size_t next = 2;
    if (fields.size() > 2) {
      saw_flags_or_times_ = true;
      const std::string_view first = fields.text[2];
      if (!first.empty() && first.front() == '<') {
        if (first.back() != '>') {
          warn(number, fields.column[2], "motion time '" + std::string(first) + "' has no closing '>'");
        }
        motion.times[0] = intern(first);
        motion.time_count = 1;
        next = 3;
      } else if (fields.size() == 3) {
        motion.times[0] = intern(first);
        motion.time_count = 1;
        next = 3;
      } else {
        motion.times[0] = intern(first);
        motion.times[1] = intern(fields.text[3]);
        motion.time_count = 2;
        next = 4;
      }
    }
    if (fields.size() > next) read_actor_and_rate(fields, next, number, motion);
  }

  void read_actor_and_rate(const Fields& fields, std::size_t at, std::size_t number, MotionRecord& motion) {
    const std::string_view actor = fields.text[at];
    motion.actor = actor.empty() ? no_label : intern(actor);
    if (actor != "robot" && actor != "human") {
      error(number, fields.column[at], "the actor must be 'robot' or 'human', not '" + std::string(actor) + "'");
    }
    if (fields.size() > at + 1) {
      const std::string rate_text(fields.text[at + 1]);
      if (!rate_text.empty()) motion.success_rate = intern(rate_text);
      char* end = nullptr;
      const double rate = std::strtod(rate_text.c_str(), &end);
      if (end == rate_text.c_str() || *end != '\0' || rate < 0 || rate > 1) {
        error(number, fields.column[at + 1], "the success rate must be a number from 0 to 1, not '" + rate_text + "'");
      }
    }
    if (fields.size() > at + 2) {
      error(number, fields.column[at + 2], "motion line has more fields than times, actor and success rate");
    }
  }

  // The public data holds a few units that lack a side or a motion; the lab's tools read
  // them, so they are warnings here (errors with the merger's --strict), never dropped
  // without a word.
  void finish_unit() {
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

  std::string file_;
  std::string video_;
  Fields fields_;  // reused from line to line
  ReadResult result_;
  LabelId file_label_ = 0, video_label_ = 0;
  LabelId video_source_ = no_label;  // the video of a subgraph (its one "# Source:" line)
  UnitDraft draft_;                  // the unit being read
  UnitDraft carried_;                // objects for the next unit's inputs (see carry_nodes)
  std::size_t carried_from_ = 0;     // the line of a unit without a motion whose objects are carried
  NodeDraft node_;                   // the object being read
  bool has_node_ = false;
  bool unit_started_ = false;
  std::size_t errors_ = 0;
  std::size_t faulty_line_ = 0;  // the last line with a byte that is not text
  bool started_any_unit_ = false;
  bool has_motion_ = false;
  std::size_t motion_line_ = 0;
  std::vector<std::string> pending_comments_;
  bool saw_ids_ = false;
  bool saw_leading_separator_ = false;
  bool saw_flags_or_times_ = false;
};

}  // namespace

ReadResult read_text(std::string_view content, const std::string& file_name, ObjectModel model,
                     const ProgressReport& progress, Indexing indexing) {
  ReadResult result = TextReader(file_name, model).read(content, progress);
  if (indexing == Indexing::build) result.foon.build_index();
  return result;
}

}  // namespace foon
