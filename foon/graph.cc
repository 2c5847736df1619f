#include "foon/graph.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "foon/text_util.h"

namespace foon {

namespace {

std::uint32_t checked_index(std::size_t value) {
  if (value >= none) throw std::length_error("a FOON may hold at most 4 billion of each part");
  return static_cast<std::uint32_t>(value);
}

void push_id(std::vector<std::uint32_t>& out, std::int64_t id) {
  const auto bits = static_cast<std::uint64_t>(id);
  out.push_back(static_cast<std::uint32_t>(bits));
  out.push_back(static_cast<std::uint32_t>(bits >> 32));
}

/// A node's whole content as integers: what makes two nodes the same node.
void node_content(const NodeRecord& node, std::span<const StateRecord> states, const LabelId* ingredients,
                  std::vector<std::uint32_t>& out) {
  out.clear();
  push_id(out, node.id);
  out.push_back(node.label);
  out.push_back(node.marker);
  out.push_back(static_cast<std::uint32_t>(node.motion_flag));
  out.push_back(static_cast<std::uint32_t>(states.size()));
  for (const auto& state : states) {
    push_id(out, state.id);
    out.push_back(state.label);
    out.push_back(state.related);
    out.push_back(state.ingredient_count);
    if (state.ingredient_count == none) continue;
    out.insert(out.end(), ingredients + state.ingredients_begin,
               ingredients + state.ingredients_begin + state.ingredient_count);
  }
}

std::uint64_t hash_of(const std::vector<std::uint32_t>& words) {
  return stable_hash(words.data(), words.size() * sizeof(std::uint32_t));
}

std::uint64_t hash_of(const MotionRecord& motion) {
  return stable_hash(&motion, sizeof motion);
}

/// Open addressing, each slot the high half of the entry's hash and its index + 1 (0:
/// empty), so that most entries that only share a slot are passed over without reading
/// them. Finds the slot of an entry equal to what `same` looks for, or the empty slot
/// where it goes.
std::uint64_t slot_entry(std::uint64_t hash, std::size_t index) {
  return (hash & 0xFFFFFFFF00000000ull) | static_cast<std::uint32_t>(index + 1);
}

template <class Same>
std::size_t probe(const Column<std::uint64_t>& slots, std::uint64_t hash, Same same) {
  const std::size_t mask = slots.size() - 1;
  const std::uint64_t tag = hash & 0xFFFFFFFF00000000ull;
  std::size_t slot = hash & mask;
  for (;; slot = (slot + 1) & mask) {
    const std::uint64_t entry = slots[slot];
    if (entry == 0) return slot;
    if ((entry & 0xFFFFFFFF00000000ull) == tag && same(static_cast<std::uint32_t>(entry) - 1)) return slot;
  }
}

std::uint32_t index_in(std::uint64_t entry) {
  return static_cast<std::uint32_t>(entry) - 1;
}

/// Makes a table for entries (or a larger one) and puts every entry back, by its hash.
template <class Hash>
void regrow(Column<std::uint64_t>& slots, std::size_t entries, Hash hash) {
  std::size_t capacity = 64;
  while (capacity < (entries + 1) * 2) capacity *= 2;
  Array<std::uint64_t> table(capacity, 0);
  for (std::size_t i = 0; i < entries; ++i) {
    const std::uint64_t h = hash(i);
    std::size_t slot = h & (capacity - 1);
    while (table[slot] != 0) slot = (slot + 1) & (capacity - 1);
    table[slot] = slot_entry(h, i);
  }
  slots.mutate() = std::move(table);
}

bool needs_growth(const Column<std::uint64_t>& slots, std::size_t entries) {
  return (entries + 1) * 2 > slots.size();
}

}  // namespace

// ---- Building ----

std::uint32_t Foon::intern_node(const NodeDraft& draft) {
  if (node_hashes_.size() != nodes_.size()) {  // loaded from a pack: the hashes are made again
    node_hashes_.clear();
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      node_content(nodes_[i], states(nodes_[i]), ingredients_.data(), other_key_);
      node_hashes_.push_back(hash_of(other_key_));
    }
    node_slots_.clear();
  }
  if (needs_growth(node_slots_, nodes_.size())) {
    regrow(node_slots_, nodes_.size(), [&](std::size_t i) { return node_hashes_[i]; });
  }
  node_content(draft.node, draft.states, draft.ingredients.data(), key_);
  const std::uint64_t hash = hash_of(key_);
  const auto same_node = [&](std::uint32_t i) {
    node_content(nodes_[i], states(nodes_[i]), ingredients_.data(), other_key_);
    return other_key_ == key_;
  };
  // Most nodes were used a unit or two before (what one step makes, the next takes): a
  // small table of recent nodes answers them without the big table's cache misses.
  // (Only for tables past the caches: a small FOON gains nothing from it.)
  if (recent_nodes_.empty() && nodes_.size() > 65536) recent_nodes_.resize(4096);
  std::pair<std::uint64_t, std::uint32_t> unused;
  auto& recent = recent_nodes_.empty() ? unused : recent_nodes_[hash % recent_nodes_.size()];
  if (!recent_nodes_.empty() && recent.first == hash && recent.second < nodes_.size() && same_node(recent.second)) {
    return recent.second;
  }
  const std::size_t slot = probe(node_slots_, hash, [&](std::uint32_t i) {
    node_content(nodes_[i], states(nodes_[i]), ingredients_.data(), other_key_);
    return other_key_ == key_;
  });
  if (node_slots_[slot] != 0) {
    recent = {hash, index_in(node_slots_[slot])};
    return recent.second;
  }
  NodeRecord node = draft.node;
  node.states_begin = checked_index(states_.size());
  node.state_count = checked_index(draft.states.size());
  for (StateRecord state : draft.states) {
    if (state.ingredient_count != none) {
      const auto begin = draft.ingredients.begin() + state.ingredients_begin;
      state.ingredients_begin = checked_index(ingredients_.size());
      auto& ingredients = ingredients_.mutate();
      ingredients.insert(ingredients.end(), begin, begin + state.ingredient_count);
    }
    states_.push_back(state);
  }
  const std::uint32_t index = checked_index(nodes_.size());
  nodes_.push_back(node);
  node_hashes_.push_back(hash);
  node_slots_.mutate()[slot] = slot_entry(hash, index);
  recent = {hash, index};
  return index;
}

