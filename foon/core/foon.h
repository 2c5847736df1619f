#pragma once
/// Foon: a functional object-oriented network, compact, on Boost.Graph.
///
/// A FOON is kept in flat arrays (records.h): every string once in a label table, every
/// distinct object node and motion node once, and each functional unit as a motion and a
/// range of node indices. Nothing is lost: ids, markers, flags, times as written, the order
/// of states, comments and sources are all kept, and unit(i) gives a unit back as read.
///
/// On top of the arrays, the index: distinct objects under the FOON's object model (nodes
/// equal under the model share one object), and, built in one pass when first asked for,
/// the producers and consumers of every object and the distinct inputs and outputs of
/// every unit as contiguous ranges, and the Boost.Graph network of them. A FOON loaded
/// from a pack file (pack.h) has its arrays and its index mapped from the file as they are.

#include <array>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "foon/core/column.h"
#include "foon/core/identity.h"
#include "foon/core/label_table.h"
#include "foon/core/model.h"
#include "foon/core/records.h"

namespace foon {

enum class NodeKind : std::uint32_t { object, motion };

/// Bundled vertex property: what the vertex is and where its data lives.
struct NodeProperties {
  NodeKind kind = NodeKind::object;
  std::uint32_t index = 0;  ///< into Foon::object(i) for objects, the units for motions
};

/// Vertices are numbered as they first appear, unit by unit: the motion, then the new
/// objects among its inputs, then among its outputs (so a drawing reads in FOON order).
using Graph = boost::compressed_sparse_row_graph<boost::bidirectionalS, NodeProperties, boost::no_property,
                                                 boost::no_property, std::uint32_t, std::uint32_t>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

/// Indices into a FOON's units or objects, contiguous in memory.
using Ids = std::span<const std::uint32_t>;

class Pack;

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

class Foon {
 public:
  explicit Foon(ObjectModel model = ObjectModel::level3) : model_(model) {}

  ObjectModel model() const { return model_; }
  /// Makes objects equal under another model: the index is made again when next used.
  void set_model(ObjectModel model);

  // ---- Building ----

  /// Appends a unit, given in the expanded form (its strings interned). Returns its index.
  std::size_t add_unit(const FunctionalUnit& unit);
  /// Appends a unit of stored nodes (the readers' fast path). Returns its index.
  std::size_t add_unit(const UnitDraft& unit);
  LabelId intern(std::string_view text) { return labels_.intern(text); }
  /// The index of a node with this content, stored when new.
  std::uint32_t intern_node(const NodeDraft& node);
  std::uint32_t intern_motion(const MotionRecord& motion);
  /// Adds one more place a unit was read (a merger's duplicate).
  void add_source(std::size_t unit, const SourceRecord& source);
  /// Readers keep where every node and state was read (unit(i) gives the lines back); a
  /// merged FOON does not.
  void keep_lines(bool keep) { keep_lines_ = keep; }
  /// Gives back the room the arrays keep beyond their size (after building).
  void shrink();
  /// Makes room for a FOON read from this many bytes of text, so that the arrays do not
  /// grow (and copy) as it is read; a guess, from the public data's density.
  void reserve_for_text(std::size_t bytes);

  // ---- The compact form ----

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
  std::span<const SourceRecord> sources(std::size_t unit) const;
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

  // ---- Objects under the model, and the graph ----

  std::size_t object_count() const;
  /// The first node seen of distinct object i, expanded.
  ObjectNode object(std::size_t i) const { return expand_node(object_node(i)); }
  std::uint32_t object_node(std::size_t i) const {
    identify_all();
    return object_nodes_[i];
  }
  /// The distinct object a stored node is (new objects are numbered in the order asked).
  std::uint32_t object_of_node(std::uint32_t node) const;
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

  /// The Boost.Graph network: input object → motion → output object.
  const Graph& graph() const;
  Vertex object_vertex(std::size_t object) const;
  Vertex motion_vertex(std::size_t unit) const;

  /// The label lower-cased and right-trimmed (the assignment model's spelling), interned.
  LabelId lowered(LabelId label) const;

