#include "foon/pack.h"

#include <xxhash.h>

#include <cstddef>
#include <cstring>
#include <map>
#include <optional>

#include "foon/label_check.h"
#include "foon/label_rule.h"
#include "foon/text_util.h"

namespace foon {

// The layout (docs/pack-format.md): a 64-byte header, a table of sections, then the
// sections, each starting at a multiple of 8 bytes. Every number is little-endian.

namespace {

struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t section_count;
  std::uint64_t file_size;
  std::uint64_t checksum;  ///< XXH3-64 of bytes [64, file_size)
  std::uint32_t model;     ///< the object model of the index
  std::uint32_t flags;     ///< bit 0: a '//' line opens the units
  std::uint8_t reserved[24];
};
static_assert(sizeof(Header) == 64);

struct SectionEntry {
  std::uint32_t id;
  std::uint32_t element_size;
  std::uint64_t offset;
  std::uint64_t count;
};
static_assert(sizeof(SectionEntry) == 24);

static_assert(sizeof(NodeRecord) == 32 && sizeof(StateRecord) == 24 && sizeof(MotionRecord) == 32 &&
              sizeof(UnitRecord) == 24 && sizeof(SourceRecord) == 16);

enum Section : std::uint32_t {
  label_bytes = 1,
  label_ends,
  label_slots,
  nodes,
  states,
  ingredients,
  motions,
  units,
  unit_nodes,
  comments,
  source_begin,
  sources,
  header_bytes,
  header_ends,
  trailing_bytes,
  trailing_ends,
  merge_tally,  // optional: 4 u64, the MergeTally
  // The index, all or none.
  lowered = 20,
  node_objects,
  object_nodes,
  object_slots,
  object_hashes,
  unit_object_begin,
  unit_objects,
  producer_begin,
  producers,
  consumer_begin,
  consumers,
};

std::uint32_t model_number(ObjectModel model) {
  return static_cast<std::uint32_t>(model);
}

/// A pack being written: sections gathered, then laid out.
class PackWriter {
 public:
  template <class T>
  void add(Section id, const T* data, std::size_t count) {
    sections_.push_back({id, static_cast<std::uint32_t>(sizeof(T)), reinterpret_cast<const char*>(data), count});
  }
  template <class T>
  void add(Section id, const Column<T>& column) {
    add(id, column.data(), column.size());
  }

  void write(ObjectModel model, bool leading_separator, const Sink& sink) {
    std::vector<SectionEntry> table;
    std::uint64_t offset = padded(sizeof(Header) + sections_.size() * sizeof(SectionEntry));
    for (const auto& section : sections_) {
      table.push_back({section.id, section.element_size, offset, section.count});
      offset = padded(offset + section.element_size * section.count);
    }
    Header header{};
    std::memcpy(header.magic, pack_magic.data(), sizeof header.magic);
    header.version = pack_version;
    header.section_count = static_cast<std::uint32_t>(sections_.size());
    header.file_size = offset;
    header.model = model_number(model);
    header.flags = leading_separator ? 1u : 0u;
    // The checksum first (the arrays are in memory), then the bytes in order.
    XXH3_state_t* state = XXH3_createState();
    XXH3_64bits_reset(state);
    emit_body(table, [&](std::string_view bytes) { XXH3_64bits_update(state, bytes.data(), bytes.size()); });
    header.checksum = XXH3_64bits_digest(state);
    XXH3_freeState(state);
    sink(std::string_view(reinterpret_cast<const char*>(&header), sizeof header));
    emit_body(table, sink);
  }

 private:
  struct Pending {
    Section id;
    std::uint32_t element_size;
    const char* data;
    std::size_t count;
  };

  static std::uint64_t padded(std::uint64_t offset) { return (offset + 7) & ~std::uint64_t{7}; }

  template <class Out>
  void emit_body(const std::vector<SectionEntry>& table, Out out) const {
    static const char zeros[8] = {};
    out(std::string_view(reinterpret_cast<const char*>(table.data()), table.size() * sizeof(SectionEntry)));
    std::uint64_t at = sizeof(Header) + table.size() * sizeof(SectionEntry);
    for (std::size_t i = 0; i < sections_.size(); ++i) {
      out(std::string_view(zeros, table[i].offset - at));
      const std::size_t bytes = sections_[i].element_size * sections_[i].count;
      // In pieces, so that a sink writing to a file never sees one huge write.
      for (std::size_t done = 0; done < bytes; done += std::size_t{1} << 24) {
        out(std::string_view(sections_[i].data + done, std::min(bytes - done, std::size_t{1} << 24)));
      }
      at = table[i].offset + bytes;
    }
    out(std::string_view(zeros, padded(at) - at));
  }