std::uint32_t Foon::intern_motion(const MotionRecord& motion) {
  if (needs_growth(motion_slots_, motions_.size())) {
    regrow(motion_slots_, motions_.size(), [&](std::size_t i) { return hash_of(motions_[i]); });
  }
  const std::uint64_t hash = hash_of(motion);
  const std::size_t slot = probe(
      motion_slots_, hash, [&](std::uint32_t i) { return std::memcmp(&motions_[i], &motion, sizeof motion) == 0; });
  if (motion_slots_[slot] != 0) return index_in(motion_slots_[slot]);
  const std::uint32_t index = checked_index(motions_.size());
  motions_.push_back(motion);
  motion_slots_.mutate()[slot] = slot_entry(hash, index);
  return index;
}

std::size_t Foon::add_unit(const UnitDraft& draft) {
  UnitRecord unit;
  unit.motion = intern_motion(draft.motion);
  unit.nodes_begin = checked_index(unit_nodes_.size());
  unit.input_count = draft.input_count;
  unit.output_count = checked_index(draft.nodes.size() - draft.input_count);
  unit.comments_begin = checked_index(comments_.size());
  unit.comment_count = checked_index(draft.comments.size());
  auto& nodes = unit_nodes_.mutate();
  nodes.insert(nodes.end(), draft.nodes.begin(), draft.nodes.end());
  auto& comments = comments_.mutate();
  comments.insert(comments.end(), draft.comments.begin(), draft.comments.end());
  if (source_begin_.empty()) source_begin_.push_back(0);
  auto& sources = sources_.mutate();
  sources.insert(sources.end(), draft.sources.begin(), draft.sources.end());
  source_begin_.push_back(checked_index(sources.size()));
  if (keep_lines_) {
    // Lines start when the first unit is added with them kept.
    if (motion_lines_.size() == units_.size()) {
      motion_lines_.push_back(draft.motion_line);
      auto& node_lines = node_lines_.mutate();
      node_lines.insert(node_lines.end(), draft.node_lines.begin(), draft.node_lines.end());
      state_line_begin_.push_back(checked_index(state_lines_.size()));
      auto& state_lines = state_lines_.mutate();
      state_lines.insert(state_lines.end(), draft.state_lines.begin(), draft.state_lines.end());
    }
  }
  units_.push_back(unit);
  return units_.size() - 1;
}

