#include "foon/core/foon.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "foon/core/detail/hash_tables.h"
#include "foon/util/text_util.h"

namespace foon {

using namespace detail;

namespace {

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

std::uint64_t hash_of(const MotionRecord& motion) {
  return stable_hash(&motion, sizeof motion);
}

}  // namespace

// ---- Building ----

std::uint32_t Foon::intern_node(const NodeDraft& draft) {
  changed();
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
  changed();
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
  changed();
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
  if (demonstrations_.size() != sources_.size()) fill_demonstrations();
  auto& sources = sources_.mutate();
  sources.insert(sources.end(), draft.sources.begin(), draft.sources.end());
  source_begin_.push_back(checked_index(sources.size()));
  auto& demonstrations = demonstrations_.mutate();
  demonstrations.insert(demonstrations.end(), draft.demonstrations.begin(),
                        draft.demonstrations.begin() +
                            static_cast<std::ptrdiff_t>(std::min(draft.demonstrations.size(), draft.sources.size())));
  if (demonstrations.size() < sources.size()) {
    demonstrations.resize(sources.size(), seen_at_times_of(draft.motion));
  }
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
  for (const auto& source : unit.sources) {
    if (source.time_fields.size() > 2) throw std::invalid_argument("a demonstration has at most two time fields");
    draft.sources.push_back({intern(source.file), intern(source.video), source.line});
    DemonstrationRecord seen;
    seen.video = optional_label(source.video_source);
    seen.time_count = static_cast<std::uint8_t>(source.time_fields.size());
    for (std::size_t i = 0; i < source.time_fields.size(); ++i) seen.times[i] = intern(source.time_fields[i]);
    draft.demonstrations.push_back(seen);
  }
  return add_unit(draft);
}

void Foon::add_source(std::size_t unit, const SourceRecord& source, const DemonstrationRecord& seen) {
  changed();
  extra_sources_.push_back({checked_index(unit), source, seen});
}

void Foon::fold_extra_sources() {
  if (extra_sources_.empty()) return;
  std::stable_sort(extra_sources_.begin(), extra_sources_.end(),
                   [](const ExtraSource& a, const ExtraSource& b) { return a.unit < b.unit; });
  Array<std::uint32_t> begin;
  Array<SourceRecord> merged;
  Array<DemonstrationRecord> seen;
  begin.reserve(source_begin_.size());
  merged.reserve(sources_.size() + extra_sources_.size());
  seen.reserve(merged.capacity());
  auto extra = extra_sources_.begin();
  for (std::size_t unit = 0; unit + 1 < source_begin_.size(); ++unit) {
    begin.push_back(checked_index(merged.size()));
    for (std::size_t i = 0; i < source_begin_[unit + 1] - source_begin_[unit]; ++i) {
      merged.push_back(sources_[source_begin_[unit] + i]);
      seen.push_back(demonstration(unit, i));
    }
    for (; extra != extra_sources_.end() && extra->unit == unit; ++extra) {
      merged.push_back(extra->source);
      seen.push_back(extra->seen);
    }
  }
  begin.push_back(checked_index(merged.size()));
  source_begin_.mutate() = std::move(begin);
  sources_.mutate() = std::move(merged);
  demonstrations_.mutate() = std::move(seen);
  extra_sources_.clear();
  extra_sources_.shrink_to_fit();
}

std::span<const SourceRecord> Foon::sources(std::size_t unit) const {
  if (!extra_sources_.empty()) {
    throw std::logic_error("a unit's sources were added to: call Foon::shrink() or build_index() before reading them");
  }
  return sources_.span(source_begin_[unit], source_begin_[unit + 1] - source_begin_[unit]);
}

void Foon::fill_demonstrations() {
  Array<DemonstrationRecord> seen;
  seen.reserve(sources_.size());
  for (std::size_t unit = 0; unit + 1 < source_begin_.size(); ++unit) {
    for (std::size_t i = 0; i < source_begin_[unit + 1] - source_begin_[unit]; ++i)
      seen.push_back(demonstration(unit, i));
  }
  demonstrations_.mutate() = std::move(seen);
}

DemonstrationRecord Foon::demonstration(std::size_t unit, std::size_t i) const {
  if (demonstrations_.size() == sources_.size()) return demonstrations_[source_begin_[unit] + i];
  return i == 0 ? seen_at_times_of(motion(unit)) : DemonstrationRecord{};
}

void Foon::shrink() {
  fold_extra_sources();
  nodes_.shrink();
  states_.shrink();
  ingredients_.shrink();
  motions_.shrink();
  units_.shrink();
  unit_nodes_.shrink();
  comments_.shrink();
  source_begin_.shrink();
  sources_.shrink();
  demonstrations_.shrink();
  labels_.shrink();
}

void Foon::reserve_for_text(std::size_t bytes) {
  // About 15 bytes a line, an object or a state a line, 160 bytes a unit.
  units_.mutate().reserve(bytes / 160 + 1);
  source_begin_.mutate().reserve(bytes / 160 + 2);
  sources_.mutate().reserve(bytes / 160 + 1);
  demonstrations_.mutate().reserve(bytes / 160 + 1);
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
  const auto unit_sources = sources(index);
  for (std::size_t i = 0; i < unit_sources.size(); ++i) {
    const SourceRecord& source = unit_sources[i];
    const DemonstrationRecord seen = demonstration(index, i);
    Provenance provenance{std::string(text(source.file)), source.line, std::string(text(source.video)),
                          std::string(text(seen.video))};
    for (std::size_t t = 0; t < seen.time_count; ++t) provenance.time_fields.emplace_back(text(seen.times[t]));
    unit.sources.push_back(std::move(provenance));
  }
  return unit;
}

std::vector<FunctionalUnit> Foon::all_units() const {
  std::vector<FunctionalUnit> units;
  units.reserve(unit_count());
  for (std::size_t i = 0; i < unit_count(); ++i) units.push_back(unit(i));
  return units;
}

}  // namespace foon
