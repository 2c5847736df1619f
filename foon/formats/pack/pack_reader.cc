#include <xxhash.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <map>
#include <optional>

#include "foon/formats/label_check.h"
#include "foon/formats/label_rule.h"
#include "foon/formats/pack/detail/pack_layout.h"
#include "foon/formats/pack/pack.h"
#include "foon/util/text_util.h"

namespace foon {

using namespace pack_layout;

/// Checks a pack and, when it is sound, makes the FOON's columns views into it.
class Pack::Reader {
 public:
  Reader(const FileBytes& file_bytes, const std::string& file, ReadResult& result)
      : file_bytes_(file_bytes), bytes_(file_bytes.view()), file_(file), result_(result), foon_(result.foon) {}

  bool load(ObjectModel model) {
    if (!read_header() || !read_table()) return false;
    if (!map_foon() || !check_foon()) return fail_clean();
    // The index is all or none: its lowered labels (section 20, the same in every model)
    // and its ranges (21-30, in the header's model).
    if (has_index() && !sections_.count(lowered)) {
      error("the index lacks its lowered labels");
      return fail_clean();
    }
    if (sections_.count(lowered) && !map_lowered()) return fail_clean();
    if (header_.model == model_number(model) && has_index()) {
      if (!map_index() || !check_index()) return fail_clean();
    }
    return true;
  }

 private:
  bool error(std::string message) {
    result_.diagnostics.push_back({file_, 0, 0, Severity::error, "pack file: " + std::move(message)});
    return false;
  }
  /// Nothing of a bad pack is kept.
  bool fail_clean() {
    result_.foon = Foon(result_.foon.model());
    return false;
  }

  bool read_header() {
    if (bytes_.size() < sizeof(Header)) {
      return error("truncated: " + std::to_string(bytes_.size()) + " bytes, shorter than its header");
    }
    std::memcpy(&header_, bytes_.data(), sizeof header_);
    if (!is_pack(bytes_)) return error("not a pack file (its magic bytes are wrong)");
    if (header_.version != pack_version) {
      return error("version " + std::to_string(header_.version) + " is not known to this tool (it reads version " +
                   std::to_string(pack_version) + ")");
    }
    if (header_.file_size != bytes_.size()) {
      return error("truncated or extended: the header says " + std::to_string(header_.file_size) +
                   " bytes, the file has " + std::to_string(bytes_.size()));
    }
    file_bytes_.read_ahead();  // its size is right: every byte is read now
    const std::uint64_t checksum = XXH3_64bits(bytes_.data() + sizeof(Header), bytes_.size() - sizeof(Header));
    if (checksum != header_.checksum) return error("corrupted: its checksum does not match its content");
    if (header_.model > model_number(ObjectModel::assignment)) return error("unknown object model in the header");
    if (header_.flags > 1 || std::any_of(std::begin(header_.reserved), std::end(header_.reserved),
                                         [](std::uint8_t byte) { return byte != 0; })) {
      return error("its header's reserved bits are not zero");
    }
    return true;
  }

  bool read_table() {
    const std::uint64_t table_end = sizeof(Header) + std::uint64_t{header_.section_count} * sizeof(SectionEntry);
    if (header_.section_count > 256 || table_end > bytes_.size()) return error("its section table is out of bounds");
    for (std::uint32_t i = 0; i < header_.section_count; ++i) {
      SectionEntry entry;
      std::memcpy(&entry, bytes_.data() + sizeof(Header) + i * sizeof(SectionEntry), sizeof entry);
      const std::string name = "section " + std::to_string(entry.id);
      if (entry.offset % 8 != 0 || entry.offset < table_end || entry.offset > bytes_.size()) {
        return error(name + " starts out of bounds");
      }
      if (entry.element_size == 0 || entry.count > (bytes_.size() - entry.offset) / entry.element_size) {
        return error(name + " ends out of bounds");
      }
      if (!sections_.emplace(entry.id, entry).second) return error(name + " is there twice");
    }
    return true;
  }

  bool has_index() const { return sections_.count(node_objects) > 0; }

  /// The lowered spellings hold for any model.
  bool map_lowered() {
    Foon& f = foon_;
    if (!map(lowered, f.index_.lowered)) return false;
    if (f.index_.lowered.size() != f.labels_.size()) return error("the lowered labels do not match the labels");
    for (const LabelId label : f.index_.lowered) {
      if (label >= f.labels_.size()) return error("a lowered label is out of bounds");
    }
    return true;
  }

