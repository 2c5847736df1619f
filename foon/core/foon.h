#pragma once
/// Foon: a functional object-oriented network, compact.
///
/// The store: flat arrays (records.h), every string once in a label table, every distinct
/// object node and motion node once, and each functional unit as a motion and a range of
/// node indices. Nothing is lost: ids, markers, flags, times as written, the order of
/// states, comments and sources are all kept, and unit(i) gives a unit back as read.
///
/// The index, on top of the store: the distinct objects under the FOON's object model
/// (nodes equal under the model share one object, by the rule of identity.h), the
/// producers and consumers of every object and the distinct inputs and outputs of every
/// unit as contiguous ranges, which are also the adjacency of the Boost.Graph network
/// (network.h).
///
/// A FOON is built, then shared. Readers and builders fill it through the non-const
/// methods, then build_index() makes the index in one pass (every reader of formats.h does
/// it before it returns; a pack file (pack.h) maps store and index as they are). After
/// that nothing changes it: no const method writes anything, there is no cache, so a
/// `const Foon&` may be read by any number of threads at once. Asking for the index of a
/// FOON changed since its last build_index() throws std::logic_error.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "foon/core/column.h"
#include "foon/core/foon_arrays.h"
#include "foon/core/identity.h"
#include "foon/core/label_table.h"
#include "foon/core/model.h"
#include "foon/core/network.h"
#include "foon/core/records.h"
#include "foon/core/vocabulary_kind.h"

namespace foon {

/// The ids of a range, copied (for comparing in tests, or keeping).
inline std::vector<std::size_t> to_vector(Ids ids) {
  return {ids.begin(), ids.end()};
}

/// The counts of a run of merges (foon-merge's statistics), summed over its batches.
struct MergeTally {
  std::uint64_t subgraphs = 0;  ///< input files that were not themselves merges
  std::uint64_t units_read = 0;
  std::uint64_t duplicates_removed = 0;
  std::uint64_t labels_reconciled = 0;
  friend bool operator==(const MergeTally&, const MergeTally&) = default;
};

/// What the merges that made a FOON counted of one label of one kind, for their census of
/// labels that are probably one (foon/merge/likely_duplicates.h): so that a merge of merged
/// batches judges the labels of the whole run, as one flat merge would.
struct LabelCount {
  VocabularyKind kind = VocabularyKind::object;
  LabelId label = no_label;           ///< a label of the FOON
  std::uint64_t uses = 0;             ///< every use, in every unit read (duplicates too)
  std::uint64_t line = 0;             ///< where the first use was: its line...
  LabelId file = no_label;            ///< ...in this file (a label of the FOON)
  std::uint32_t node_file_count = 0;  ///< the files where it names a node: the next so many of node_files
  friend bool operator==(const LabelCount&, const LabelCount&) = default;
};
static_assert(sizeof(LabelCount) == 32);

/// The census of a run of merges: a count for each label used, by kind then label.
struct LabelCensusCounts {
  std::vector<LabelCount> counts;
  std::vector<LabelId> node_files;  ///< each count's files in turn, in the order they were read
  /// state << 32 | object (labels of the FOON): a state said of an object, each pair once, in order.
  std::vector<std::uint64_t> states_of;
  friend bool operator==(const LabelCensusCounts&, const LabelCensusCounts&) = default;
};

class Foon {
 public:
  explicit Foon(ObjectModel model = ObjectModel::level3) : model_(model) {}

  ObjectModel model() const { return model_; }
  /// Makes objects equal under another model: the index, if there was one, is made again.
  void set_model(ObjectModel model);

  // ---- Building ----

  /// Appends a unit, given in the expanded form (its strings interned). Returns its index.
  std::size_t add_unit(const FunctionalUnit& unit);
  /// Appends a unit of stored nodes (the readers' fast path). Returns its index.
  std::size_t add_unit(const UnitDraft& unit);
  LabelId intern(std::string_view text) {
    changed();
    return labels_.intern(text);
  }
  /// The index of a node with this content, stored when new.
  std::uint32_t intern_node(const NodeDraft& node);
  std::uint32_t intern_motion(const MotionRecord& motion);
  /// Adds one more place a unit was read, and when it was seen there (a merger's
  /// duplicate); build_index() or shrink() folds it into the unit's sources.
  void add_source(std::size_t unit, const SourceRecord& source, const DemonstrationRecord& seen);
  /// Readers keep where every node and state was read (unit(i) gives the lines back); a
  /// merged FOON does not.
  void keep_lines(bool keep) { keep_lines_ = keep; }
  /// Folds in the added sources and gives back the room the arrays keep beyond their size.
  void shrink();
  /// Makes room for a FOON read from this many bytes of text, so that the arrays do not
  /// grow (and copy) as it is read; a guess, from the public data's density.
  void reserve_for_text(std::size_t bytes);