  /// Comment lines before the first unit ("# Source:\t<url>", "# Date created:\t...").
  std::vector<std::string> header_comments;
  /// Comment lines after the last unit.
  std::vector<std::string> trailing_comments;
  /// What the merges that made this FOON did, over every input they had: a pack keeps it,
  /// so that the merge of merged batches reports the whole run. None: no merge made it.
  std::optional<MergeTally> merge_tally;
  /// Whether a '//' line opens the units (most files have one; some start with an object).
  bool leading_separator = true;

  /// Bytes of memory the arrays and the index hold (their sizes, not the room kept for
  /// growth), with or without the lines a reader keeps for its diagnostics.
  std::size_t memory_bytes(bool with_lines = true) const;

 private:
  friend class Pack;

  /// The ids of a range, copied (for comparing in tests, or keeping).
  inline std::vector<std::size_t> to_vector(Ids ids) { return {ids.begin(), ids.end()}; }

  /// The key of a node under the model, as integers; equal keys, equal objects.
  void object_key_of(const NodeRecord& node, std::span<const StateRecord> states, const LabelId* ingredients,
                     std::vector<std::uint32_t>& key) const;
  std::optional<std::size_t> find_object_by_key(const std::vector<std::uint32_t>& key, std::uint64_t hash) const;
  void hash_objects() const;
  void identify_all() const;
  void build_index() const;
  void merge_extra_sources() const;

  ObjectModel model_;
  bool keep_lines_ = false;

  // The FOON itself.
  mutable LabelTable labels_;  // mutable: lowered() adds lower-cased spellings
  Column<NodeRecord> nodes_;
  Column<StateRecord> states_;
  Column<LabelId> ingredients_;
  Column<MotionRecord> motions_;
  Column<UnitRecord> units_;
  Column<std::uint32_t> unit_nodes_;
  Column<LabelId> comments_;
  mutable Column<std::uint32_t> source_begin_;  // a unit's sources: [begin[u], begin[u+1])
  mutable Column<SourceRecord> sources_;
  mutable std::vector<std::pair<std::uint32_t, SourceRecord>> extra_sources_;  // added to kept units

  // Where each part was read (when keep_lines_).
  Column<std::uint32_t> motion_lines_, node_lines_, state_line_begin_, state_lines_;

  // Hash tables for interning nodes and motions (see probe() in detail/hash_tables.h).
  Column<std::uint64_t> node_slots_, motion_slots_;
  std::vector<std::uint64_t> node_hashes_;                             // the hash of each node's content
  std::vector<std::pair<std::uint64_t, std::uint32_t>> recent_nodes_;  // by hash: see intern_node
  mutable Column<std::uint64_t> object_hashes_;                        // the hash of each object's key

  // The index: distinct objects.
  mutable Column<LabelId> lowered_;             // label -> its lowered label, or none
  mutable Column<std::uint32_t> node_objects_;  // node -> object, or none
  mutable Column<std::uint32_t> object_nodes_;  // object -> its first node
  mutable Column<std::uint64_t> object_slots_;  // hash table of objects by key
  mutable std::size_t identified_units_ = 0;
  mutable std::vector<std::uint32_t> key_, other_key_, object_key_, parts_;  // reused buffers
  mutable std::vector<std::size_t> part_begin_, order_;

  // The index: ranges, built in one pass (for indexed_units_ units).
  mutable Column<std::uint32_t> unit_object_begin_;  // 2 a unit: inputs at 2u, outputs at 2u+1
  mutable Column<std::uint32_t> unit_objects_;
  mutable Column<std::uint32_t> producer_begin_, producers_;
  mutable Column<std::uint32_t> consumer_begin_, consumers_;
  mutable std::size_t indexed_units_ = 0;
  mutable bool indexed_ = false;

  mutable std::shared_ptr<const Graph> graph_;
  mutable std::vector<Vertex> object_vertices_, motion_vertices_;
  mutable std::size_t graphed_units_ = 0;

  std::shared_ptr<const void> mapping_;  // the pack file the views point into
};

}  // namespace foon