  std::vector<Pending> sections_;
};

/// A list of strings as bytes and where each ends.
void pack_strings(const std::vector<std::string>& strings, std::string& bytes, std::vector<std::uint32_t>& ends) {
  for (const auto& text : strings) {
    bytes += text;
    ends.push_back(static_cast<std::uint32_t>(bytes.size()));
  }
}

}  // namespace

// Pack is the friend of Foon that lays its arrays out and maps them back.
class Pack {
 public:
  static void write(const Foon& foon, const Sink& sink) {
    // Everything the index holds is made now, so that a reader does not have to.
    for (LabelId label = 0; label < foon.labels_.size(); ++label) foon.lowered(label);
    foon.build_index();
    foon.hash_objects();
    // Nodes no unit uses (a merge's dropped duplicates leave some) have no object.
    if (foon.node_objects_.size() < foon.nodes_.size()) foon.node_objects_.mutate().resize(foon.nodes_.size(), none);
    foon.merge_extra_sources();
    std::string header_text, trailing_text;
    std::vector<std::uint32_t> header_text_ends, trailing_text_ends;
    pack_strings(foon.header_comments, header_text, header_text_ends);
    pack_strings(foon.trailing_comments, trailing_text, trailing_text_ends);
    // A FOON with no unit has no source offsets yet.
    const std::uint32_t no_sources[1] = {0};

    PackWriter pack;
    pack.add(label_bytes, foon.labels_.bytes_);
    pack.add(label_ends, foon.labels_.ends_);
    pack.add(label_slots, foon.labels_.slots_);
    pack.add(nodes, foon.nodes_);
    pack.add(states, foon.states_);
    pack.add(ingredients, foon.ingredients_);
    pack.add(motions, foon.motions_);
    pack.add(units, foon.units_);
    pack.add(unit_nodes, foon.unit_nodes_);
    pack.add(comments, foon.comments_);
    if (foon.source_begin_.empty()) {
      pack.add(source_begin, no_sources, 1);
    } else {
      pack.add(source_begin, foon.source_begin_);
    }
    pack.add(sources, foon.sources_);
    pack.add(header_bytes, header_text.data(), header_text.size());
    pack.add(header_ends, header_text_ends.data(), header_text_ends.size());
    pack.add(trailing_bytes, trailing_text.data(), trailing_text.size());
    pack.add(trailing_ends, trailing_text_ends.data(), trailing_text_ends.size());
    const MergeTally tally = foon.merge_tally.value_or(MergeTally{});
    const std::uint64_t tally_counts[4] = {tally.subgraphs, tally.units_read, tally.duplicates_removed,
                                           tally.labels_reconciled};
    if (foon.merge_tally) pack.add(merge_tally, tally_counts, 4);
    pack.add(lowered, foon.lowered_);
    pack.add(node_objects, foon.node_objects_);
    pack.add(object_nodes, foon.object_nodes_);
    pack.add(object_slots, foon.object_slots_);
    pack.add(object_hashes, foon.object_hashes_);
    pack.add(unit_object_begin, foon.unit_object_begin_);
    pack.add(unit_objects, foon.unit_objects_);
    pack.add(producer_begin, foon.producer_begin_);
    pack.add(producers, foon.producers_);
    pack.add(consumer_begin, foon.consumer_begin_);
    pack.add(consumers, foon.consumers_);
    pack.write(foon.model_, foon.leading_separator, sink);
  }

  static ReadResult read(std::shared_ptr<const FileBytes> bytes, const std::string& file, ObjectModel model) {
    ReadResult result{Foon(model), Format::pack, {}};
    Reader reader(bytes->view(), file, result);
    if (reader.load(model)) result.foon.mapping_ = std::move(bytes);
    return result;
  }

 private:
  /// Checks a pack and, when it is sound, makes the FOON's columns views into it.
  class Reader {
   public:
    Reader(std::string_view bytes, const std::string& file, ReadResult& result)
        : bytes_(bytes), file_(file), result_(result), foon_(result.foon) {}

