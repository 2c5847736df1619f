#pragma once
/// Writing a Foon in each format of formats.h.

#include <functional>
#include <string>
#include <string_view>
#include <utility>

#include "foon/formats/formats.h"
#include "foon/formats/vocabulary.h"

namespace foon {

struct WriteOptions {
  bool crlf = false;  ///< text formats: end lines with CR LF, as the lab's FOON-111 files do
  /// clips: a cell a spreadsheet would run as a formula gets a ' first (write_clips).
  bool spreadsheet_safe = false;
  /// lab format and JSON: the ids of nodes without one, which assign_ids gave every label
  /// the FOON's nodes lack an id for. Nodes that have an id keep it. When null, the ids
  /// are those assign_ids gives in a fresh vocabulary.
  const Vocabulary* vocabulary = nullptr;
  /// Text formats but lab (whose ids are given in order): the units are written in blocks
  /// on up to this many threads, and the blocks put out in order: the same bytes for any.
  std::size_t threads = 1;
};

/// Gives every label that names a node without an id an id in the vocabulary (a label it
/// lacks gets the next free one), in the order the FOON's units meet them, as the format
/// writes the label (JSON a composite motion's with its '*'): the step before writing the
/// lab's text or JSON with a vocabulary, whose new ids the caller keeps (for the index).
void assign_ids(const Foon& foon, Format format, Vocabulary& vocabulary);
/// The label's id in a vocabulary assign_ids filled; std::logic_error when it has none.
long written_id(const Vocabulary& vocabulary, VocabularyKind kind, const std::string& label);

/// Where a writer sends its output, a piece at a time (an AtomicFile, say): a FOON of a
/// million units is never held as one string.
using Sink = std::function<void(std::string_view)>;

/// The whole file in the given format.
std::string write_foon(const Foon& foon, Format format, const WriteOptions& options = {});
/// The same, sent to sink piece by piece.
void write_foon(const Foon& foon, Format format, const WriteOptions& options, const Sink& sink);

std::string write_text(const Foon& foon, Format format, const WriteOptions& options);
std::string write_json(const Foon& foon, const WriteOptions& options = {});
std::string write_json_lab(const Foon& foon);
void write_text(const Foon& foon, Format format, const WriteOptions& options, const Sink& sink);
void write_json(const Foon& foon, const WriteOptions& options, const Sink& sink);
void write_json_lab(const Foon& foon, const Sink& sink);
/// How write_dot lays a drawing out.
struct DotLayout {
  /// What is made drawn above what it is made from (rankdir=BT: a task tree's goal on top,
  /// in view when its page opens); otherwise left to right, as the FOON papers draw it.
  bool made_on_top = false;
  /// The object (its index in the FOON drawn) drawn as the goal: in its own colour (gold),
  /// with the SVG id "goal".
  std::optional<std::size_t> goal;
};
/// Object nodes as green ellipses (label and states, each sized to its text), motion nodes
/// as red boxes (motion and time), as in Fig. 2 of the FOON papers. Units are drawn in the
/// order the videos show them (seen_keys, demonstration.h), and dot keeps each node's
/// out-edges in that order (ordering=out), so that steps of one video keep their time
/// order across the drawing (left to right when drawn top to bottom or bottom to top, top
/// to bottom when drawn left to right) wherever the graph leaves a choice.
std::string write_dot(const Foon& foon, const DotLayout& layout = {});

/// Every demonstration of the units, as CSV (RFC 4180: a header, CRLF line ends, fields
/// with a comma, quote or line break quoted): one row a (unit, demonstration), the units in
/// the order given and numbered from 1 in the first column, named `numbered`:
///   step,motion,inputs,outputs,video,video_id,start,end,start_s,end_s,at
/// inputs and outputs are the objects as describe() writes them, joined by "; ". Cells hold
/// their bytes as they are; with spreadsheet_safe, one that starts with =, +, -, @, a tab
/// or a carriage return (what a spreadsheet reads as a formula) is written with a ' first,
/// which the spreadsheet shows as text and does not keep.
std::string write_clips(const Foon& foon, const std::vector<std::size_t>& units, std::string_view numbered = "step",
                        bool spreadsheet_safe = false);
/// Every unit of the FOON, in its order, numbered "unit".
void write_clips(const Foon& foon, const Sink& sink, bool spreadsheet_safe = false);

/// An object for people: "sweet potato (sliced, in cutting board)", "bowl (contains salt,
/// pepper)".
std::string describe(const ObjectNode& object);

/// A motion's start and end as written, from any of its time fields' forms ("<0:12,0:41>",
/// "<0:12-0:41>", "0:12" "0:41"); "Assumed" for each when it has none (FGA's JSON does so).
std::pair<std::string, std::string> motion_start_and_end(const MotionNode& motion);
/// A motion's time for people: "0:12–0:41", or "" when assumed.
std::string time_range_text(const MotionNode& motion);
/// A state as the drawings show it: "in [bowl]", "contains {salt, water}".
std::string state_text(const State& state);
/// A text inside a DOT string: '"' and '\\' escaped.
std::string dot_escape(const std::string& text);
/// A line of a node's label, escaped, and broken after a word where it would pass `width`
/// bytes (a state that lists a dozen ingredients), with DOT's "\\n", so that nodes
/// stay narrow and a drawing fits a page's width.
std::string dot_wrapped(const std::string& line, std::size_t width = 28);

}  // namespace foon
