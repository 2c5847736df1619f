// Every FOON file of the public data reads without an error, and writes back as it was.

#include <fstream>
#include <sstream>

#include "dataset_support.h"
#include "foon/formats/detail/plain_object_list.h"
#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/formats/pack/pack.h"
#include "foon/formats/writers.h"

namespace foon {
namespace {

using testing::data_dir;
using testing::files_in;
using testing::read_bytes;

std::vector<std::string> every_foon_file() {
  std::vector<std::string> files;
  auto add = [&](const std::string& folder, const std::string& extension) {
    const auto more = files_in(folder, extension);
    files.insert(files.end(), more.begin(), more.end());
  };
  add("foon-lab/foon_api-FOON-111", ".txt");
  add("foon-lab/foon_to_pddl-examples", ".txt");
  add("foon-lab/task-tree-generation/subgraphs/TXT", ".txt");
  add("foon-lab/task-tree-generation/subgraphs/JSON", ".json");
  add("foon-assignment/expected-bfs", ".txt");
  for (const char* file : {"foon-lab/task-tree-generation/universal_FOON.txt", "foon-lab/task-tree-generation/FOON.txt",
                           "foon-assignment/FOON.txt"}) {
    files.push_back(data_dir() + "/" + file);
  }
  return files;
}

TEST(PublicData, EveryFoonFileReadsWithoutAnError) {
  REQUIRE_DATASET();
  const auto files = every_foon_file();
  EXPECT_EQ(files.size(), 343u);
  std::size_t warnings = 0;
  for (const auto& file : files) {
    const ReadResult result = read_file(file);
    for (const auto& d : result.diagnostics) {
      EXPECT_NE(d.severity, Severity::error) << format_diagnostic("read", d);
    }
    warnings += count_warnings(result.diagnostics);
    EXPECT_FALSE(result.foon.unit_count() == 0) << file;
  }
  // The quirks of the data, each read and warned about: see ReadText.IncompleteUnitsAreWarnedAbout;
  // and 6 empty related objects or ingredients ("on\t[]" in 0005, trailing commas in 0071), not kept.
  EXPECT_EQ(warnings, 20u);
}

TEST(PublicData, TheDialectOfEachFolderIsDetected) {
  REQUIRE_DATASET();
  EXPECT_EQ(read_file(files_in("foon-lab/foon_api-FOON-111", ".txt")[0]).format, Format::lab);
  EXPECT_EQ(read_file(files_in("foon-lab/task-tree-generation/subgraphs/TXT", ".txt")[0]).format, Format::idless);
  EXPECT_EQ(read_file(files_in("foon-lab/task-tree-generation/subgraphs/JSON", ".json")[0]).format, Format::json_lab);
  EXPECT_EQ(read_file(data_dir() + "/foon-assignment/FOON.txt").format, Format::assignment);
  EXPECT_EQ(read_file(data_dir() + "/foon-lab/task-tree-generation/universal_FOON.txt").format, Format::lab);
  // The lab's later merge keeps the composite marker: not quite the assignment's layout.
  EXPECT_EQ(read_file(data_dir() + "/foon-lab/task-tree-generation/FOON.txt").format, Format::idless);
}

TEST(PublicData, EveryFileWrittenInItsOwnDialectReadsBackAsTheSameGraph) {
  REQUIRE_DATASET();
  for (const auto& file : every_foon_file()) {
    const ReadResult first = read_file(file);
    const std::string written = write_foon(first.foon, first.format);
    const ReadResult second = first.format == Format::json_lab ? read_json(written, file) : read_text(written, file);
    ASSERT_EQ(second.foon.unit_count(), first.foon.unit_count()) << file;
    EXPECT_EQ(second.format, first.format) << file;
    EXPECT_EQ(second.foon.header_comments, first.foon.header_comments) << file;
    EXPECT_EQ(second.foon.object_count(), first.foon.object_count()) << file;
    for (std::size_t i = 0; i < first.foon.unit_count(); ++i) {
      ASSERT_TRUE(second.foon.unit(i).same_content(first.foon.unit(i))) << file << " unit " << i;
    }
  }
}

// The pack keeps everything: every public FOON file, packed and written in its own
// dialect, gives the bytes the text itself writes (and, as the test after the next shows,
// those are the file's own bytes for all but the malformed few).
TEST(PublicData, EveryFileThroughAPackWritesTheSameBytes) {
  REQUIRE_DATASET();
  for (const auto& file : every_foon_file()) {
    const ReadResult first = read_file(file);
    std::string packed;
    write_pack(first.foon, [&](std::string_view piece) { packed += piece; });
    const ReadResult again = read_pack(FileBytes::from_string(packed), file, ObjectModel::level3);
    ASSERT_TRUE(again.diagnostics.empty()) << file;
    EXPECT_EQ(write_foon(again.foon, first.format), write_foon(first.foon, first.format)) << file;
    EXPECT_EQ(write_foon(again.foon, Format::json), write_foon(first.foon, Format::json)) << file;
    EXPECT_EQ(again.foon.object_count(), first.foon.object_count()) << file;
  }
}

TEST(PublicData, TheAssignmentFoonWritesBackByteForByte) {
  REQUIRE_DATASET();
  const std::string path = data_dir() + "/foon-assignment/FOON.txt";
  const ReadResult result = read_file(path);
  EXPECT_EQ(result.foon.unit_count(), 2376u);
  EXPECT_EQ(result.foon.object_count(), 4305u);  // distinct under level 3 = the assignment's count here
  EXPECT_TRUE(write_foon(result.foon, Format::assignment) == read_bytes(path));
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// FOON.txt is the lab's universal FOON with the placeholder ids and the '*' removed, and
// one more edit that SOURCE.md does not mention: 16 object lines "highball glas" became
// "highball glass".
TEST(PublicData, TheLabsUniversalFoonWrittenInTheAssignmentDialectIsTheAssignmentFoon) {
  REQUIRE_DATASET();
  const ReadResult universal = read_file(data_dir() + "/foon-lab/task-tree-generation/universal_FOON.txt");
  const auto written = lines_of(write_foon(universal.foon, Format::assignment));
  const auto course = lines_of(read_bytes(data_dir() + "/foon-assignment/FOON.txt"));
  ASSERT_EQ(written.size(), course.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < written.size(); ++i) {
    if (written[i] == course[i]) continue;
    ++differing;
    EXPECT_EQ(written[i], "O\thighball glas") << "line " << i + 1;
    EXPECT_EQ(course[i], "O\thighball glass") << "line " << i + 1;
  }
  EXPECT_EQ(differing, 16u);
}

TEST(PublicData, TheAssignmentFoonHasTheCoursesObjectCount) {
  REQUIRE_DATASET();
  const ReadResult result = read_file(data_dir() + "/foon-assignment/FOON.txt", ObjectModel::assignment);
  EXPECT_EQ(result.foon.object_count(), 4305u);
}

TEST(PublicData, TheLabFilesWithIdsHoldTheirCountedUnits) {
  REQUIRE_DATASET();
  std::size_t units = 0;
  for (const auto& file : files_in("foon-lab/foon_api-FOON-111", ".txt")) units += read_file(file).foon.unit_count();
  EXPECT_EQ(units, 2337u);
}

/// The names of the files of a folder that do not write back byte for byte.
std::vector<std::string> files_not_written_back(const std::string& folder, bool crlf) {
  std::vector<std::string> differing;
  WriteOptions options;
  options.crlf = crlf;
  for (const auto& path : files_in(folder, ".txt")) {
    const ReadResult result = read_file(path);
    if (write_foon(result.foon, result.format, options) != read_bytes(path)) {
      differing.push_back(path.substr(path.find_last_of('/') + 1));
    }
  }
  return differing;
}

// Only the files with a malformed unit (see EveryFoonFileReadsWithoutAnError), a doubled
// "//" (0014), a trailing tab (0064) or an empty related object or ingredient, which is not
// kept (0005, 0071), differ.
TEST(PublicData, TheSubgraphFilesWriteBackByteForByte) {
  REQUIRE_DATASET();
  EXPECT_EQ(
      files_not_written_back("foon-lab/foon_api-FOON-111", /*crlf=*/true),
      (std::vector<std::string>{"0005-chipotle-bean_sandwich.txt", "0014-grilled_shrimp.txt", "0071-banana_pudding.txt",
                                "0083-pastel-fried_savory_pastry.txt", "ACT-0054-lentil_kofta-2.txt"}));
  EXPECT_EQ(files_not_written_back("foon-lab/task-tree-generation/subgraphs/TXT", /*crlf=*/false),
            (std::vector<std::string>{"0032-cheeseburger.txt", "0064-goat_cheese_frittata-mahalo.txt",
                                      "0083-pastel-fried_savory_pastry.txt", "ACT-0054-lentil_kofta-2.txt"}));
}

// The course's kitchen and goals take the fast path, and it gives what the full reader
// (the same text read as YAML, which never takes it) gives.
TEST(ReadAssignment, TheKitchensFastPathGivesWhatTheFullReaderGives) {
  REQUIRE_DATASET();
  for (const char* name : {"kitchen.json", "goal_nodes.json"}) {
    SCOPED_TRACE(name);
    const std::string text = read_bytes(data_dir() + "/foon-assignment/" + name);
    const auto plain = detail::read_plain_object_list(text, false);
    ASSERT_TRUE(plain) << "the course's file is plain JSON";
    std::vector<Diagnostic> diagnostics;
    const auto in_full = read_object_list_text(text, "k.yaml", true, diagnostics);
    ASSERT_TRUE(diagnostics.empty());
    ASSERT_EQ(plain->size(), in_full.size());
    for (std::size_t i = 0; i < in_full.size(); ++i) EXPECT_EQ((*plain)[i].object, in_full[i]) << i;
  }
}

}  // namespace
}  // namespace foon
