#pragma once
/// A demonstration: one time a functional unit was seen, in which video, from when to
/// when, and where it was written down. Every source of a unit (model.h's Provenance) is
/// one; the merge keeps them all, so that a step of a task tree leads back to every clip
/// that shows it.

#include <compare>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "foon/core/model.h"

namespace foon {

struct Demonstration {
  /// The video's URL or file; when no video is known, the file the unit was read from
  /// (which this library's JSON writes, and reads back as no video known).
  std::string video;
  bool video_known = false;               ///< the annotation or the subgraph named the video
  std::string video_id;                   ///< the annotation's id, or the subgraph's file name without extension
  std::optional<std::string> start, end;  ///< as written; none: assumed, or not a time
  std::optional<double> start_s, end_s;   ///< in seconds
  std::string file;                       ///< where it was written down: annotation or subgraph
  std::size_t line = 0;
  std::vector<std::string> time_fields;  ///< the motion's time fields there, as written
  bool times_valid = true;               ///< the fields read as a start and an end (times.h)

  /// "file:line" ("file" when the line is not known).
  std::string at() const;
};

/// An at() read back: the file and line of "file:line" (split at the last colon), or the
/// text and 0 when it ends in no line number.
std::pair<std::string, std::size_t> file_and_line_of(const std::string& at);

Demonstration demonstration_of(const Provenance& source);
std::vector<Demonstration> demonstrations_of(const FunctionalUnit& unit);

/// The video a subgraph's header names in its one "# Source:\tURL" line; "" for none, or
/// for several (a merge of many videos names no one video).
std::string_view video_source_of(const std::vector<std::string>& header_comments);

/// Seconds as a plain number, the shortest that reads back as the same value: "12",
/// "12.3456" (CSV cells, media fragments).
std::string seconds_text(double seconds);

/// When a unit was first seen, for putting units in the order the videos show them: the
/// video of its first demonstration (the file it was read from when no video is known),
/// ranked as a list of units first meets the videos, then its start there (a start not
/// known taken as the last one known before it in the video's file), then its line
/// there once the video has shown a time, then its place in the list. Compare with <.
struct SeenKey {
  std::size_t video_rank = 0;
  double start_s = 0;
  std::uint64_t line = 0;
  std::size_t place = 0;
  friend auto operator<=>(const SeenKey&, const SeenKey&) = default;
};
class Foon;
/// The key of each unit of the list, in its order.
std::vector<SeenKey> seen_keys(const Foon& foon, const std::vector<std::size_t>& units);
/// The units of the list in the order the videos show them (by seen_keys).
std::vector<std::size_t> in_seen_order(const Foon& foon, std::vector<std::size_t> units);

/// "0:12–0:41", "0:12–?", "?" : a demonstration's times for people.
std::string time_span_text(const Demonstration& demonstration);

}  // namespace foon
