// Reading a pack (pack.h): its header and section table, then each section mapped as a
// column of the FOON; pack_checks.cc checks them before anything reads them.

#include "foon/formats/pack/detail/pack_reader.h"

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

bool Pack::Reader::load(ObjectModel model) {
  if (!read_header() || !read_table()) return false;
  if (!map_foon() || !check_foon() || !map_census()) return fail_clean();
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

bool Pack::Reader::read_header() {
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

bool Pack::Reader::read_table() {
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

bool Pack::Reader::map_lowered() {
  FoonArrays& a = arrays_;
  if (!map(lowered, a.index.lowered)) return false;
  if (a.index.lowered.size() != a.labels.ends.size()) return error("the lowered labels do not match the labels");
  for (const LabelId label : a.index.lowered) {
    if (label >= a.labels.ends.size()) return error("a lowered label is out of bounds");
  }
  return true;
}

bool Pack::Reader::strings(Section bytes_id, Section ends_id, std::vector<std::string>& out) {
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

bool Pack::Reader::map_foon() {
  FoonArrays& a = arrays_;
  foon_.leading_separator = (header_.flags & 1u) != 0;
  return map(label_bytes, a.labels.bytes) && map(label_ends, a.labels.ends) && map(label_slots, a.labels.slots) &&
         map(nodes, a.nodes) && map(states, a.states) && map(ingredients, a.ingredients) && map(motions, a.motions) &&
         map(units, a.units) && map(unit_nodes, a.unit_nodes) && map(comments, a.comments) &&
         map(source_begin, a.source_begin) && map(sources, a.sources) &&
         strings(header_bytes, header_ends, foon_.header_comments) &&
         strings(trailing_bytes, trailing_ends, foon_.trailing_comments) && map_tally() && map_demonstrations();
}

bool Pack::Reader::map_demonstrations() {
  if (sections_.count(demonstrations) == 0) return true;  // an older pack: Foon::demonstration() says what it knows
  return map(demonstrations, arrays_.demonstrations);
}

bool Pack::Reader::map_tally() {
  if (sections_.count(merge_tally) == 0) return true;
  Column<std::uint64_t> counts;
  if (!map(merge_tally, counts)) return false;
  if (counts.size() != 4) return error("the merge tally does not hold 4 counts");
  // Every unit was read at least once, and a duplicate removed was a unit read.
  if (counts[1] < unit_count() || counts[2] > counts[1]) return error("the merge tally does not add up");
  foon_.merge_tally = MergeTally{counts[0], counts[1], counts[2], counts[3]};
  return true;
}

bool Pack::Reader::map_census() {
  const std::size_t present =
      sections_.count(census_counts) + sections_.count(census_node_files) + sections_.count(census_states_of);
  if (present == 0) return true;
  if (present != 3) return error("the label census is not whole (sections 40, 41 and 42 go together)");
  Column<LabelCount> counts;
  Column<LabelId> node_files;
  Column<std::uint64_t> states_of;
  if (!map(census_counts, counts) || !map(census_node_files, node_files) || !map(census_states_of, states_of)) {
    return false;
  }
  const std::uint64_t labels = arrays_.labels.ends.size();
  std::uint64_t files = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const LabelCount& count = counts[i];
    // At most 2^48 uses (more than any FOON could have been read with), so that sums of
    // them over many packs never wrap.
    if (static_cast<std::uint32_t>(count.kind) > 2 || count.label >= labels || count.file >= labels ||
        count.uses == 0 || count.uses > (std::uint64_t{1} << 48)) {
      return error("a label census count is out of bounds");
    }
    // In order of kind, then label, each once: a label is counted in one place.
    if (i > 0 && std::pair(counts[i - 1].kind, counts[i - 1].label) >= std::pair(count.kind, count.label)) {
      return error("the label census counts are not in order");
    }
    files += count.node_file_count;
  }
  if (files != node_files.size()) return error("the label census's files do not add up");
  for (const LabelId file : node_files) {
    if (file >= labels) return error("a label census file is out of bounds");
  }
  for (std::size_t i = 0; i < states_of.size(); ++i) {
    if ((states_of[i] >> 32) >= labels || (states_of[i] & 0xffffffffU) >= labels) {
      return error("a label census state is out of bounds");
    }
    if (i > 0 && states_of[i - 1] >= states_of[i]) return error("the label census states are not in order");
  }
  foon_.label_census = LabelCensusCounts{
      {counts.begin(), counts.end()}, {node_files.begin(), node_files.end()}, {states_of.begin(), states_of.end()}};
  return true;
}

bool Pack::Reader::map_index() {
  FoonArrays& a = arrays_;
  return map(node_objects, a.index.node_objects) && map(object_nodes, a.index.object_nodes) &&
         map(object_slots, a.index.object_slots) && map(object_hashes, a.index.object_hashes) &&
         map(unit_object_begin, a.index.unit_object_begin) && map(unit_objects, a.index.unit_objects) &&
         map(producer_begin, a.index.producer_begin) && map(producers, a.index.producers) &&
         map(consumer_begin, a.index.consumer_begin) && map(consumers, a.index.consumers);
}

ReadResult Pack::read(std::shared_ptr<const FileBytes> bytes, const std::string& file, ObjectModel model,
                      Indexing indexing) {
  ReadResult result{Foon(model), Format::pack, {}};
  Reader reader(*bytes, file, result);
  if (reader.load(model)) {
    result.foon.adopt(reader.take_arrays(), std::move(bytes));
    if (indexing == Indexing::build) result.foon.build_index();  // when the pack has none in this model
  }
  return result;
}

ReadResult read_pack(std::shared_ptr<const FileBytes> bytes, const std::string& file, ObjectModel model,
                     Indexing indexing) {
  return Pack::read(std::move(bytes), file, model, indexing);
}

}  // namespace foon
