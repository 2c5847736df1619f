#pragma once
/// The FOON text reader's class, shared by its two files: text_reader.cc (one pass over
/// the lines, a small state machine per unit) and text_line_readers.cc (each kind of line:
/// an object, a state, a motion).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/formats/detail/text_fields.h"
#include "foon/formats/formats.h"

namespace foon::detail {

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

  ReadResult read(std::string_view content, const ProgressReport& progress);

 private:
  void error(std::size_t line, std::size_t column, std::string message);
  void warn(std::size_t line, std::size_t column, std::string message);

  void read_line(std::string_view line, std::size_t number);

  bool in_unit() const { return unit_started_; }

  /// Keeps the draft's nodes from `first` on (with their lines) for the next unit's inputs.
  void carry_nodes(std::size_t first);

  /// Objects of a block without a motion line that no unit took: said at the end.
  void report_carried_at_end();

  void start_unit_if_needed(std::size_t number);

  /// The object being read is complete: it is stored, and the unit refers to it.
  void finish_node();

  LabelId intern(std::string_view text) { return result_.foon.intern(text); }

  /// The id after the line's kind letter: none, or a number.
  std::int64_t read_id(const Fields& fields, std::size_t number, const char* kind);

  /// The label field of an O, S or M line; nullopt (reported) when it is missing or blank.
  std::optional<std::string_view> label_field(const Fields& fields, std::size_t number, const char* kind);

  void read_object(const Fields& fields, std::size_t number);

  void read_state(const Fields& fields, std::size_t number);

  void read_motion(const Fields& fields, std::size_t number);

  void read_actor_and_rate(const Fields& fields, std::size_t at, std::size_t number, MotionRecord& motion);

  // The public data holds a few units that lack a side or a motion; the lab's tools read
  // them, so they are warnings here (errors with the merger's --strict), never dropped
  // without a word.
  void finish_unit();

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

}  // namespace foon::detail
