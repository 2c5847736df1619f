#include "foon/formats/pack/pack.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "foon/formats/formats.h"
#include "foon/formats/writers.h"
#include "foon/search/search.h"
#include "test_support.h"

namespace foon {
namespace {

constexpr const char* tea =
    "# Source:\thttps://example.org/tea\n//\n"
    "O1\twater\t0\nS2\tcold\nS3\tin\t[kettle]\nO4\tstove\t0\nS5\ton\nM6\tboil*\t0:01\t0:05\trobot\t0.5\n"
    "O1\twater\t0\t!\nS7\thot\nS3\tin\t[kettle]\n//\n"
    "# a comment before the second unit\n"
    "O1\twater\t0\nS7\thot\nS3\tin\t[kettle]\nO8\tcup\t1\nS9\tcontains\t{tea bag, sugar}\nM10\tpour\t<Assumed>\n"
    "O11\ttea\t0\nS12\tbrewed\nS3\tin\t[cup]\nS13\ton\t[saucer]\n//\n"
    "# the end\n";

/// The FOON as a pack (its index built first, if it was built here by hand).
std::string pack_of(Foon foon) {
  foon.build_index();
  std::string bytes;
  write_pack(foon, [&](std::string_view piece) { bytes += piece; });
  return bytes;
}

ReadResult unpack(std::string bytes, ObjectModel model = ObjectModel::level3) {
  return read_pack(FileBytes::from_string(std::move(bytes)), "t.foonpack", model);
}

TEST(Pack, TextToPackToTextIsByteIdenticalInEveryDialect) {
  const ReadResult read = read_text(tea, "tea.txt");
  ASSERT_TRUE(read.diagnostics.empty());
  const ReadResult again = unpack(pack_of(read.foon));
  ASSERT_TRUE(again.diagnostics.empty()) << again.diagnostics[0].message;
  EXPECT_EQ(again.format, Format::pack);
  for (const Format format : {Format::lab, Format::idless, Format::assignment, Format::json, Format::json_lab}) {
    EXPECT_EQ(write_foon(again.foon, format), write_foon(read.foon, format)) << format_name(format);
  }
  EXPECT_EQ(write_foon(again.foon, Format::lab), tea);
  // The sources come back too (JSON writes them).
  EXPECT_EQ(again.foon.unit(1).sources.at(0).file, "tea.txt");
  EXPECT_EQ(again.foon.unit(1).sources.at(0).line, 14u);
}

TEST(Pack, AMergedFoonKeepsEverySourceOfAUnit) {
  Foon foon;
  FunctionalUnit unit = read_text(tea, "tea.txt").foon.unit(0);
  foon.add_unit(unit);
  DemonstrationRecord seen;
  seen.video = foon.intern("https://example.org/other.mp4");
  seen.times[0] = foon.intern("1:05");
  seen.times[1] = foon.intern("1:20");
  seen.time_count = 2;
  foon.add_source(0, {foon.intern("other.txt"), foon.intern("other"), 7}, seen);
  const ReadResult again = unpack(pack_of(foon));
  ASSERT_EQ(again.foon.unit(0).sources.size(), 2u);
  EXPECT_EQ(again.foon.unit(0).sources[0], unit.sources[0]);
  const Provenance expected{"other.txt", 7, "other", "https://example.org/other.mp4", {"1:05", "1:20"}};
  EXPECT_EQ(again.foon.unit(0).sources[1], expected);
}

TEST(Pack, AnOlderPackWithoutDemonstrationsSaysWhatItsStoreKnows) {
  Foon foon;
  foon.add_unit(read_text(tea, "tea.txt").foon.unit(0));
  foon.add_source(0, {foon.intern("other.txt"), foon.intern("other"), 7}, {});
  std::string bytes = pack_of(foon);
  // A pack written before demonstrations were kept: its table has no such section (here,
  // the section's id changed to one no reader knows).
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 12, 4);
  bool found = false;
  for (std::uint32_t i = 0; i < count; ++i) {
    std::uint32_t id = 0;
    std::memcpy(&id, bytes.data() + 64 + i * 24, 4);
    if (id != 18) continue;
    const std::uint32_t unknown = 200;
    std::memcpy(bytes.data() + 64 + i * 24, &unknown, 4);
    found = true;
  }
  ASSERT_TRUE(found);
  seal_pack(bytes);
  const ReadResult older = unpack(bytes);
  ASSERT_TRUE(older.diagnostics.empty());
  // The first source, the unit's own times; the other, none known; no video either.
  const std::vector<Provenance> expected{{"tea.txt", 3, "tea", "", {"0:01", "0:05"}}, {"other.txt", 7, "other"}};
  EXPECT_EQ(older.foon.unit(0).sources, expected);
  // Added to, it keeps them so.
  Foon grown = older.foon;
  grown.add_unit(read_text(tea, "tea.txt").foon.unit(1));
  grown.build_index();
  EXPECT_EQ(grown.unit(0).sources, expected);
  EXPECT_EQ(grown.unit(1).sources.at(0).time_fields, std::vector<std::string>{"<Assumed>"});
}

TEST(Pack, TheIndexIsUsedAsStoredInItsModelAndMadeAgainInAnother) {
  const ReadResult read = read_text(tea, "tea.txt", ObjectModel::assignment);
  const std::string bytes = pack_of(read.foon);
  for (const ObjectModel model : {ObjectModel::assignment, ObjectModel::level3, ObjectModel::level1}) {
    const ReadResult fresh = read_text(tea, "tea.txt", model);
    const ReadResult packed = unpack(bytes, model);
    ASSERT_EQ(packed.foon.object_count(), fresh.foon.object_count()) << object_model_name(model);
    for (std::size_t object = 0; object < fresh.foon.object_count(); ++object) {
      EXPECT_EQ(to_vector(packed.foon.producers(object)), to_vector(fresh.foon.producers(object)));
      EXPECT_EQ(to_vector(packed.foon.consumers(object)), to_vector(fresh.foon.consumers(object)));
    }
    EXPECT_EQ(write_dot(packed.foon), write_dot(fresh.foon));
  }
  const ReadResult packed = unpack(bytes, ObjectModel::assignment);
  const AssignmentObject hot_water{"water", {"hot"}, {}, "kettle"};
  ASSERT_TRUE(packed.foon.find_object(hot_water));
  EXPECT_EQ(packed.foon.find_object(hot_water), read.foon.find_object(hot_water));
  // "on [saucer]" is the tea's last relation: its container in the assignment's model.
  EXPECT_TRUE(packed.foon.find_object(AssignmentObject{"tea", {"brewed"}, {}, "saucer"}));
  EXPECT_FALSE(packed.foon.find_object(AssignmentObject{"tea", {"brewed"}, {}, "cup"}));
}

TEST(Pack, AFoonFromAPackCanBeAddedTo) {
  const ReadResult read = read_text(tea, "tea.txt");
  ReadResult packed = unpack(pack_of(read.foon));
  const FunctionalUnit first = packed.foon.unit(0);
  packed.foon.add_unit(first);
  EXPECT_EQ(packed.foon.unit_count(), 3u);
  EXPECT_EQ(packed.foon.node_count(), read.foon.node_count());  // its nodes were there already
  EXPECT_EQ(packed.foon.unit(2).motion.label, "boil");
}

TEST(Pack, AnEmptyFoonPacks) {
  const ReadResult again = unpack(pack_of(Foon()));
  EXPECT_TRUE(again.diagnostics.empty());
  EXPECT_EQ(again.foon.unit_count(), 0u);
  EXPECT_EQ(again.foon.object_count(), 0u);
}

TEST(Pack, EveryDamageIsAnErrorAndNothingIsKept) {
  const std::string valid = pack_of(read_text(tea, "tea.txt").foon);
  const auto error_of = [&](std::string bytes) {
    const ReadResult result = unpack(std::move(bytes));
    EXPECT_EQ(result.foon.unit_count(), 0u);
    return result.diagnostics.size() == 1 && result.diagnostics[0].severity == Severity::error
               ? result.diagnostics[0].message
               : std::string("(no single error)");
  };
  EXPECT_EQ(error_of(valid.substr(0, 10)), "pack file: truncated: 10 bytes, shorter than its header");
  EXPECT_EQ(error_of(valid.substr(0, valid.size() - 8)), "pack file: truncated or extended: the header says " +
                                                             std::to_string(valid.size()) + " bytes, the file has " +
                                                             std::to_string(valid.size() - 8));
  // Any single flipped bit behind the header is seen by the checksum.
  for (std::size_t at = 64; at < valid.size(); at += 37) {
    std::string flipped = valid;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x04);
    EXPECT_EQ(error_of(flipped), "pack file: corrupted: its checksum does not match its content") << at;
  }
  // Behind a valid checksum, every index is checked: each 4-byte word of the body set to
  // a huge number gives an error or (where the word is not an index) a pack that reads.
  std::size_t refused = 0;
  for (std::size_t at = 64; at + 4 <= valid.size(); at += 4) {
    std::string hostile = valid;
    const std::uint32_t huge = 0x7FFFFFF0u;
    std::memcpy(hostile.data() + at, &huge, sizeof huge);
    seal_pack(hostile);
    const ReadResult result = unpack(hostile);
    if (count_errors(result.diagnostics) > 0) {
      ++refused;
      EXPECT_EQ(result.foon.unit_count(), 0u);
    } else {
      (void)write_foon(result.foon, Format::lab);  // what reads, writes (under the sanitizers too)
      (void)result.foon.object_count();
    }
  }
  EXPECT_GT(refused, 100u);
}

