// The index of a compact FOON: each label's lowered spelling, each node's object under the
// model, the ranges (a unit's distinct inputs and outputs, an object's producers and
// consumers) that are also the network's adjacency, and what it all weighs.

#include <algorithm>
#include <stdexcept>

#include "foon/core/detail/hash_tables.h"
#include "foon/core/foon.h"
#include "foon/util/text_util.h"

namespace foon {

using namespace detail;

void Foon::throw_not_indexed() {
  throw std::logic_error("the FOON has no index for its units: call Foon::build_index() after building it");
}

// ---- Building the index ----

LabelId Foon::lower(LabelId label) {
  if (index_.lowered.size() > label && index_.lowered[label] != none) return index_.lowered[label];
  changed();
  auto& lowered = index_.lowered.mutate();
  if (lowered.size() <= label) lowered.resize(labels_.size(), none);
  const LabelId result = labels_.intern(to_lower(rtrim(labels_[label])));
  lowered.resize(labels_.size(), none);
  lowered[label] = result;
  lowered[result] = result;
  return result;
}

void Foon::lower_every_label() {
  // The lowered spellings interned here are lowered already: each is its own.
  if (index_.lowered.size() == labels_.size() &&
      std::find(index_.lowered.begin(), index_.lowered.end(), none) == index_.lowered.end()) {
    return;
  }
  for (LabelId label = 0; label < labels_.size(); ++label) lower(label);
}

void Foon::object_key_of(std::uint32_t node, std::vector<std::uint32_t>& key, KeyScratch& scratch) const {
  const NodeRecord& record = nodes_[node];
  object_key(model_, record, states(record), ingredients_.data(), index_.lowered.span(), scratch, key);
}

std::uint32_t Foon::identify_node(std::uint32_t node) {
  if (index_.node_objects.size() > node && index_.node_objects[node] != none) return index_.node_objects[node];
  changed();
  auto& node_objects = index_.node_objects.mutate();
  if (node_objects.size() <= node) node_objects.resize(nodes_.size(), none);
  if (model_ == ObjectModel::assignment) {  // the key reads the lowered spellings
    const NodeRecord& record = nodes_[node];
    lower(record.label);
    for (const StateRecord& state : states(record)) lower(state.label);
  }
  object_key_of(node, key_, scratch_);
  const std::uint64_t hash = hash_of(key_);
  std::uint32_t object = 0;
  if (const auto found = find_object_by_key(key_, hash, other_key_, scratch_)) {
    object = static_cast<std::uint32_t>(*found);
  } else {
    const std::size_t objects = index_.object_nodes.size();
    if (needs_growth(index_.object_slots, objects)) {
      regrow(index_.object_slots, objects, [&](std::size_t i) { return index_.object_hashes[i]; });
    }
    object = checked_index(objects);
    index_.object_nodes.push_back(node);
    index_.object_hashes.push_back(hash);
    const std::size_t slot = probe(index_.object_slots, hash, [](std::uint32_t) { return false; });
    index_.object_slots.mutate()[slot] = slot_entry(hash, object);
  }
  index_.node_objects.mutate()[node] = object;
  return object;
}

void Foon::unit_key(const UnitDraft& unit, std::vector<std::uint32_t>& key) {
  input_objects_.clear();
  output_objects_.clear();
  for (std::size_t i = 0; i < unit.nodes.size(); ++i) {
    (i < unit.input_count ? input_objects_ : output_objects_).push_back(identify_node(unit.nodes[i]));
  }
  const LabelId motion = model_ == ObjectModel::assignment ? lower(unit.motion.label) : unit.motion.label;
  foon::unit_key(motion, input_objects_, output_objects_, key);
}

void Foon::build_index() {
  if (indexed_) return;
  fold_extra_sources();
  lower_every_label();
  for (; identified_units_ < units_.size(); ++identified_units_) {
    const UnitRecord& unit = units_[identified_units_];
    for (std::uint32_t i = 0; i < unit.input_count + unit.output_count; ++i) {
      identify_node(unit_nodes_[unit.nodes_begin + i]);
    }
  }
  // Nodes no unit uses (a merge's dropped duplicates leave some) have no object.
  if (index_.node_objects.size() < nodes_.size()) index_.node_objects.mutate().resize(nodes_.size(), none);
  build_ranges();
  indexed_ = true;
}

void Foon::build_ranges() {
  const std::size_t units = units_.size();
  const std::size_t objects = index_.object_nodes.size();
  const auto& node_objects = index_.node_objects;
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
        const std::uint32_t object = node_objects[unit_nodes_[i]];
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
  invert(1, index_.producer_begin, index_.producers);
  invert(0, index_.consumer_begin, index_.consumers);
  index_.unit_object_begin.mutate() = std::move(begin);
  index_.unit_objects.mutate() = std::move(list);
}

void Foon::set_model(ObjectModel model) {
  if (model == model_) return;
  const bool was_indexed = indexed_;
  model_ = model;
  const Column<LabelId> lowered = std::move(index_.lowered);  // the same under every model
  index_ = Index{};
  index_.lowered = lowered;
  identified_units_ = 0;
  indexed_ = false;
  if (was_indexed) build_index();
}

// ---- Reading the index ----

std::optional<std::size_t> Foon::find_object_by_key(const std::vector<std::uint32_t>& key, std::uint64_t hash,
                                                    std::vector<std::uint32_t>& other_key, KeyScratch& scratch) const {
  const auto& slots = index_.object_slots;
  if (slots.empty()) return std::nullopt;
  const std::size_t slot = probe(slots, hash, [&](std::uint32_t object) {
    object_key_of(index_.object_nodes[object], other_key, scratch);
    return other_key == key;
  });
  if (slots[slot] == 0) return std::nullopt;
  return index_in(slots[slot]);
}

std::optional<std::size_t> Foon::find_object(const ObjectNode& object) const {
  index();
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
  std::vector<std::uint32_t> key, other_key;
  KeyScratch scratch;
  foon::object_key(model_, draft.node, draft.states, draft.ingredients.data(), index_.lowered.span(), scratch, key);
  return find_object_by_key(key, hash_of(key), other_key, scratch);
}

std::optional<std::size_t> Foon::find_object(const AssignmentObject& object) const {
  return find_object(from_assignment_object(object));
}

Ids Foon::unit_inputs(std::size_t unit) const {
  const Index& at = index();
  return at.unit_objects.span(at.unit_object_begin[2 * unit],
                              at.unit_object_begin[2 * unit + 1] - at.unit_object_begin[2 * unit]);
}

Ids Foon::unit_outputs(std::size_t unit) const {
  const Index& at = index();
  return at.unit_objects.span(at.unit_object_begin[2 * unit + 1],
                              at.unit_object_begin[2 * unit + 2] - at.unit_object_begin[2 * unit + 1]);
}

Ids Foon::producers(std::size_t object) const {
  const Index& at = index();
  return at.producers.span(at.producer_begin[object], at.producer_begin[object + 1] - at.producer_begin[object]);
}

Ids Foon::consumers(std::size_t object) const {
  const Index& at = index();
  return at.consumers.span(at.consumer_begin[object], at.consumer_begin[object + 1] - at.consumer_begin[object]);
}

Network Foon::network() const {
  const Index& at = index();
  return Network(static_cast<std::uint32_t>(at.object_nodes.size()), static_cast<std::uint32_t>(units_.size()),
                 {at.unit_object_begin.data(), at.unit_objects.data(), at.producer_begin.data(), at.producers.data(),
                  at.consumer_begin.data(), at.consumers.data()});
}

std::size_t Foon::memory_bytes(bool with_lines) const {
  std::size_t bytes = 0;
  const auto add = [&](const auto&... columns) { ((bytes += columns.used_bytes()), ...); };
  add(labels_.arrays().bytes, labels_.arrays().ends, labels_.arrays().slots, nodes_, states_, ingredients_, motions_,
      units_, unit_nodes_, comments_, source_begin_, sources_, demonstrations_, node_slots_, motion_slots_);
  add(index_.lowered, index_.node_objects, index_.object_nodes, index_.object_slots, index_.object_hashes,
      index_.unit_object_begin, index_.unit_objects, index_.producer_begin, index_.producers, index_.consumer_begin,
      index_.consumers);
  bytes += node_hashes_.size() * sizeof(std::uint64_t);
  if (with_lines) add(motion_lines_, node_lines_, state_line_begin_, state_lines_);
  return bytes;
}

}  // namespace foon