  template <class T>
  bool map(Section id, Column<T>& column) {
    const auto found = sections_.find(id);
    if (found == sections_.end()) return error("section " + std::to_string(id) + " is missing");
    if (found->second.element_size != sizeof(T))
      return error("section " + std::to_string(id) + " has the wrong element size");
    column.view(reinterpret_cast<const T*>(bytes_.data() + found->second.offset), found->second.count);
    return true;
  }

  bool strings(Section bytes_id, Section ends_id, std::vector<std::string>& out) {
    Column<char> bytes;
    Column<std::uint32_t> ends;
    if (!map(bytes_id, bytes) || !map(ends_id, ends)) return false;
    std::uint32_t begin = 0;
    for (const std::uint32_t end : ends) {
      if (end < begin || end > bytes.size()) return error("a comment ends out of bounds");
      const std::string_view text(bytes.data() + begin, end - begin);
      if (const auto fault = find_text_fault(text)) return error("a comment: " + fault->what);
      out.emplace_back(text);
      begin = end;
    }
    return true;
  }

  bool map_foon() {
    Foon& f = foon_;
    f.leading_separator = (header_.flags & 1u) != 0;
    return map(label_bytes, f.labels_.bytes_) && map(label_ends, f.labels_.ends_) &&
           map(label_slots, f.labels_.slots_) && map(nodes, f.nodes_) && map(states, f.states_) &&
           map(ingredients, f.ingredients_) && map(motions, f.motions_) && map(units, f.units_) &&
           map(unit_nodes, f.unit_nodes_) && map(comments, f.comments_) && map(source_begin, f.source_begin_) &&
           map(sources, f.sources_) && strings(header_bytes, header_ends, f.header_comments) &&
           strings(trailing_bytes, trailing_ends, f.trailing_comments) && map_tally();
  }

  bool map_tally() {
    if (sections_.count(merge_tally) == 0) return true;
    Column<std::uint64_t> counts;
    if (!map(merge_tally, counts)) return false;
    if (counts.size() != 4) return error("the merge tally does not hold 4 counts");
    // Every unit was read at least once, and a duplicate removed was a unit read.
    if (counts[1] < unit_count() || counts[2] > counts[1]) return error("the merge tally does not add up");
    foon_.merge_tally = MergeTally{counts[0], counts[1], counts[2], counts[3]};
    return true;
  }

  std::uint64_t unit_count() const { return foon_.units_.size(); }

  static bool within(std::uint64_t begin, std::uint64_t count, std::uint64_t size) {
    return begin <= size && count <= size - begin;
  }

