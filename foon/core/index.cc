// The index of a compact FOON: each node's object under the model, the ranges (a unit's
// distinct inputs and outputs, an object's producers and consumers), the Boost.Graph
// network, and what it all weighs.

#include <algorithm>
#include <cstring>

#include "foon/core/detail/hash_tables.h"
#include "foon/core/foon.h"
#include "foon/util/text_util.h"

namespace foon {

using namespace detail;

// ---- Objects under the model ----

LabelId Foon::lowered(LabelId label) const {
  if (lowered_.size() < labels_.size()) lowered_.mutate().resize(labels_.size(), none);
  if (lowered_[label] != none) return lowered_[label];
  const std::string spelling = to_lower(rtrim(labels_[label]));
  const LabelId result = labels_.intern(spelling);
  auto& lowered = lowered_.mutate();
  lowered.resize(labels_.size(), none);
  lowered[label] = result;
  lowered[result] = result;
  return result;
}

void Foon::object_key_of(const NodeRecord& node, std::span<const StateRecord> node_states,
                         const LabelId* ingredient_base, std::vector<std::uint32_t>& key) const {
  key.clear();
  const auto sorted_ingredients = [&](const StateRecord& state, std::size_t from) {
    key.insert(key.end(), ingredient_base + state.ingredients_begin,
               ingredient_base + state.ingredients_begin + state.ingredient_count);
    std::sort(key.begin() + static_cast<std::ptrdiff_t>(from), key.end());
  };
  if (model_ == ObjectModel::assignment) {
    // The course's: lowered label, sorted lowered plain states, the ingredients of the last
    // state with some (sorted), the related object of the last state with one.
    key.push_back(lowered(node.label));
    const StateRecord* with_ingredients = nullptr;
    LabelId container = none;
    const std::size_t plain_begin = key.size() + 1;
    key.push_back(0);
    for (const auto& state : node_states) {
      if (state.ingredient_count != none) {
        with_ingredients = &state;
      } else if (state.related != no_label) {
        container = state.related;
      } else {
        key.push_back(lowered(state.label));
      }
    }
    key[plain_begin - 1] = static_cast<std::uint32_t>(key.size() - plain_begin);
    std::sort(key.begin() + static_cast<std::ptrdiff_t>(plain_begin), key.end());
    const std::size_t count_at = key.size();
    key.push_back(0);
    if (with_ingredients) {
      sorted_ingredients(*with_ingredients, key.size());
      key[count_at] = static_cast<std::uint32_t>(key.size() - count_at - 1);
    }
    key.push_back(container);
    return;
  }
  key.push_back(node.label);
  if (model_ == ObjectModel::level1) return;
  // Each state a part: label, related object, and at level 3 its sorted ingredients; the
  // parts sorted, so that the order of states does not matter.
  key.push_back(static_cast<std::uint32_t>(node_states.size()));
  parts_.clear();
  part_begin_.clear();
  for (const auto& state : node_states) {
    part_begin_.push_back(parts_.size());
    parts_.push_back(state.label);
    parts_.push_back(state.related);
    const bool ingredients = state.ingredient_count != none && model_ == ObjectModel::level3;
    parts_.push_back(ingredients ? state.ingredient_count : none);
    if (ingredients) {
      const std::size_t from = parts_.size();
      parts_.insert(parts_.end(), ingredient_base + state.ingredients_begin,
                    ingredient_base + state.ingredients_begin + state.ingredient_count);
      std::sort(parts_.begin() + static_cast<std::ptrdiff_t>(from), parts_.end());
    }
  }
  part_begin_.push_back(parts_.size());
  order_.resize(node_states.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
  const auto part = [&](std::size_t i) {
    return std::span<const std::uint32_t>(parts_.data() + part_begin_[i], part_begin_[i + 1] - part_begin_[i]);
  };
  std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    const auto x = part(a), y = part(b);
    return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end());
  });
  for (const auto i : order_) {
    const auto p = part(i);
    key.insert(key.end(), p.begin(), p.end());
  }
}

void Foon::hash_objects() const {
  if (object_hashes_.size() == object_nodes_.size()) return;
  object_hashes_.clear();
  for (const auto node : object_nodes_) {
    object_key_of(nodes_[node], states(nodes_[node]), ingredients_.data(), other_key_);
    object_hashes_.push_back(hash_of(other_key_));
  }
}