  /// While building: the object a stored node is under the model (new objects are
  /// numbered in the order asked; build_index() numbers the rest in unit order).
  std::uint32_t identify_node(std::uint32_t node);
  /// While building: the label lower-cased and right-trimmed (the assignment model's
  /// spelling), interned.
  LabelId lower(LabelId label);
  /// While building: the key of a unit of stored nodes under the model (identity.h); equal
  /// keys, same unit.
  void unit_key(const UnitDraft& unit, std::vector<std::uint32_t>& key);

  /// Makes the index of everything added so far, in one pass: every label's lowered
  /// spelling, every object, the ranges. Then every const method may be called, from any
  /// number of threads.
  void build_index();
  /// Whether the index is there and covers every unit.
  bool indexed() const { return indexed_; }

  // ---- The store ----

  const LabelTable& labels() const { return labels_; }
  /// The text of a label; "" for no_label.
  std::string_view text(LabelId id) const { return id == no_label ? std::string_view() : labels_[id]; }
  std::size_t unit_count() const { return units_.size(); }
  const UnitRecord& unit_record(std::size_t unit) const { return units_[unit]; }
  Ids input_nodes(std::size_t unit) const {
    return unit_nodes_.span(units_[unit].nodes_begin, units_[unit].input_count);
  }
  Ids output_nodes(std::size_t unit) const {
    return unit_nodes_.span(units_[unit].nodes_begin + units_[unit].input_count, units_[unit].output_count);
  }
  const MotionRecord& motion(std::size_t unit) const { return motions_[units_[unit].motion]; }
  std::size_t node_count() const { return nodes_.size(); }
  const NodeRecord& node(std::uint32_t node) const { return nodes_[node]; }
  std::span<const StateRecord> states(const NodeRecord& node) const {
    return states_.span(node.states_begin, node.state_count);
  }
  /// A state's ingredients (empty when it has none: see StateRecord::ingredient_count).
  std::span<const LabelId> ingredients(const StateRecord& state) const {
    return state.ingredient_count == none ? std::span<const LabelId>()
                                          : ingredients_.span(state.ingredients_begin, state.ingredient_count);
  }
  std::span<const LabelId> comments(std::size_t unit) const {
    return comments_.span(units_[unit].comments_begin, units_[unit].comment_count);
  }
  /// Where the unit was read; needs the added sources folded in (build_index, shrink).
  std::span<const SourceRecord> sources(std::size_t unit) const;
  /// When and in what video the unit was seen at its i-th source. A FOON that keeps none (a
  /// pack written before they were kept) gives what the store knows: the first source at
  /// the unit's own times, the others at times unknown, no video known.
  DemonstrationRecord demonstration(std::size_t unit, std::size_t i) const;
  /// Where the unit's motion, nodes (inputs, then outputs) and their states (in order)
  /// were read; 0 and empty ranges when lines are not kept.
  std::uint32_t motion_line(std::size_t unit) const { return unit < motion_lines_.size() ? motion_lines_[unit] : 0; }
  Ids node_lines(std::size_t unit) const {
    if (unit >= motion_lines_.size()) return {};
    return node_lines_.span(units_[unit].nodes_begin, units_[unit].input_count + units_[unit].output_count);
  }
  Ids state_lines(std::size_t unit) const {
    if (unit >= motion_lines_.size()) return {};
    const std::uint32_t end = unit + 1 < state_line_begin_.size() ? state_line_begin_[unit + 1]
                                                                  : static_cast<std::uint32_t>(state_lines_.size());
    return state_lines_.span(state_line_begin_[unit], end - state_line_begin_[unit]);
  }

  // ---- The expanded form (allocates: for a few units at a time) ----

  FunctionalUnit unit(std::size_t unit) const;
  /// Every unit expanded (a copy of the whole FOON as strings: for tests and small files).
  std::vector<FunctionalUnit> all_units() const;
  ObjectNode expand_node(std::uint32_t node) const;
  MotionNode expand_motion(std::size_t unit) const;

  // ---- The index (needs indexed(); std::logic_error otherwise) ----

  std::size_t object_count() const { return index().object_nodes.size(); }
  /// The first node seen of distinct object i, expanded.
  ObjectNode object(std::size_t i) const { return expand_node(object_node(i)); }
  std::uint32_t object_node(std::size_t i) const { return index().object_nodes[i]; }
  /// The distinct object a stored node is; none for a node no unit uses.
  std::uint32_t object_of_node(std::uint32_t node) const { return index().node_objects[node]; }
  std::optional<std::size_t> find_object(const ObjectNode& object) const;
  /// An object given in the assignment's model (kitchens, goals).
  std::optional<std::size_t> find_object(const AssignmentObject& object) const;

