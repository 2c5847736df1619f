// Packs forged behind a valid checksum: the reader refuses each of the forgeries that once
// hung or crashed a tool, and a pack that passes its checks, however its index was
// changed within range, is safe for every search (tests/support/pack_forgery.h).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "foon/formats/formats.h"
#include "foon/formats/pack/pack.h"
#include "tests/support/pack_forgery.h"

namespace foon::forgery {
namespace {

/// The error the reader gives the forged pack (sealed here), or "" when it reads.
std::string error_of(std::string bytes) {
  seal_pack(bytes);
  const ReadResult read =
      read_pack(FileBytes::from_string(std::move(bytes)), "forged.foonpack", ObjectModel::assignment);
  return read.diagnostics.empty() ? "" : read.diagnostics.front().message;
}

/// The slots of a 64-bit (objects) or 32-bit (labels) hash table section, each changed by
/// `change` (slot value -> new value).
template <class Change>
std::string with_slots(std::uint32_t section, bool wide, Change change) {
  std::string bytes = valid_pack();
  const SectionSpan span = sections(bytes).at(section);
  for (std::size_t i = 0; i < span.count; ++i) {
    const std::size_t at = span.offset + i * span.element_size;
    if (wide) {
      write64(bytes, at, change(read64(bytes, at)));
    } else {
      write32(bytes, at, static_cast<std::uint32_t>(change(read32(bytes, at))));
    }
  }
  return bytes;
}

constexpr std::uint32_t label_slots = 3, object_slots = 23, consumers = 30;

TEST(ForgedPack, ALabelTableWithoutAFreeSlotIsRefused) {
  // Every empty slot pointing at label 0: a lookup of a label the FOON lacks never ended.
  EXPECT_EQ(error_of(with_slots(label_slots, false, [](std::uint64_t e) -> std::uint64_t { return e == 0 ? 1 : e; })),
            "pack file: the label table's hash table holds a label twice");
}

TEST(ForgedPack, ALabelLeftOutOfItsTableIsRefused) {
  // The first label's slot emptied: the goal by meaning used to find the same label again
  // and again, until the stack overflowed.
  bool emptied = false;
  EXPECT_EQ(error_of(with_slots(label_slots, false,
                                [&](std::uint64_t e) -> std::uint64_t {
                                  if (e == 1 && !emptied) {
                                    emptied = true;
                                    return std::uint64_t{0};
                                  }
                                  return e;
                                })),
            "pack file: the label table's hash table leaves out a label");
}

TEST(ForgedPack, AnObjectTableWithoutAFreeSlotIsRefused) {
  EXPECT_EQ(error_of(with_slots(object_slots, true,
                                [](std::uint64_t e) -> std::uint64_t { return e == 0 ? 0xDEADBEEF00000001 : e; })),
            "pack file: the object table's hashes do not match");
}

TEST(ForgedPack, AnObjectSlotIsCheckedWhole) {
  // The low half cleared: the old check let it through, and a lookup read object 0xFFFFFFFF.
  bool cleared = false;
  EXPECT_EQ(error_of(with_slots(object_slots, true,
                                [&](std::uint64_t e) -> std::uint64_t {
                                  if (e != 0 && !cleared) {
                                    cleared = true;
                                    return e & 0xFFFFFFFF00000000ull;
                                  }
                                  return e;
                                })),
            "pack file: the object table points out of bounds");
}

TEST(ForgedPack, ConsumersThatAreNotTheUnitsInputsAreRefused) {
  std::string bytes = valid_pack();
  const SectionSpan span = sections(bytes).at(consumers);
  ASSERT_EQ(read32(bytes, span.offset), 0u);
  write32(bytes, span.offset, 1);  // in range: once a crash in knuth
  EXPECT_EQ(error_of(bytes), "pack file: the consumers in the index are not the units that take each object");
}

TEST(ForgedPack, ReservedHeaderBytesMustBeZero) {
  std::string bytes = valid_pack();
  bytes[56] = 1;  // the header's reserved bytes are 40..63
  EXPECT_EQ(error_of(bytes), "pack file: its header's reserved bits are not zero");
}

TEST(ForgedPack, ACommentThatWouldReadAsAFoonLineIsRefused) {
  // Section 13: the header comments' bytes, "# Source:..." in the valid pack. Written out
  // as text, "O Source:..." would read back as an object line.
  std::string bytes = valid_pack();
  const SectionSpan span = sections(bytes).at(13);
  ASSERT_EQ(bytes[span.offset], '#');
  bytes[span.offset] = 'O';
  EXPECT_EQ(error_of(bytes),
            "pack file: it holds the comment \"O Source:\thttps://example.org/tea\": it does not start with '#', so it "
            "would read as a FOON line");
}

TEST(ForgedPack, AnIndexWithoutItsLoweredLabelsIsRefused) {
  // Section 20 dropped from the table (its id made one no reader knows): the lowered
  // labels the search reads were once read out of bounds.
  std::string bytes = valid_pack();
  const std::uint32_t count = read32(bytes, 12);
  for (std::uint32_t i = 0; i < count; ++i) {
    if (read32(bytes, 64 + 24 * i) == 20) write32(bytes, 64 + 24 * i, 200);
  }
  EXPECT_EQ(error_of(bytes), "pack file: the index lacks its lowered labels");
}

TEST(ForgedPack, AMergeTallyThatDoesNotAddUpIsRefused) {
  // Fewer units read than the pack holds (a merge writes no unit it did not read).
  const std::string valid = valid_pack();
  ReadResult read = read_pack(FileBytes::from_string(valid), "tea.foonpack", ObjectModel::assignment);
  ASSERT_GT(read.foon.unit_count(), 1u);
  read.foon.merge_tally = MergeTally{1, 1, 0, 0};
  std::string bytes;
  write_pack(read.foon, [&](std::string_view piece) { bytes += piece; });
  EXPECT_EQ(error_of(bytes), "pack file: the merge tally does not add up");
}

/// The valid pack with a label census: `change` may forge it first.
template <class Change>
std::string with_census(Change change) {
  ReadResult read = read_pack(FileBytes::from_string(valid_pack()), "tea.foonpack", ObjectModel::assignment);
  const auto last = static_cast<LabelId>(read.foon.labels().size() - 1);
  LabelCensusCounts census{{{VocabularyKind::object, 0, 3, 7, last, 1}, {VocabularyKind::state, last, 1, 9, 0, 0}},
                           {last},
                           {std::uint64_t{last} << 32}};
  change(census, last);
  read.foon.label_census = census;
  std::string bytes;
  write_pack(read.foon, [&](std::string_view piece) { bytes += piece; });
  return bytes;
}

TEST(ForgedPack, ALabelCensusIsReadBackOrRefused) {
  const auto read_census = [](const std::string& bytes) {
    return read_pack(FileBytes::from_string(bytes), "tea.foonpack", ObjectModel::assignment).foon.label_census;
  };
  const auto valid = read_census(with_census([](LabelCensusCounts&, LabelId) {}));
  ASSERT_TRUE(valid);
  EXPECT_EQ(valid->counts.size(), 2u);
  EXPECT_EQ(valid->counts[0].uses, 3u);
  EXPECT_EQ(error_of(with_census([](LabelCensusCounts& c, LabelId last) { c.counts[1].label = last + 1; })),
            "pack file: a label census count is out of bounds");
  EXPECT_EQ(
      error_of(with_census([](LabelCensusCounts& c, LabelId) { c.counts[0].kind = static_cast<VocabularyKind>(3); })),
      "pack file: a label census count is out of bounds");
  EXPECT_EQ(error_of(with_census([](LabelCensusCounts& c, LabelId) { c.counts[1].uses = 0; })),
            "pack file: a label census count is out of bounds");
  EXPECT_EQ(error_of(with_census([](LabelCensusCounts& c, LabelId) { std::swap(c.counts[0], c.counts[1]); })),
            "pack file: the label census counts are not in order");
  EXPECT_EQ(error_of(with_census([](LabelCensusCounts& c, LabelId) { c.counts[0].node_file_count = 2; })),
            "pack file: the label census's files do not add up");
  EXPECT_EQ(error_of(with_census([](LabelCensusCounts& c, LabelId last) { c.node_files[0] = last + 1; })),
            "pack file: a label census file is out of bounds");
  EXPECT_EQ(error_of(with_census([](LabelCensusCounts& c, LabelId last) { c.states_of[0] |= last + 1; })),
            "pack file: a label census state is out of bounds");
  EXPECT_EQ(error_of(with_census([](LabelCensusCounts& c, LabelId) { c.states_of.push_back(c.states_of[0]); })),
            "pack file: the label census states are not in order");
  // One of its three sections left out.
  std::string bytes = with_census([](LabelCensusCounts&, LabelId) {});
  const std::uint32_t count = read32(bytes, 12);
  for (std::uint32_t i = 0; i < count; ++i) {
    if (read32(bytes, 64 + 24 * i) == 41) write32(bytes, 64 + 24 * i, 201);
  }
  EXPECT_EQ(error_of(bytes), "pack file: the label census is not whole (sections 40, 41 and 42 go together)");
}

TEST(ForgedPack, EveryInRangeChangeOfTheIndexIsRefusedOrSafe) {
  // Each 32-bit word of each index section set to each value from 0 to a little past the
  // largest in range: whatever reads must survive every search.
  const std::string valid = valid_pack();
  std::size_t refused = 0, read = 0;
  for (std::uint32_t section = 20; section <= consumers; ++section) {
    const SectionSpan span = sections(valid).at(section);
    const std::size_t words = span.count * span.element_size / 4;
    for (std::size_t word = 0; word < words; ++word) {
      for (std::uint32_t value = 0; value < 12; ++value) {
        std::string bytes = valid;
        if (read32(bytes, span.offset + 4 * word) == value) continue;
        write32(bytes, span.offset + 4 * word, value);
        seal_pack(bytes);
        const ReadResult pack = read_pack(FileBytes::from_string(bytes), "forged.foonpack", ObjectModel::assignment);
        if (!pack.diagnostics.empty()) {
          ++refused;
          continue;
        }
        ++read;
        use_every_way(pack.foon);
      }
    }
  }
  EXPECT_GT(refused, 500u);
  EXPECT_GT(read, 0u);  // changes that keep the index what it was (a lowered label, say) read
}

/// Pages of this process in memory now (from /proc/self/statm).
std::size_t resident_bytes() {
  std::size_t size = 0, resident = 0;
  std::ifstream("/proc/self/statm") >> size >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

TEST(ForgedPack, ASparsePackLargerThanItsHeaderSaysIsRefusedBeforeItIsRead) {
  // 2 GiB of holes after a small pack: once mapped and read whole before its size was
  // checked (seconds, and 2 GiB in memory).
  const std::string path =
      (std::filesystem::temp_directory_path() / ("sparse-" + std::to_string(::getpid()) + ".foonpack")).string();
  const std::string pack = valid_pack();
  std::ofstream(path, std::ios::binary) << pack;
  std::filesystem::resize_file(path, std::uintmax_t{2} << 30);
  const std::size_t before = resident_bytes();
  const ReadResult read = read_file(path, ObjectModel::assignment);
  const std::size_t grown = resident_bytes() - before;
  std::filesystem::remove(path);
  ASSERT_EQ(read.diagnostics.size(), 1u);
  EXPECT_EQ(read.diagnostics[0].message, "pack file: truncated or extended: the header says " +
                                             std::to_string(pack.size()) + " bytes, the file has 2147483648");
  EXPECT_LT(grown, std::size_t{64} << 20);
}

}  // namespace
}  // namespace foon::forgery