std::uint32_t Foon::object_of_node(std::uint32_t node) const {
  if (node_objects_.size() <= node) node_objects_.mutate().resize(nodes_.size(), none);
  if (node_objects_[node] != none) return node_objects_[node];
  object_key_of(nodes_[node], states(nodes_[node]), ingredients_.data(), object_key_);
  const std::uint64_t hash = hash_of(object_key_);
  const auto found = find_object_by_key(object_key_, hash);
  std::uint32_t object = 0;
  if (found) {
    object = static_cast<std::uint32_t>(*found);
  } else {
    if (needs_growth(object_slots_, object_nodes_.size())) {
      regrow(object_slots_, object_nodes_.size(), [&](std::size_t i) { return object_hashes_[i]; });
    }
    object = checked_index(object_nodes_.size());
    object_nodes_.push_back(node);
    object_hashes_.push_back(hash);
    const std::size_t slot = probe(object_slots_, hash, [](std::uint32_t) { return false; });
    object_slots_.mutate()[slot] = slot_entry(hash, object);
  }
  node_objects_.mutate()[node] = object;
  return object;
}

std::optional<std::size_t> Foon::find_object_by_key(const std::vector<std::uint32_t>& key, std::uint64_t hash) const {
  hash_objects();
  if (object_slots_.empty()) return std::nullopt;
  const std::size_t slot = probe(object_slots_, hash, [&](std::uint32_t object) {
    const NodeRecord& node = nodes_[object_nodes_[object]];
    object_key_of(node, states(node), ingredients_.data(), other_key_);
    return other_key_ == key;
  });
  if (object_slots_[slot] == 0) return std::nullopt;
  return index_in(object_slots_[slot]);
}

void Foon::identify_all() const {
  for (; identified_units_ < units_.size(); ++identified_units_) {
    const UnitRecord& unit = units_[identified_units_];
    for (std::uint32_t i = 0; i < unit.input_count + unit.output_count; ++i) {
      object_of_node(unit_nodes_[unit.nodes_begin + i]);
    }
  }
}

std::size_t Foon::object_count() const {
  identify_all();
  return object_nodes_.size();
}

std::optional<std::size_t> Foon::find_object(const ObjectNode& object) const {
  identify_all();
  // The object as a draft of ids the FOON already has: a label it lacks is in no object.
  const bool assignment = model_ == ObjectModel::assignment;
  const auto id_of = [&](const std::string& label, bool lower) -> std::optional<LabelId> {
    return labels_.find(lower ? to_lower(rtrim(label)) : label);
  };
  NodeDraft draft;
  const auto label = id_of(object.label, assignment);
  if (!label) return std::nullopt;
  draft.node.label = *label;
  for (const State& state : object.states) {
    StateRecord record;
    const auto state_label = id_of(state.label, assignment && state.is_plain());
    if (!state_label) {
      if (assignment && !state.is_plain()) {  // the model ignores the label of those states
        record.label = 0;
      } else {
        return std::nullopt;
      }
    } else {
      record.label = *state_label;
    }
    if (state.related_object) {
      const auto related = labels_.find(*state.related_object);
      if (!related) return std::nullopt;
      record.related = *related;
    }
    if (state.ingredients) {
      record.ingredients_begin = static_cast<std::uint32_t>(draft.ingredients.size());
      record.ingredient_count = static_cast<std::uint32_t>(state.ingredients->size());
      for (const auto& ingredient : *state.ingredients) {
        const auto id = labels_.find(ingredient);
        if (!id) return std::nullopt;
        draft.ingredients.push_back(*id);
      }
    }
    draft.states.push_back(record);
  }
  std::vector<std::uint32_t> key;
  object_key_of(draft.node, draft.states, draft.ingredients.data(), key);
  return find_object_by_key(key, hash_of(key));
}

std::optional<std::size_t> Foon::find_object(const AssignmentObject& object) const {
  return find_object(from_assignment_object(object));
}

// ---- The ranges ----

void Foon::build_index() const {
  if (indexed_ && indexed_units_ == units_.size()) return;
  identify_all();
  const std::size_t units = units_.size();
  const std::size_t objects = object_nodes_.size();
  Array<std::uint32_t> begin, list;
  begin.reserve(2 * units + 1);
  list.reserve(unit_nodes_.size());
  for (std::size_t u = 0; u < units; ++u) {
    const UnitRecord& unit = units_[u];
    for (int side = 0; side < 2; ++side) {
      // An object listed twice on one side of a unit counts once.
      const std::size_t from = list.size();
      begin.push_back(checked_index(from));
      const std::uint32_t first = unit.nodes_begin + (side == 0 ? 0 : unit.input_count);
      const std::uint32_t count = side == 0 ? unit.input_count : unit.output_count;
      for (std::uint32_t i = first; i < first + count; ++i) {
        const std::uint32_t object = node_objects_[unit_nodes_[i]];
        if (std::find(list.begin() + static_cast<std::ptrdiff_t>(from), list.end(), object) == list.end()) {
          list.push_back(object);
        }
      }
    }
  }
  begin.push_back(checked_index(list.size()));
  // Producers (units that output an object) and consumers, by counting: in unit order.
  const auto invert = [&](int side, Column<std::uint32_t>& out_begin, Column<std::uint32_t>& out) {
    Array<std::uint32_t> counts(objects + 1, 0);
    for (std::size_t u = 0; u < units; ++u) {
      for (std::uint32_t i = begin[2 * u + side]; i < begin[2 * u + side + 1]; ++i) ++counts[list[i] + 1];
    }
    for (std::size_t o = 0; o < objects; ++o) counts[o + 1] += counts[o];
    Array<std::uint32_t> ids(counts[objects]);
    std::vector<std::uint32_t> next(counts.begin(), counts.end() - 1);
    for (std::size_t u = 0; u < units; ++u) {
      for (std::uint32_t i = begin[2 * u + side]; i < begin[2 * u + side + 1]; ++i) {
        ids[next[list[i]]++] = static_cast<std::uint32_t>(u);
      }
    }
    out_begin.mutate() = std::move(counts);
    out.mutate() = std::move(ids);
  };
  invert(1, producer_begin_, producers_);
  invert(0, consumer_begin_, consumers_);
  unit_object_begin_.mutate() = std::move(begin);
  unit_objects_.mutate() = std::move(list);
  indexed_units_ = units;
  indexed_ = true;
}