// What the pack fuzzer found (fuzz/regressions/pack/): each, sealed, either is refused or
// reads, writes back as a pack, and reads again as the same FOON.
TEST(Pack, TheFuzzersFindingsReadBackOrAreRefused) {
  std::size_t cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FOON_FUZZ_REGRESSIONS "/pack")) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    seal_pack(bytes);
    const ReadResult first = unpack(bytes, ObjectModel::assignment);
    ++cases;
    if (count_errors(first.diagnostics) > 0) continue;
    const ReadResult second = unpack(pack_of(first.foon), ObjectModel::assignment);
    EXPECT_EQ(count_errors(second.diagnostics), 0u) << entry.path() << ": " << second.diagnostics.at(0).message;
    EXPECT_EQ(write_foon(second.foon, Format::json), write_foon(first.foon, Format::json)) << entry.path();
  }
  EXPECT_EQ(cases, 5u);
}

TEST(Pack, AMergeWithUnusedNodesPacksAndReadsBack) {
  // The second unit is a duplicate of the first but for a flag: its node is stored, and no
  // unit uses it.
  Foon foon;
  foon.add_unit(read_text("O\tpot\t0\nM\tstir\t<Assumed>\nO\tpot\t0\n//\n", "a.txt").foon.unit(0));
  NodeDraft unused;
  unused.node.label = foon.intern("pot");
  unused.node.motion_flag = 1;
  foon.intern_node(unused);
  const ReadResult again = unpack(pack_of(foon));
  EXPECT_TRUE(again.diagnostics.empty());
  EXPECT_EQ(again.foon.node_count(), 2u);
}

TEST(Pack, IsRecognisedByItsMagicBytesWhereverAFoonIsRead) {
  EXPECT_TRUE(is_pack(pack_of(Foon())));
  EXPECT_FALSE(is_pack(tea));
  EXPECT_EQ(parse_format("pack"), Format::pack);
}

}  // namespace
}  // namespace foon
