// Checking a mapped pack (detail/pack_reader.h): every label id, index and range, the hash
// tables entry by entry, the reserved fields, before the FOON is used.

#include <xxhash.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <map>
#include <optional>

#include "foon/formats/label_check.h"
#include "foon/formats/label_rule.h"
#include "foon/formats/pack/detail/pack_layout.h"
#include "foon/formats/pack/detail/pack_reader.h"
#include "foon/formats/pack/pack.h"
#include "foon/util/text_util.h"

namespace foon {

using namespace pack_layout;

bool Pack::Reader::check_foon() {
  const FoonArrays& a = arrays_;
  const std::uint64_t label_count = a.labels.ends.size();
  const auto label_ok = [&](LabelId id) { return id < label_count; };
  const auto optional_label_ok = [&](LabelId id) { return id == no_label || id < label_count; };
  // Labels: ends in order within the bytes, each one text a FOON line can hold.
  std::uint32_t begin = 0;
  for (const std::uint32_t end : a.labels.ends) {
    if (end < begin || end > a.labels.bytes.size()) return error("a label ends out of bounds");
    begin = end;
  }
  if (begin != a.labels.bytes.size()) return error("the label bytes hold more than the labels");
  for (LabelId id = 0; id < label_count; ++id) {
    const std::uint32_t start = id == 0 ? 0 : a.labels.ends[id - 1];
    const std::string_view text(a.labels.bytes.data() + start, a.labels.ends[id] - start);
    if (text.find('\n') != std::string_view::npos || text.find('\r') != std::string_view::npos) {
      return error("label " + std::to_string(id) + " holds a line break");
    }
    if (const auto fault = find_text_fault(text)) return error("label " + std::to_string(id) + ": " + fault->what);
  }
  const std::uint64_t slots = a.labels.slots.size();
  if ((slots <= label_count && !(slots == 0 && label_count == 0)) || (slots & (slots - 1)) != 0) {
    return error("the label table's hash table is malformed");
  }
  // Every label in it once and nothing else: with more slots than labels, a lookup of a
  // text the FOON lacks always ends at an empty slot.
  std::vector<char> slotted(label_count, 0);
  std::uint64_t filled = 0;
  for (const std::uint32_t entry : a.labels.slots) {
    if (entry == 0) continue;
    if (entry > label_count) return error("the label table's hash table points out of bounds");
    if (slotted[entry - 1]) return error("the label table's hash table holds a label twice");
    slotted[entry - 1] = 1;
    ++filled;
  }
  if (filled != label_count) return error("the label table's hash table leaves out a label");
  for (const NodeRecord& node : a.nodes) {
    if (!label_ok(node.label) || !optional_label_ok(node.marker) ||
        !within(node.states_begin, node.state_count, a.states.size()) || node.motion_flag < -1 ||
        node.motion_flag > 1 || node.reserved != 0) {
      return error("an object node is out of bounds");
    }
  }
  for (const StateRecord& state : a.states) {
    if (!label_ok(state.label) || !optional_label_ok(state.related) ||
        (state.ingredient_count != none &&
         !within(state.ingredients_begin, state.ingredient_count, a.ingredients.size()))) {
      return error("a state is out of bounds");
    }
  }
  for (const LabelId ingredient : a.ingredients) {
    if (!label_ok(ingredient)) return error("an ingredient is out of bounds");
  }
  for (const MotionRecord& motion : a.motions) {
    bool ok = label_ok(motion.label) && motion.time_count <= 2 && motion.composite <= 1 && motion.reserved == 0 &&
              optional_label_ok(motion.actor) && optional_label_ok(motion.success_rate);
    for (std::size_t i = 0; i < 2 && ok; ++i) ok = i < motion.time_count ? label_ok(motion.times[i]) : true;
    if (!ok) return error("a motion node is out of bounds");
  }
  for (const UnitRecord& unit : a.units) {
    if (unit.motion >= a.motions.size() ||
        !within(unit.nodes_begin, std::uint64_t{unit.input_count} + unit.output_count, a.unit_nodes.size()) ||
        !within(unit.comments_begin, unit.comment_count, a.comments.size())) {
      return error("a functional unit is out of bounds");
    }
  }
  for (const std::uint32_t node : a.unit_nodes) {
    if (node >= a.nodes.size()) return error("a unit refers to an object node out of bounds");
  }
  for (const LabelId comment : a.comments) {
    if (!label_ok(comment)) return error("a comment is out of bounds");
  }
  if (!check_offsets(a.source_begin, a.units.size(), a.sources.size(), "the sources")) return false;
  for (const SourceRecord& source : a.sources) {
    if (!label_ok(source.file) || !label_ok(source.video)) return error("a source is out of bounds");
  }
  if (!a.demonstrations.empty() && a.demonstrations.size() != a.sources.size()) {
    return error("it holds " + std::to_string(a.demonstrations.size()) + " demonstrations for " +
                 std::to_string(a.sources.size()) + " sources");
  }
  for (const DemonstrationRecord& seen : a.demonstrations) {
    bool ok = optional_label_ok(seen.video) && seen.time_count <= 2 && seen.reserved[0] == 0 && seen.reserved[1] == 0 &&
              seen.reserved[2] == 0;
    for (std::size_t i = 0; i < 2 && ok; ++i)
      ok = i < seen.time_count ? label_ok(seen.times[i]) : seen.times[i] == no_label;
    if (!ok) return error("a demonstration is out of bounds");
  }
  // Every index is in bounds: what the labels say is checked by the rule every reader and
  // writer keeps (a blank object label, say, which no text could have given).
  // (A FOON of the views mapped so far: copying views copies no array.)
  Foon mapped(foon_.model());
  mapped.adopt(arrays_, nullptr);
  mapped.header_comments = foon_.header_comments;
  mapped.trailing_comments = foon_.trailing_comments;
  if (const auto fault = label_fault(mapped)) return error("it holds " + *fault);
  return true;
}

bool Pack::Reader::check_offsets(const Column<std::uint32_t>& begin, std::uint64_t count, std::uint64_t size,
                                 const char* what) {
  if (begin.size() != count + 1 || begin[0] != 0 || begin.back() != size) {
    return error(std::string(what) + " are out of bounds");
  }
  for (std::size_t i = 0; i + 1 < begin.size(); ++i) {
    if (begin[i] > begin[i + 1]) return error(std::string(what) + " are out of order");
  }
  return true;
}

bool Pack::Reader::check_index() {
  FoonArrays& a = arrays_;
  const std::uint64_t node_count = a.nodes.size(), objects = a.index.object_nodes.size();
  const std::uint64_t unit_count = a.units.size();
  if (a.index.node_objects.size() != node_count) return error("the index does not match the object nodes");
  for (const std::uint32_t object : a.index.node_objects) {
    if (object != none && object >= objects) return error("the index refers to an object out of bounds");
  }
  for (std::size_t unit = 0; unit < unit_count; ++unit) {
    const UnitRecord& record = a.units[unit];
    for (std::uint32_t i = 0; i < record.input_count + record.output_count; ++i) {
      if (a.index.node_objects[a.unit_nodes[record.nodes_begin + i]] == none) {
        return error("the index leaves out an object node a unit uses");
      }
    }
  }
  for (std::size_t object = 0; object < objects; ++object) {
    const std::uint32_t node = a.index.object_nodes[object];
    if (node >= node_count) return error("an object refers to a node out of bounds");
    if (a.index.node_objects[node] != object) return error("an object's first node is another object's");
  }
  const std::uint64_t slots = a.index.object_slots.size();
  if ((slots <= objects && !(slots == 0 && objects == 0)) || (slots & (slots - 1)) != 0 ||
      a.index.object_hashes.size() != objects) {
    return error("the object table is malformed");
  }
  // Each object once, each entry whole (its index, and its key's hash in the high half):
  // with more slots than objects, a lookup always ends.
  std::vector<char> slotted(objects, 0);
  std::uint64_t filled = 0;
  for (const std::uint64_t entry : a.index.object_slots) {
    if (entry == 0) continue;
    const std::uint32_t low = static_cast<std::uint32_t>(entry);
    if (low == 0 || low > objects) return error("the object table points out of bounds");
    if (slotted[low - 1]) return error("the object table holds an object twice");
    if ((entry ^ a.index.object_hashes[low - 1]) >> 32 != 0) return error("the object table's hashes do not match");
    slotted[low - 1] = 1;
    ++filled;
  }
  if (filled != objects) return error("the object table leaves out an object");
  if (!check_offsets(a.index.unit_object_begin, 2 * unit_count, a.index.unit_objects.size(), "a unit's objects"))
    return false;
  for (const std::uint32_t object : a.index.unit_objects) {
    if (object >= objects) return error("a unit's object is out of bounds");
  }
  if (!check_offsets(a.index.producer_begin, objects, a.index.producers.size(), "the producers") ||
      !check_offsets(a.index.consumer_begin, objects, a.index.consumers.size(), "the consumers")) {
    return false;
  }
  for (const auto* list : {&a.index.producers, &a.index.consumers}) {
    for (const std::uint32_t unit : *list) {
      if (unit >= unit_count) return error("a producer or consumer is out of bounds");
    }
  }
  if (!check_ranges()) return false;
  a.indexed = true;
  return true;
}

bool Pack::Reader::check_ranges() {
  const FoonArrays& a = arrays_;
  const auto& index = a.index;
  std::vector<std::uint32_t> distinct;
  for (std::size_t unit = 0; unit < a.units.size(); ++unit) {
    const UnitRecord& record = a.units[unit];
    for (std::uint32_t side = 0; side < 2; ++side) {
      distinct.clear();
      const std::uint32_t first = record.nodes_begin + (side == 0 ? 0 : record.input_count);
      const std::uint32_t count = side == 0 ? record.input_count : record.output_count;
      for (std::uint32_t i = first; i < first + count; ++i) {
        const std::uint32_t object = index.node_objects[a.unit_nodes[i]];
        if (std::find(distinct.begin(), distinct.end(), object) == distinct.end()) distinct.push_back(object);
      }
      const std::uint32_t begin = index.unit_object_begin[2 * unit + side];
      const std::uint32_t end = index.unit_object_begin[2 * unit + side + 1];
      if (end - begin != distinct.size() ||
          !std::equal(distinct.begin(), distinct.end(), index.unit_objects.begin() + begin)) {
        return error("a unit's objects in the index are not those of its nodes");
      }
    }
  }
  // The side of a unit an object is on.
  const auto has = [&](std::uint32_t unit, std::uint32_t side, std::uint32_t object) {
    const auto begin = index.unit_objects.begin() + index.unit_object_begin[2 * unit + side];
    const auto end = index.unit_objects.begin() + index.unit_object_begin[2 * unit + side + 1];
    return std::find(begin, end, object) != end;
  };
  const auto check_inverse = [&](const Column<std::uint32_t>& begin, const Column<std::uint32_t>& units,
                                 std::uint32_t side) {
    std::uint64_t pairs = 0;
    for (std::size_t unit = 0; unit < a.units.size(); ++unit) {
      pairs += index.unit_object_begin[2 * unit + side + 1] - index.unit_object_begin[2 * unit + side];
    }
    if (units.size() != pairs) return false;  // with each pair real and listed once, all are there
    for (std::uint32_t object = 0; object + 1 < begin.size(); ++object) {
      for (std::uint32_t i = begin[object]; i < begin[object + 1]; ++i) {
        if ((i > begin[object] && units[i] <= units[i - 1]) || !has(units[i], side, object)) return false;
      }
    }
    return true;
  };
  if (!check_inverse(index.producer_begin, index.producers, 1)) {
    return error("the producers in the index are not the units that make each object");
  }
  if (!check_inverse(index.consumer_begin, index.consumers, 0)) {
    return error("the consumers in the index are not the units that take each object");
  }
  return true;
}

}  // namespace foon