Ids Foon::unit_inputs(std::size_t unit) const {
  build_index();
  return unit_objects_.span(unit_object_begin_[2 * unit],
                            unit_object_begin_[2 * unit + 1] - unit_object_begin_[2 * unit]);
}

Ids Foon::unit_outputs(std::size_t unit) const {
  build_index();
  return unit_objects_.span(unit_object_begin_[2 * unit + 1],
                            unit_object_begin_[2 * unit + 2] - unit_object_begin_[2 * unit + 1]);
}

Ids Foon::producers(std::size_t object) const {
  build_index();
  return producers_.span(producer_begin_[object], producer_begin_[object + 1] - producer_begin_[object]);
}

Ids Foon::consumers(std::size_t object) const {
  build_index();
  return consumers_.span(consumer_begin_[object], consumer_begin_[object + 1] - consumer_begin_[object]);
}

// ---- The Boost.Graph network ----

const Graph& Foon::graph() const {
  if (graph_ && graphed_units_ == units_.size()) return *graph_;
  build_index();
  const std::size_t objects = object_nodes_.size();
  object_vertices_.assign(objects, none);
  motion_vertices_.assign(units_.size(), none);
  std::vector<NodeProperties> vertices;
  vertices.reserve(objects + units_.size());
  const auto number_object = [&](std::uint32_t object) {
    if (object_vertices_[object] != none) return;
    object_vertices_[object] = static_cast<Vertex>(vertices.size());
    vertices.push_back({NodeKind::object, object});
  };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::size_t u = 0; u < units_.size(); ++u) {
    motion_vertices_[u] = static_cast<Vertex>(vertices.size());
    vertices.push_back({NodeKind::motion, static_cast<std::uint32_t>(u)});
    for (const auto object : unit_inputs(u)) number_object(object);
    for (const auto object : unit_outputs(u)) number_object(object);
  }
  // Edges from each vertex in FOON order: an object to the units it is an input of, a
  // motion to its outputs.
  for (const NodeProperties& vertex : vertices) {
    if (vertex.kind == NodeKind::object) {
      for (const auto unit : consumers(vertex.index)) {
        edges.emplace_back(object_vertices_[vertex.index], motion_vertices_[unit]);
      }
    } else {
      for (const auto object : unit_outputs(vertex.index)) {
        edges.emplace_back(motion_vertices_[vertex.index], object_vertices_[object]);
      }
    }
  }
  auto graph = std::make_shared<Graph>(boost::edges_are_unsorted_multi_pass, edges.begin(), edges.end(),
                                       static_cast<std::uint32_t>(vertices.size()));
  for (std::size_t v = 0; v < vertices.size(); ++v) (*graph)[static_cast<Vertex>(v)] = vertices[v];
  graph_ = std::move(graph);
  graphed_units_ = units_.size();
  return *graph_;
}

Vertex Foon::object_vertex(std::size_t object) const {
  graph();
  return object_vertices_[object];
}

Vertex Foon::motion_vertex(std::size_t unit) const {
  graph();
  return motion_vertices_[unit];
}

std::size_t Foon::memory_bytes(bool with_lines) const {
  std::size_t bytes = 0;
  const auto add = [&](const auto&... columns) { ((bytes += columns.used_bytes()), ...); };
  add(labels_.bytes_, labels_.ends_, labels_.slots_, nodes_, states_, ingredients_, motions_, units_, unit_nodes_,
      comments_, source_begin_, sources_, node_slots_, motion_slots_, lowered_, node_objects_, object_nodes_,
      object_slots_, object_hashes_, unit_object_begin_, unit_objects_, producer_begin_, producers_, consumer_begin_,
      consumers_);
  bytes += node_hashes_.size() * sizeof(std::uint64_t);
  if (with_lines) add(motion_lines_, node_lines_, state_line_begin_, state_lines_);
  return bytes;
}

}  // namespace foon