  bool check_foon() {
    const Foon& f = foon_;
    const std::uint64_t label_count = f.labels_.ends_.size();
    const auto label_ok = [&](LabelId id) { return id < label_count; };
    const auto optional_label_ok = [&](LabelId id) { return id == no_label || id < label_count; };
    // Labels: ends in order within the bytes, each one text a FOON line can hold.
    std::uint32_t begin = 0;
    for (const std::uint32_t end : f.labels_.ends_) {
      if (end < begin || end > f.labels_.bytes_.size()) return error("a label ends out of bounds");
      begin = end;
    }
    if (begin != f.labels_.bytes_.size()) return error("the label bytes hold more than the labels");
    for (LabelId id = 0; id < label_count; ++id) {
      const std::string_view text = f.labels_[id];
      if (text.find('\n') != std::string_view::npos || text.find('\r') != std::string_view::npos) {
        return error("label " + std::to_string(id) + " holds a line break");
      }
      if (const auto fault = find_text_fault(text)) return error("label " + std::to_string(id) + ": " + fault->what);
    }
    const std::uint64_t slots = f.labels_.slots_.size();
    if ((slots <= label_count && !(slots == 0 && label_count == 0)) || (slots & (slots - 1)) != 0) {
      return error("the label table's hash table is malformed");
    }
    // Every label in it once and nothing else: with more slots than labels, a lookup of a
    // text the FOON lacks always ends at an empty slot.
    std::vector<char> slotted(label_count, 0);
    std::uint64_t filled = 0;
    for (const std::uint32_t entry : f.labels_.slots_) {
      if (entry == 0) continue;
      if (entry > label_count) return error("the label table's hash table points out of bounds");
      if (slotted[entry - 1]) return error("the label table's hash table holds a label twice");
      slotted[entry - 1] = 1;
      ++filled;
    }
    if (filled != label_count) return error("the label table's hash table leaves out a label");
    for (const NodeRecord& node : f.nodes_) {
      if (!label_ok(node.label) || !optional_label_ok(node.marker) ||
          !within(node.states_begin, node.state_count, f.states_.size()) || node.motion_flag < -1 ||
          node.motion_flag > 1 || node.reserved != 0) {
        return error("an object node is out of bounds");
      }
    }
    for (const StateRecord& state : f.states_) {
      if (!label_ok(state.label) || !optional_label_ok(state.related) ||
          (state.ingredient_count != none &&
           !within(state.ingredients_begin, state.ingredient_count, f.ingredients_.size()))) {
        return error("a state is out of bounds");
      }
    }
    for (const LabelId ingredient : f.ingredients_) {
      if (!label_ok(ingredient)) return error("an ingredient is out of bounds");
    }
    for (const MotionRecord& motion : f.motions_) {
      bool ok = label_ok(motion.label) && motion.time_count <= 2 && motion.composite <= 1 && motion.reserved == 0 &&
                optional_label_ok(motion.actor) && optional_label_ok(motion.success_rate);
      for (std::size_t i = 0; i < 2 && ok; ++i) ok = i < motion.time_count ? label_ok(motion.times[i]) : true;
      if (!ok) return error("a motion node is out of bounds");
    }
    for (const UnitRecord& unit : f.units_) {
      if (unit.motion >= f.motions_.size() ||
          !within(unit.nodes_begin, std::uint64_t{unit.input_count} + unit.output_count, f.unit_nodes_.size()) ||
          !within(unit.comments_begin, unit.comment_count, f.comments_.size())) {
        return error("a functional unit is out of bounds");
      }
    }
    for (const std::uint32_t node : f.unit_nodes_) {
      if (node >= f.nodes_.size()) return error("a unit refers to an object node out of bounds");
    }
    for (const LabelId comment : f.comments_) {
      if (!label_ok(comment)) return error("a comment is out of bounds");
    }
    if (!check_offsets(f.source_begin_, f.units_.size(), f.sources_.size(), "the sources")) return false;
    for (const SourceRecord& source : f.sources_) {
      if (!label_ok(source.file) || !label_ok(source.video)) return error("a source is out of bounds");
    }
    // Every index is in bounds: what the labels say is checked by the rule every reader and
    // writer keeps (a blank object label, say, which no text could have given).
    if (const auto fault = label_fault(f)) return error("it holds " + *fault);
    return true;
  }

  /// begin holds count + 1 offsets, from 0, never decreasing, to size.
  bool check_offsets(const Column<std::uint32_t>& begin, std::uint64_t count, std::uint64_t size, const char* what) {
    if (begin.size() != count + 1 || begin[0] != 0 || begin.back() != size) {
      return error(std::string(what) + " are out of bounds");
    }
    for (std::size_t i = 0; i + 1 < begin.size(); ++i) {
      if (begin[i] > begin[i + 1]) return error(std::string(what) + " are out of order");
    }
    return true;
  }

  bool map_index() {
    Foon& f = foon_;
    return map(node_objects, f.index_.node_objects) && map(object_nodes, f.index_.object_nodes) &&
           map(object_slots, f.index_.object_slots) && map(object_hashes, f.index_.object_hashes) &&
           map(unit_object_begin, f.index_.unit_object_begin) && map(unit_objects, f.index_.unit_objects) &&
           map(producer_begin, f.index_.producer_begin) && map(producers, f.index_.producers) &&
           map(consumer_begin, f.index_.consumer_begin) && map(consumers, f.index_.consumers);
  }