std::size_t Foon::add_unit(const FunctionalUnit& unit) {
  UnitDraft draft;
  NodeDraft node;
  const auto optional_label = [&](const std::string& text) { return text.empty() ? no_label : intern(text); };
  for (const auto* side : {&unit.inputs, &unit.outputs}) {
    for (const ObjectNode& object : *side) {
      node.clear();
      node.node.id = object.id.value_or(no_id);
      node.node.label = intern(object.label);
      node.node.marker = optional_label(object.marker);
      node.node.motion_flag = object.motion_flag.value_or(-1);
      for (const State& state : object.states) {
        StateRecord record;
        record.id = state.id.value_or(no_id);
        record.label = intern(state.label);
        if (state.related_object) record.related = intern(*state.related_object);
        if (state.ingredients) {
          record.ingredients_begin = checked_index(node.ingredients.size());
          record.ingredient_count = checked_index(state.ingredients->size());
          for (const auto& ingredient : *state.ingredients) node.ingredients.push_back(intern(ingredient));
        }
        node.states.push_back(record);
        draft.state_lines.push_back(static_cast<std::uint32_t>(state.line));
      }
      draft.nodes.push_back(intern_node(node));
      draft.node_lines.push_back(static_cast<std::uint32_t>(object.line));
    }
    if (side == &unit.inputs) draft.input_count = checked_index(draft.nodes.size());
  }
  const MotionNode& motion = unit.motion;
  if (motion.time_fields.size() > 2) throw std::invalid_argument("a motion has at most two time fields");
  draft.motion.id = motion.id.value_or(no_id);
  draft.motion.label = intern(motion.label);
  draft.motion.composite = motion.composite ? 1 : 0;
  draft.motion.time_count = static_cast<std::uint8_t>(motion.time_fields.size());
  for (std::size_t i = 0; i < motion.time_fields.size(); ++i) draft.motion.times[i] = intern(motion.time_fields[i]);
  draft.motion.actor = optional_label(motion.actor);
  draft.motion.success_rate = optional_label(motion.success_rate);
  draft.motion_line = static_cast<std::uint32_t>(motion.line);
  for (const auto& comment : unit.comments_before) draft.comments.push_back(intern(comment));
  for (const auto& source : unit.sources)
    draft.sources.push_back({intern(source.file), intern(source.video), source.line});
  return add_unit(draft);
}

void Foon::add_source(std::size_t unit, const SourceRecord& source) {
  extra_sources_.emplace_back(checked_index(unit), source);
}

