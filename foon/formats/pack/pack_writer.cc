#include <xxhash.h>

#include <cstddef>
#include <cstring>
#include <stdexcept>

#include "foon/formats/label_check.h"
#include "foon/formats/pack/detail/pack_layout.h"
#include "foon/formats/pack/pack.h"

namespace foon {

using namespace pack_layout;

namespace {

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

void Pack::write(const Foon& foon, const Sink& sink) {
  // The index goes with the FOON, so that a reader does not have to make it.
  const FoonArrays arrays = foon.arrays();
  if (!arrays.indexed)
    throw std::logic_error("the FOON has no index for its units: call Foon::build_index() after building it");
  const FoonIndex& index = arrays.index;
  std::string header_text, trailing_text;
  std::vector<std::uint32_t> header_text_ends, trailing_text_ends;
  pack_strings(foon.header_comments, header_text, header_text_ends);
  pack_strings(foon.trailing_comments, trailing_text, trailing_text_ends);
  // A FOON with no unit has no source offsets yet.
  const std::uint32_t no_sources[1] = {0};

  PackWriter pack;
  pack.add(label_bytes, arrays.labels.bytes);
  pack.add(label_ends, arrays.labels.ends);
  pack.add(label_slots, arrays.labels.slots);
  pack.add(nodes, arrays.nodes);
  pack.add(states, arrays.states);
  pack.add(ingredients, arrays.ingredients);
  pack.add(motions, arrays.motions);
  pack.add(units, arrays.units);
  pack.add(unit_nodes, arrays.unit_nodes);
  pack.add(comments, arrays.comments);
  if (arrays.source_begin.empty()) {
    pack.add(source_begin, no_sources, 1);
  } else {
    pack.add(source_begin, arrays.source_begin);
  }
  pack.add(sources, arrays.sources);
  pack.add(demonstrations, arrays.demonstrations);
  pack.add(header_bytes, header_text.data(), header_text.size());
  pack.add(header_ends, header_text_ends.data(), header_text_ends.size());
  pack.add(trailing_bytes, trailing_text.data(), trailing_text.size());
  pack.add(trailing_ends, trailing_text_ends.data(), trailing_text_ends.size());
  const MergeTally tally = foon.merge_tally.value_or(MergeTally{});
  const std::uint64_t tally_counts[4] = {tally.subgraphs, tally.units_read, tally.duplicates_removed,
                                         tally.labels_reconciled};
  if (foon.merge_tally) pack.add(merge_tally, tally_counts, 4);
  if (const auto& census = foon.label_census) {
    pack.add(census_counts, census->counts.data(), census->counts.size());
    pack.add(census_node_files, census->node_files.data(), census->node_files.size());
    pack.add(census_states_of, census->states_of.data(), census->states_of.size());
  }
  pack.add(lowered, index.lowered);
  pack.add(node_objects, index.node_objects);
  pack.add(object_nodes, index.object_nodes);
  pack.add(object_slots, index.object_slots);
  pack.add(object_hashes, index.object_hashes);
  pack.add(unit_object_begin, index.unit_object_begin);
  pack.add(unit_objects, index.unit_objects);
  pack.add(producer_begin, index.producer_begin);
  pack.add(producers, index.producers);
  pack.add(consumer_begin, index.consumer_begin);
  pack.add(consumers, index.consumers);
  pack.write(foon.model(), foon.leading_separator, sink);
}

void write_pack(const Foon& foon, const Sink& sink) {
  check_labels(foon);
  Pack::write(foon, sink);
}

void seal_pack(std::string& bytes) {
  if (bytes.size() < sizeof(Header)) return;
  const std::uint64_t checksum = XXH3_64bits(bytes.data() + sizeof(Header), bytes.size() - sizeof(Header));
  std::memcpy(bytes.data() + offsetof(Header, checksum), &checksum, sizeof checksum);
}

}  // namespace foon
