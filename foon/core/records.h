#pragma once
/// The records of a compact FOON: fixed-size, plain structs that refer to labels by id and
/// to each other by index. They are laid out in flat arrays (foon.h) and, byte for byte,
/// in a pack file (pack.h, docs/pack-format.md): every field has a fixed width, and
/// padding is spelt out as a field.

#include <cstdint>
#include <vector>

#include "foon/core/label_table.h"

namespace foon {

/// No id written (the lab dialect alone writes ids).
inline constexpr std::int64_t no_id = INT64_MIN;
/// No list at all, as opposed to an empty one ("{}"); no index.
inline constexpr std::uint32_t none = 0xFFFFFFFFu;

/// One state of an object node: "chopped", "in [bowl]", "contains {salt,pepper}".
struct StateRecord {
  std::int64_t id = no_id;
  LabelId label = no_label;
  LabelId related = no_label;             ///< the text between '[' and ']'; no_label: none
  std::uint32_t ingredients_begin = 0;    ///< into the FOON's ingredient array
  std::uint32_t ingredient_count = none;  ///< none: no '{...}' at all
};

/// An object node: label, motion flag, marker and states. Nodes are stored once per FOON
/// however many units use them: a unit refers to its nodes by index.
struct NodeRecord {
  std::int64_t id = no_id;
  LabelId label = no_label;
  LabelId marker = no_label;  ///< the 4th field of an object line; no_label: none
  std::uint32_t states_begin = 0;
  std::uint32_t state_count = 0;
  std::int32_t motion_flag = -1;  ///< -1: none written
  std::uint32_t reserved = 0;
};

/// A motion node, stored once per FOON like object nodes.
struct MotionRecord {
  std::int64_t id = no_id;
  LabelId label = no_label;
  LabelId times[2] = {no_label, no_label};  ///< the time fields as written
  LabelId actor = no_label;                 ///< no_label: none
  LabelId success_rate = no_label;          ///< as written; no_label: none
  std::uint8_t time_count = 0;
  std::uint8_t composite = 0;
  std::uint16_t reserved = 0;
};

/// A functional unit: its motion, and its nodes (inputs, then outputs) and comments as
/// ranges of the FOON's arrays.
struct UnitRecord {
  std::uint32_t motion = 0;
  std::uint32_t nodes_begin = 0;
  std::uint32_t input_count = 0;
  std::uint32_t output_count = 0;
  std::uint32_t comments_begin = 0;
  std::uint32_t comment_count = 0;
};

/// Where a unit was read.
struct SourceRecord {
  LabelId file = no_label;
  LabelId video = no_label;
  std::uint64_t line = 0;
};

/// When and in what video a unit was seen at one of its sources (the SourceRecord at the
/// same index): a demonstration of the unit.
struct DemonstrationRecord {
  LabelId video = no_label;                 ///< its URL or file, as the annotation gives it; no_label: unknown
  LabelId times[2] = {no_label, no_label};  ///< the motion's time fields there, as written
  std::uint8_t time_count = 0;
  std::uint8_t reserved[3] = {0, 0, 0};
};

/// Seen at a motion's own times, in no video known.
inline DemonstrationRecord seen_at_times_of(const MotionRecord& motion) {
  DemonstrationRecord seen;
  seen.time_count = motion.time_count;
  for (std::uint8_t i = 0; i < motion.time_count && i < 2; ++i) seen.times[i] = motion.times[i];
  return seen;
}

/// An object node being built, before it is stored: its states' ingredients_begin count
/// from the start of its own ingredients.
struct NodeDraft {
  NodeRecord node;
  std::vector<StateRecord> states;
  std::vector<LabelId> ingredients;

  void clear() {
    node = {};
    states.clear();
    ingredients.clear();
  }
};

/// A functional unit being built from stored nodes, with where each part was read.
struct UnitDraft {
  MotionRecord motion;
  std::vector<std::uint32_t> nodes;  ///< inputs, then outputs
  std::uint32_t input_count = 0;
  std::vector<LabelId> comments;
  std::vector<SourceRecord> sources;
  /// One a source. A builder that gives none (or fewer) has every source it leaves out
  /// seen at the unit's own times, in no video known: a reader's one source is so.
  std::vector<DemonstrationRecord> demonstrations;
  std::uint32_t motion_line = 0;
  std::vector<std::uint32_t> node_lines;   ///< one a node
  std::vector<std::uint32_t> state_lines;  ///< one a state of each node, in order

  void clear() {
    motion = {};
    nodes.clear();
    input_count = 0;
    comments.clear();
    sources.clear();
    demonstrations.clear();
    motion_line = 0;
    node_lines.clear();
    state_lines.clear();
  }
};

}  // namespace foon