  bool check_index() {
    Foon& f = foon_;
    const std::uint64_t node_count = f.nodes_.size(), objects = f.index_.object_nodes.size();
    const std::uint64_t unit_count = f.units_.size();
    if (f.index_.node_objects.size() != node_count) return error("the index does not match the object nodes");
    for (const std::uint32_t object : f.index_.node_objects) {
      if (object != none && object >= objects) return error("the index refers to an object out of bounds");
    }
    for (std::size_t unit = 0; unit < unit_count; ++unit) {
      const UnitRecord& record = f.units_[unit];
      for (std::uint32_t i = 0; i < record.input_count + record.output_count; ++i) {
        if (f.index_.node_objects[f.unit_nodes_[record.nodes_begin + i]] == none) {
          return error("the index leaves out an object node a unit uses");
        }
      }
    }
    for (std::size_t object = 0; object < objects; ++object) {
      const std::uint32_t node = f.index_.object_nodes[object];
      if (node >= node_count) return error("an object refers to a node out of bounds");
      if (f.index_.node_objects[node] != object) return error("an object's first node is another object's");
    }
    const std::uint64_t slots = f.index_.object_slots.size();
    if ((slots <= objects && !(slots == 0 && objects == 0)) || (slots & (slots - 1)) != 0 ||
        f.index_.object_hashes.size() != objects) {
      return error("the object table is malformed");
    }
    // Each object once, each entry whole (its index, and its key's hash in the high half):
    // with more slots than objects, a lookup always ends.
    std::vector<char> slotted(objects, 0);
    std::uint64_t filled = 0;
    for (const std::uint64_t entry : f.index_.object_slots) {
      if (entry == 0) continue;
      const std::uint32_t low = static_cast<std::uint32_t>(entry);
      if (low == 0 || low > objects) return error("the object table points out of bounds");
      if (slotted[low - 1]) return error("the object table holds an object twice");
      if ((entry ^ f.index_.object_hashes[low - 1]) >> 32 != 0) return error("the object table's hashes do not match");
      slotted[low - 1] = 1;
      ++filled;
    }
    if (filled != objects) return error("the object table leaves out an object");
    if (!check_offsets(f.index_.unit_object_begin, 2 * unit_count, f.index_.unit_objects.size(), "a unit's objects"))
      return false;
    for (const std::uint32_t object : f.index_.unit_objects) {
      if (object >= objects) return error("a unit's object is out of bounds");
    }
    if (!check_offsets(f.index_.producer_begin, objects, f.index_.producers.size(), "the producers") ||
        !check_offsets(f.index_.consumer_begin, objects, f.index_.consumers.size(), "the consumers")) {
      return false;
    }
    for (const auto* list : {&f.index_.producers, &f.index_.consumers}) {
      for (const std::uint32_t unit : *list) {
        if (unit >= unit_count) return error("a producer or consumer is out of bounds");
      }
    }
    if (!check_ranges()) return false;
    f.identified_units_ = unit_count;
    f.indexed_ = true;
    return true;
  }

  /// The ranges are what the units say (the searches rely on it): each unit's inputs and
  /// outputs are the distinct objects of its nodes in order, and the producers and
  /// consumers of each object are exactly the units that have it as an output or an input,
  /// in unit order. In place, without copying the ranges.
  bool check_ranges() {
    const Foon& f = foon_;
    const auto& index = f.index_;
    std::vector<std::uint32_t> distinct;
    for (std::size_t unit = 0; unit < f.units_.size(); ++unit) {
      const UnitRecord& record = f.units_[unit];
      for (std::uint32_t side = 0; side < 2; ++side) {
        distinct.clear();
        const std::uint32_t first = record.nodes_begin + (side == 0 ? 0 : record.input_count);
        const std::uint32_t count = side == 0 ? record.input_count : record.output_count;
        for (std::uint32_t i = first; i < first + count; ++i) {
          const std::uint32_t object = index.node_objects[f.unit_nodes_[i]];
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
      for (std::size_t unit = 0; unit < f.units_.size(); ++unit) {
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

  const FileBytes& file_bytes_;
  std::string_view bytes_;
  const std::string& file_;
  ReadResult& result_;
  Foon& foon_;
  Header header_{};
  std::map<std::uint32_t, SectionEntry> sections_;
};

ReadResult Pack::read(std::shared_ptr<const FileBytes> bytes, const std::string& file, ObjectModel model,
                      Indexing indexing) {
  ReadResult result{Foon(model), Format::pack, {}};
  Reader reader(*bytes, file, result);
  if (reader.load(model)) {
    result.foon.mapping_ = std::move(bytes);
    if (indexing == Indexing::build) result.foon.build_index();  // when the pack has none in this model
  }
  return result;
}

ReadResult read_pack(std::shared_ptr<const FileBytes> bytes, const std::string& file, ObjectModel model,
                     Indexing indexing) {
  return Pack::read(std::move(bytes), file, model, indexing);
}

}  // namespace foon
