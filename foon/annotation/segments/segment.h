#pragma once
/// A timestamped action segment of a video, as the files people already have hold them
/// (EPIC-KITCHENS' CSVs, ELAN's tab-delimited exports, VIA 3 projects): the segments that
/// foon-annotate --segments turns into draft annotations (drafts.h).

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foon/util/diagnostics.h"

namespace foon::annotate {

/// A noun of a segment, as the file writes it.
struct SegmentNoun {
  std::string word;              ///< "board:cutting" (EPIC-KITCHENS), "cutting board" (a narration)
  std::optional<long> class_id;  ///< its EPIC-KITCHENS noun class, of the file's release
  std::string preposition;       ///< the word before it in the narration: "into", "with", "from"; "" for none
};

struct Segment {
  std::string video;       ///< the video's id: it names the draft's file
  std::string start, end;  ///< the times as written (an ELAN millisecond count as its seconds, "1.5")
  double start_s = 0, end_s = 0;
  std::string narration;           ///< what the annotator wrote ("cut cucumber"): the unit's note
  std::string verb;                ///< the word used ("put-down"): EPIC-KITCHENS' verb, else the narration's
  std::optional<long> verb_class;  ///< its EPIC-KITCHENS verb class, of the file's release
  std::vector<SegmentNoun> nouns;  ///< in the narration's order
  std::size_t line = 0;            ///< where the segment is written in its file (1-based)
  std::size_t order = 0;           ///< its place in the file, to keep the file's order among equal times
};

/// What a segments file held.
struct SegmentsRead {
  std::string format;   ///< "EPIC-KITCHENS CSV", "ELAN tab-delimited text", "VIA 3 project"
  std::string release;  ///< "EPIC-KITCHENS-100", "EPIC-KITCHENS-55", or "" (class ids not known)
  std::vector<Segment> segments;
  std::map<std::string, std::string> video_sources;  ///< a video's file or URL, where the file says it
  std::size_t not_segments = 0;  ///< entries that are no segments of time (VIA's regions of frames), left out
  std::vector<Diagnostic> diagnostics;
};

/// How to read segments files.
struct SegmentOptions {
  /// The video an ELAN export is of, when it has no media line (or to name another): a
  /// file name, path or URL, whose name without its extension is the video's id.
  std::string source;
};

/// Reads a segments file, its format recognised by its header or shape: every problem is
/// a diagnostic at its line (CSV, ELAN) or at the value's line and column with its JSON
/// path (VIA). Nothing of a file with an error is to be used.
SegmentsRead read_segments(std::string_view text, const std::string& file, const SegmentOptions& options = {});

/// A text of a file as a message quotes it: at most its first 80 bytes, cut between
/// characters and then marked "...", each character no FOON field may hold (a line break)
/// shown as '?', so that a diagnostic stays one line.
std::string excerpt(std::string_view text);

/// Whether a video id can name a draft's file: letters, digits, '-' and '_' only.
bool is_plain_video_id(std::string_view id);

/// The video id a file name, path or URL names: its last part without the extension
/// ("file:///videos/P01_01.MP4" is P01_01); "" when that is no plain id.
std::string video_id_of_source(std::string_view source);

}  // namespace foon::annotate