  /// Distinct objects a unit takes and makes, in the order written.
  Ids unit_inputs(std::size_t unit) const;
  Ids unit_outputs(std::size_t unit) const;
  /// Units that output object i, in FOON order.
  Ids producers(std::size_t object) const;
  /// Units that take object i as an input, in FOON order.
  Ids consumers(std::size_t object) const;

  /// The network as Boost.Graph sees it (network.h): a view of the index, nothing copied.
  Network network() const;

  /// The label lower-cased and right-trimmed (the assignment model's spelling).
  LabelId lowered(LabelId label) const { return index().lowered[label]; }

  /// Comment lines before the first unit ("# Source:\t<url>", "# Date created:\t...").
  std::vector<std::string> header_comments;
  /// Comment lines after the last unit.
  std::vector<std::string> trailing_comments;
  /// What the merges that made this FOON did, over every input they had: a pack keeps it,
  /// so that the merge of merged batches reports the whole run. None: no merge made it.
  std::optional<MergeTally> merge_tally;
  /// The label census of those merges, over every input they had: a pack keeps it too.
  /// None: no merge made it, or one that counted no labels.
  std::optional<LabelCensusCounts> label_census;
  /// Whether a '//' line opens the units (most files have one; some start with an object).
  bool leading_separator = true;

  // ---- Its arrays, as a pack file holds them (foon_arrays.h) ----

  /// Views of the store's arrays and, when indexed, the index's: valid while the FOON
  /// lives and is not changed.
  FoonArrays arrays() const;
  /// Takes arrays a reader has checked as the store (and as the index, when
  /// arrays.indexed), in place of the FOON's own; mapping: what they view (a pack file),
  /// kept as long as the FOON. Arrays no pack reader checked (pack_checks.cc: every id,
  /// range and table entry) may make every later call wrong: only a reader calls this.
  void adopt(FoonArrays arrays, std::shared_ptr<const void> mapping);

  /// Bytes of memory the arrays and the index hold (their sizes, not the room kept for
  /// growth), with or without the lines a reader keeps for its diagnostics.
  std::size_t memory_bytes(bool with_lines = true) const;

 private:
  using Index = FoonIndex;

  const Index& index() const {
    if (!indexed_) throw_not_indexed();
    return index_;
  }
  [[noreturn]] static void throw_not_indexed();

  void object_key_of(std::uint32_t node, std::vector<std::uint32_t>& key, KeyScratch& scratch) const;
  std::optional<std::size_t> find_object_by_key(const std::vector<std::uint32_t>& key, std::uint64_t hash,
                                                std::vector<std::uint32_t>& other_key, KeyScratch& scratch) const;
  void lower_every_label();
  void build_ranges();
  void fold_extra_sources();
  void fill_demonstrations();  // an older pack's, as demonstration() gives them
  void changed() { indexed_ = false; }

  ObjectModel model_;
  bool keep_lines_ = false;

  // The store.
  LabelTable labels_;
  Column<NodeRecord> nodes_;
  Column<StateRecord> states_;
  Column<LabelId> ingredients_;
  Column<MotionRecord> motions_;
  Column<UnitRecord> units_;
  Column<std::uint32_t> unit_nodes_;
  Column<LabelId> comments_;
  Column<std::uint32_t> source_begin_;  // a unit's sources: [begin[u], begin[u+1])
  Column<SourceRecord> sources_;
  Column<DemonstrationRecord> demonstrations_;  // one a source, or none at all (an older pack)
  struct ExtraSource {
    std::uint32_t unit;
    SourceRecord source;
    DemonstrationRecord seen;
  };
  std::vector<ExtraSource> extra_sources_;  // added to kept units, not yet folded in

  // Where each part was read (when keep_lines_).
  Column<std::uint32_t> motion_lines_, node_lines_, state_line_begin_, state_lines_;

  // Building: hash tables for interning nodes and motions (see probe() in
  // detail/hash_tables.h), and buffers reused from key to key.
  Column<std::uint64_t> node_slots_, motion_slots_;
  std::vector<std::uint64_t> node_hashes_;                             // the hash of each node's content
  std::vector<std::pair<std::uint64_t, std::uint32_t>> recent_nodes_;  // by hash: see intern_node
  std::vector<std::uint32_t> key_, other_key_, input_objects_, output_objects_;
  KeyScratch scratch_;
  std::size_t identified_units_ = 0;  // units whose nodes all have an object

  Index index_;
  bool indexed_ = false;

  std::shared_ptr<const void> mapping_;  // the pack file the views point into
};

}  // namespace foon