void Foon::merge_extra_sources() const {
  if (extra_sources_.empty()) return;
  std::stable_sort(extra_sources_.begin(), extra_sources_.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  Array<std::uint32_t> begin;
  Array<SourceRecord> merged;
  begin.reserve(source_begin_.size());
  merged.reserve(sources_.size() + extra_sources_.size());
  auto extra = extra_sources_.begin();
  for (std::size_t unit = 0; unit + 1 < source_begin_.size(); ++unit) {
    begin.push_back(checked_index(merged.size()));
    merged.insert(merged.end(), sources_.begin() + source_begin_[unit], sources_.begin() + source_begin_[unit + 1]);
    for (; extra != extra_sources_.end() && extra->first == unit; ++extra) merged.push_back(extra->second);
  }
  begin.push_back(checked_index(merged.size()));
  source_begin_.mutate() = std::move(begin);
  sources_.mutate() = std::move(merged);
  extra_sources_.clear();
  extra_sources_.shrink_to_fit();
}

std::span<const SourceRecord> Foon::sources(std::size_t unit) const {
  merge_extra_sources();
  return sources_.span(source_begin_[unit], source_begin_[unit + 1] - source_begin_[unit]);
}

void Foon::shrink() {
  merge_extra_sources();
  nodes_.shrink();
  states_.shrink();
  ingredients_.shrink();
  motions_.shrink();
  units_.shrink();
  unit_nodes_.shrink();
  comments_.shrink();
  source_begin_.shrink();
  sources_.shrink();
  labels_.bytes_.shrink();
  labels_.ends_.shrink();
}

void Foon::set_model(ObjectModel model) {
  if (model == model_) return;
  model_ = model;
  node_objects_.clear();
  object_nodes_.clear();
  object_slots_.clear();
  object_hashes_.clear();
  identified_units_ = 0;
  unit_object_begin_.clear();
  unit_objects_.clear();
  producer_begin_.clear();
  producers_.clear();
  consumer_begin_.clear();
  consumers_.clear();
  indexed_ = false;
  indexed_units_ = 0;
  graph_.reset();
  graphed_units_ = 0;
}

void Foon::reserve_for_text(std::size_t bytes) {
  // About 15 bytes a line, an object or a state a line, 160 bytes a unit.
  units_.mutate().reserve(bytes / 160 + 1);
  source_begin_.mutate().reserve(bytes / 160 + 2);
  sources_.mutate().reserve(bytes / 160 + 1);
  unit_nodes_.mutate().reserve(bytes / 35 + 1);
  if (keep_lines_) {
    motion_lines_.mutate().reserve(bytes / 160 + 1);
    state_line_begin_.mutate().reserve(bytes / 160 + 1);
    node_lines_.mutate().reserve(bytes / 35 + 1);
    state_lines_.mutate().reserve(bytes / 30 + 1);
  }
}

// ---- The expanded form ----

ObjectNode Foon::expand_node(std::uint32_t index) const {
  const NodeRecord& record = nodes_[index];
  ObjectNode node;
  if (record.id != no_id) node.id = record.id;
  node.label = text(record.label);
  if (record.motion_flag >= 0) node.motion_flag = record.motion_flag;
  node.marker = text(record.marker);
  for (const StateRecord& s : states(record)) {
    State state;
    if (s.id != no_id) state.id = s.id;
    state.label = text(s.label);
    if (s.related != no_label) state.related_object = std::string(text(s.related));
    if (s.ingredient_count != none) {
      state.ingredients.emplace();
      for (const LabelId ingredient : ingredients(s)) state.ingredients->emplace_back(text(ingredient));
    }
    node.states.push_back(std::move(state));
  }
  return node;
}

MotionNode Foon::expand_motion(std::size_t unit) const {
  const MotionRecord& record = motion(unit);
  MotionNode motion;
  if (record.id != no_id) motion.id = record.id;
  motion.label = text(record.label);
  motion.composite = record.composite != 0;
  for (std::size_t i = 0; i < record.time_count; ++i) motion.time_fields.emplace_back(text(record.times[i]));
  motion.actor = text(record.actor);
  motion.success_rate = text(record.success_rate);
  if (unit < motion_lines_.size()) motion.line = motion_lines_[unit];
  return motion;
}

FunctionalUnit Foon::unit(std::size_t index) const {
  const UnitRecord& record = units_[index];
  FunctionalUnit unit;
  const bool lines = index < motion_lines_.size();
  std::size_t state_line = lines ? state_line_begin_[index] : 0;
  for (std::uint32_t i = 0; i < record.input_count + record.output_count; ++i) {
    ObjectNode node = expand_node(unit_nodes_[record.nodes_begin + i]);
    if (lines) {
      node.line = node_lines_[record.nodes_begin + i];
      for (auto& state : node.states) state.line = state_lines_[state_line++];
    }
    (i < record.input_count ? unit.inputs : unit.outputs).push_back(std::move(node));
  }
  unit.motion = expand_motion(index);
  for (const LabelId comment : comments(index)) unit.comments_before.emplace_back(text(comment));
  for (const SourceRecord& source : sources(index)) {
    unit.sources.push_back({std::string(text(source.file)), source.line, std::string(text(source.video))});
  }
  return unit;
}

std::vector<FunctionalUnit> Foon::all_units() const {
  std::vector<FunctionalUnit> units;
  units.reserve(unit_count());
  for (std::size_t i = 0; i < unit_count(); ++i) units.push_back(unit(i));
  return units;
}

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
