#pragma once
/// The FOON model: object nodes, motion nodes and the functional units that join them.
///
/// Everything is kept as written in the file it came from (labels with their blanks, the
/// order of states, ids, times in whatever notation was used), so that a file read and
/// written again in its own dialect gives back the same graph. Normalising is an explicit
/// step of the merger, never of a reader.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace foon {

/// One state line of an object: a plain state ("chopped"), a relation to another object
/// ("in [bowl]"), or the ingredients it contains ("contains {salt,pepper}").
struct State {
  std::optional<long> id = {};  ///< lab dialect only; advisory
  std::string label = {};
  std::optional<std::string> related_object = {};            ///< the text between '[' and ']'
  std::optional<std::vector<std::string>> ingredients = {};  ///< split on ',', nothing trimmed
  std::size_t line = 0;  ///< where it was read (0: not read from a file); not part of equality

  bool is_plain() const { return !related_object && !ingredients; }
  bool operator==(const State& other) const {
    return id == other.id && label == other.label && related_object == other.related_object &&
           ingredients == other.ingredients;
  }
};

/// An object in a state, as one functional unit uses it.
struct ObjectNode {
  std::optional<long> id;  ///< lab dialect only; advisory
  std::string label;
  /// FOON's motion identifier: 1 = the object the hand moves in this motion. Absent in the
  /// assignment dialect, which has no flags.
  std::optional<int> motion_flag;
  /// The optional 4th field of an object line, as written: "!" marks a goal object; the
  /// lab also writes a small number there on the final product of a recipe.
  std::string marker;
  std::vector<State> states;
  std::size_t line = 0;  ///< where it was read (0: not read from a file); not part of equality

  bool in_motion() const { return motion_flag.value_or(0) == 1; }
  bool is_goal() const { return marker == "!"; }
  bool operator==(const ObjectNode& other) const {
    return id == other.id && label == other.label && motion_flag == other.motion_flag && marker == other.marker &&
           states == other.states;
  }
};

/// The manipulation of a functional unit.
struct MotionNode {
  std::optional<long> id;  ///< lab dialect only; advisory
  std::string label;       ///< without the composite marker
  bool composite = false;  ///< written as a trailing '*' on the label ("pour*")
  /// The time fields exactly as written: none, one ("<0:12,0:41>", "<Assumed>") or two
  /// ("0:12", "0:41"). See times.h to read them as a start and an end.
  std::vector<std::string> time_fields;
  std::string actor;         ///< "robot" or "human" in weighted FOONs; empty otherwise
  std::string success_rate;  ///< as written ("0.9"); empty when absent
  std::size_t line = 0;      ///< where it was read (0: not read from a file); not part of equality

  bool operator==(const MotionNode& other) const {
    return id == other.id && label == other.label && composite == other.composite && time_fields == other.time_fields &&
           actor == other.actor && success_rate == other.success_rate;
  }
};

/// Where a functional unit was read, and when in which video it was seen there: one
/// demonstration of the unit (demonstration.h reads it for people).
struct Provenance {
  std::string file;
  std::size_t line = 0;  ///< line of the unit's first object
  std::string video;     ///< the video id: the file name without folder and extension
  /// The video itself (its URL or file), as the annotation's `video.source` or the
  /// subgraph's one "# Source:" line gives it; empty: not known.
  std::string video_source = {};
  /// The unit's time fields in that video, as written (the motion's, in its own file).
  std::vector<std::string> time_fields = {};

  friend bool operator==(const Provenance&, const Provenance&) = default;
};

/// Input objects → motion → output objects.
struct FunctionalUnit {
  std::vector<ObjectNode> inputs;
  MotionNode motion;
  std::vector<ObjectNode> outputs;
  /// Every place this unit was read (several once duplicates are merged).
  std::vector<Provenance> sources;
  /// Comment lines ('#...') that stood between the previous unit and this one.
  std::vector<std::string> comments_before;

  /// The same content (sources and lines aside).
  bool same_content(const FunctionalUnit& other) const {
    return inputs == other.inputs && motion == other.motion && outputs == other.outputs &&
           comments_before == other.comments_before;
  }
};

/// The video id of a file: its name without folder and extension.
std::string video_id_of(const std::string& path);

}  // namespace foon
