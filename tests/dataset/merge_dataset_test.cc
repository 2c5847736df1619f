// Merging the public data: the counts the lab and the course report, nothing lost.

#include <map>
#include <set>

#include "dataset_support.h"
#include "foon/formats/formats.h"
#include "foon/formats/writers.h"
#include "foon/merge/merge.h"
#include "tests/support/string_keys.h"

namespace foon::merge {
namespace {

using foon::testing::data_dir;
using foon::testing::files_in;

const char* revised_txt = "foon-lab/task-tree-generation/subgraphs/TXT";
const char* revised_json = "foon-lab/task-tree-generation/subgraphs/JSON";
const char* lab_with_ids = "foon-lab/foon_api-FOON-111";

std::multiset<std::string> keys_of(const Foon& foon, ObjectModel model) {
  std::multiset<std::string> keys;
  for (const auto& unit : foon.all_units()) keys.insert(reference::unit_key(unit, model));
  return keys;
}

std::set<std::string> distinct(const std::multiset<std::string>& keys) {
  return {keys.begin(), keys.end()};
}

MergeResult merge(const std::vector<std::string>& files, ObjectModel model, bool normalise = true,
                  const LabelRules& rules = {}) {
  MergeOptions options;
  options.model = model;
  options.normalise = normalise;
  options.rules = rules;
  return merge_files(files, options);
}

std::size_t common_units(const Foon& a, const Foon& b) {
  const auto in_a = distinct(keys_of(a, ObjectModel::assignment));
  std::size_t common = 0;
  for (const auto& key : distinct(keys_of(b, ObjectModel::assignment))) common += in_a.count(key);
  return common;
}

TEST(MergePublicData, TheRevisedSubgraphsGiveTheUnitCountsOfTheLab) {
  REQUIRE_DATASET();
  const auto files = files_in(revised_txt, ".txt");
  ASSERT_EQ(files.size(), 111u);
  const MergeResult assignment = merge(files, ObjectModel::assignment);
  // The lab's 2,376, and one more: 0032's second motion line, where a '//' is missing, is
  // read as a unit of its own, while the lab keeps only that motion.
  EXPECT_EQ(assignment.stats.units_read, 2488u);
  EXPECT_EQ(assignment.foon.unit_count(), 2377u);
  EXPECT_EQ(count_errors(assignment.diagnostics), 0u);
  const MergeResult level3 = merge(files, ObjectModel::level3);
  EXPECT_EQ(level3.foon.unit_count(), 2382u);
  EXPECT_EQ(level3.stats.duplicates_removed, 2488u - 2382u);
}

TEST(MergePublicData, NothingIsLostAndNothingInvented) {
  REQUIRE_DATASET();
  const auto files = files_in(revised_txt, ".txt");
  const MergeResult merged = merge(files, ObjectModel::level3, /*normalise=*/false);
  std::set<std::string> inputs;
  std::size_t sources = 0;
  for (const auto& file : files) {
    for (const auto& key : keys_of(read_file(file).foon, ObjectModel::level3)) inputs.insert(key);
  }
  for (const auto& unit : merged.foon.all_units()) sources += unit.sources.size();
  EXPECT_EQ(distinct(keys_of(merged.foon, ObjectModel::level3)), inputs);
  EXPECT_EQ(sources, 2488u);  // every unit read is one source of a unit written
}

// FOON-FORMATS.md says the JSON and TXT versions differ in 112 units; under the
// assignment model, file by file, in either direction and also position by position, they
// differ in 28.
TEST(MergePublicData, TheJsonSubgraphsGiveTheSameCountButDifferInContent) {
  REQUIRE_DATASET();
  const auto json_files = files_in(revised_json, ".json");
  ASSERT_EQ(json_files.size(), 111u);
  EXPECT_EQ(merge(json_files, ObjectModel::assignment).foon.unit_count(), 2376u);
  // File by file, the units of a TXT subgraph that its JSON version does not hold.
  const auto txt_files = files_in(revised_txt, ".txt");
  std::size_t differing = 0;
  for (std::size_t i = 0; i < txt_files.size(); ++i) {
    const auto json_keys = keys_of(read_file(json_files[i]).foon, ObjectModel::assignment);
    for (const auto& key : keys_of(read_file(txt_files[i]).foon, ObjectModel::assignment))
      differing += !json_keys.count(key);
  }
  EXPECT_EQ(differing, 29u);  // 0032's two motions among them
}

TEST(MergePublicData, TheLabIdsAreConsistentOnceTheStarIsAFlag) {
  REQUIRE_DATASET();
  const MergeResult merged = merge(files_in(lab_with_ids, ".txt"), ObjectModel::level3);
  for (const auto& d : merged.diagnostics) {
    EXPECT_EQ(d.message.find(" id "), std::string::npos) << format_diagnostic("merge", d);
    EXPECT_EQ(d.message.find("has id"), std::string::npos) << format_diagnostic("merge", d);
  }
}

TEST(MergePublicData, TheAssignmentFoonDiffersFromTheMergedSubgraphsByTheLabsRenames) {
  REQUIRE_DATASET();
  const auto files = files_in(revised_txt, ".txt");
  const std::vector<std::string> assignment = {data_dir() + "/foon-assignment/FOON.txt"};
  // As written: 2,238 units in common.
  const MergeResult merged = merge(files, ObjectModel::assignment, /*normalise=*/false);
  const MergeResult course = merge(assignment, ObjectModel::assignment, /*normalise=*/false);
  EXPECT_EQ(common_units(merged.foon, course.foon), 2238u);
  // The 14 renames, applied to both sides, account for 126 of the 138 others.
  std::vector<Diagnostic> diagnostics;
  const LabelRules renames = read_label_rules(foon::testing::test_data("lab-renames.yaml"), diagnostics);
  ASSERT_TRUE(diagnostics.empty());
  ASSERT_EQ(renames.objects.size(), 14u);
  const MergeResult merged_renamed = merge(files, ObjectModel::assignment, false, renames);
  const MergeResult course_renamed = merge(assignment, ObjectModel::assignment, false, renames);
  EXPECT_EQ(common_units(merged_renamed.foon, course_renamed.foon), 2364u);
  // What remains: 12 units on each side, the lab's other edits (among them "ribs" → "rib"
  // in 8 of them, which the lab did not make everywhere), and 0032's motion read as a unit.
  EXPECT_EQ(merged_renamed.foon.unit_count() - 2364u, 13u);
  LabelRules with_ribs = renames;
  with_ribs.objects.emplace("ribs", "rib");
  EXPECT_EQ(common_units(merge(files, ObjectModel::assignment, false, with_ribs).foon,
                         merge(assignment, ObjectModel::assignment, false, with_ribs).foon),
            2372u);
}

TEST(MergePublicData, MergingInReverseOrderGivesTheSameSet) {
  REQUIRE_DATASET();
  auto files = files_in(revised_txt, ".txt");
  const auto forward = distinct(keys_of(merge(files, ObjectModel::level3).foon, ObjectModel::level3));
  std::reverse(files.begin(), files.end());
  EXPECT_EQ(distinct(keys_of(merge(files, ObjectModel::level3).foon, ObjectModel::level3)), forward);
}

TEST(MergePublicData, MergingTwoHalvesThenTheResultsGivesTheSameSet) {
  REQUIRE_DATASET();
  const auto files = files_in(revised_txt, ".txt");
  const std::vector<std::string> first(files.begin(), files.begin() + 55), second(files.begin() + 55, files.end());
  const MergeResult flat = merge(files, ObjectModel::level3);
  const Foon left = read_text(write_foon(merge(first, ObjectModel::level3).foon, Format::idless), "left.txt").foon;
  const Foon right = read_text(write_foon(merge(second, ObjectModel::level3).foon, Format::idless), "right.txt").foon;
  const MergeResult halves = merge_foons({&left, &right}, {"left.txt", "right.txt"}, {});
  EXPECT_EQ(distinct(keys_of(halves.foon, ObjectModel::level3)), distinct(keys_of(flat.foon, ObjectModel::level3)));
  EXPECT_EQ(write_foon(halves.foon, Format::idless), write_foon(flat.foon, Format::idless));
}

}  // namespace
}  // namespace foon::merge