    bool load(ObjectModel model) {
      if (!read_header() || !read_table()) return false;
      if (!map_foon() || !check_foon()) return fail_clean();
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
      const std::uint64_t checksum = XXH3_64bits(bytes_.data() + sizeof(Header), bytes_.size() - sizeof(Header));
      if (checksum != header_.checksum) return error("corrupted: its checksum does not match its content");
      if (header_.model > model_number(ObjectModel::assignment)) return error("unknown object model in the header");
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
      if (!map(lowered, f.lowered_)) return false;
      if (f.lowered_.size() != f.labels_.size()) return error("the lowered labels do not match the labels");
      for (const LabelId label : f.lowered_) {
        if (label != none && label >= f.labels_.size()) return error("a lowered label is out of bounds");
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
      foon_.merge_tally = MergeTally{counts[0], counts[1], counts[2], counts[3]};
      return true;
    }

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
      for (const std::uint32_t entry : f.labels_.slots_) {
        if (entry > label_count) return error("the label table's hash table points out of bounds");
      }
      for (const NodeRecord& node : f.nodes_) {
        if (!label_ok(node.label) || !optional_label_ok(node.marker) ||
            !within(node.states_begin, node.state_count, f.states_.size()) || node.motion_flag < -1 ||
            node.motion_flag > 1) {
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
        bool ok = label_ok(motion.label) && motion.time_count <= 2 && motion.composite <= 1 &&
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
      return map(node_objects, f.node_objects_) && map(object_nodes, f.object_nodes_) &&
             map(object_slots, f.object_slots_) && map(object_hashes, f.object_hashes_) &&
             map(unit_object_begin, f.unit_object_begin_) && map(unit_objects, f.unit_objects_) &&
             map(producer_begin, f.producer_begin_) && map(producers, f.producers_) &&
             map(consumer_begin, f.consumer_begin_) && map(consumers, f.consumers_);
    }

    bool check_index() {
      Foon& f = foon_;
      const std::uint64_t node_count = f.nodes_.size(), objects = f.object_nodes_.size();
      const std::uint64_t unit_count = f.units_.size();
      if (f.node_objects_.size() != node_count) return error("the index does not match the object nodes");
      for (const std::uint32_t object : f.node_objects_) {
        if (object != none && object >= objects) return error("the index refers to an object out of bounds");
      }
      for (std::size_t unit = 0; unit < unit_count; ++unit) {
        const UnitRecord& record = f.units_[unit];
        for (std::uint32_t i = 0; i < record.input_count + record.output_count; ++i) {
          if (f.node_objects_[f.unit_nodes_[record.nodes_begin + i]] == none) {
            return error("the index leaves out an object node a unit uses");
          }
        }
      }
      for (const std::uint32_t node : f.object_nodes_) {
        if (node >= node_count) return error("an object refers to a node out of bounds");
      }
      const std::uint64_t slots = f.object_slots_.size();
      if ((slots <= objects && !(slots == 0 && objects == 0)) || (slots & (slots - 1)) != 0 ||
          f.object_hashes_.size() != objects) {
        return error("the object table is malformed");
      }
      for (const std::uint64_t entry : f.object_slots_) {
        if (static_cast<std::uint32_t>(entry) > objects) return error("the object table points out of bounds");
      }
      if (!check_offsets(f.unit_object_begin_, 2 * unit_count, f.unit_objects_.size(), "a unit's objects"))
        return false;
      for (const std::uint32_t object : f.unit_objects_) {
        if (object >= objects) return error("a unit's object is out of bounds");
      }
      if (!check_offsets(f.producer_begin_, objects, f.producers_.size(), "the producers") ||
          !check_offsets(f.consumer_begin_, objects, f.consumers_.size(), "the consumers")) {
        return false;
      }
      for (const auto* list : {&f.producers_, &f.consumers_}) {
        for (const std::uint32_t unit : *list) {
          if (unit >= unit_count) return error("a producer or consumer is out of bounds");
        }
      }
      f.identified_units_ = unit_count;
      f.indexed_units_ = unit_count;
      f.indexed_ = true;
      return true;
    }

    std::string_view bytes_;
    const std::string& file_;
    ReadResult& result_;
    Foon& foon_;
    Header header_{};
    std::map<std::uint32_t, SectionEntry> sections_;
  };
};

void write_pack(const Foon& foon, const Sink& sink) {
  check_labels(foon);
  Pack::write(foon, sink);
}

void seal_pack(std::string& bytes) {
  if (bytes.size() < sizeof(Header)) return;
  const std::uint64_t checksum = XXH3_64bits(bytes.data() + sizeof(Header), bytes.size() - sizeof(Header));
  std::memcpy(bytes.data() + offsetof(Header, checksum), &checksum, sizeof checksum);
}

ReadResult read_pack(std::shared_ptr<const FileBytes> bytes, const std::string& file, ObjectModel model) {
  return Pack::read(std::move(bytes), file, model);
}

}  // namespace foon
