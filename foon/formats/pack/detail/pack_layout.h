#pragma once
/// The pack file's layout, shared by its writer (pack_writer.cc) and its reader
/// (pack_reader.cc): not part of the library's interface (docs/pack-format.md is).

#include <cstdint>
#include <memory>
#include <string>

#include "foon/formats/formats.h"
#include "foon/formats/writers.h"
#include "foon/util/file_bytes.h"

namespace foon::pack_layout {

// The layout (docs/pack-format.md): a 64-byte header, a table of sections, then the
// sections, each starting at a multiple of 8 bytes. Every number is little-endian.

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
              sizeof(UnitRecord) == 24 && sizeof(SourceRecord) == 16 && sizeof(DemonstrationRecord) == 16);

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
  merge_tally,     // optional: 4 u64, the MergeTally
  demonstrations,  // optional (older packs have none): one a source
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
  // The label census of the merges that made the FOON: all or none (optional).
  census_counts = 40,  // LabelCount (foon.h)
  census_node_files,   // u32 labels
  census_states_of,    // u64: state << 32 | object
};
static_assert(sizeof(LabelCount) == 32);

inline std::uint32_t model_number(ObjectModel model) {
  return static_cast<std::uint32_t>(model);
}

}  // namespace foon::pack_layout

namespace foon {

/// The friend of Foon that lays its arrays out and maps them back.
class Pack {
 public:
  static void write(const Foon& foon, const Sink& sink);
  static ReadResult read(std::shared_ptr<const FileBytes> bytes, const std::string& file, ObjectModel model,
                         Indexing indexing);

 private:
  class Reader;
};

}  // namespace foon
