// The merger's label suggestions on the lab's 111 revised subgraphs, measured against the
// pairs judged by hand in tests/data/lab-label-pairs.tsv (docs/merging.md gives the figures).

#include <fstream>
#include <map>
#include <set>

#include "dataset_support.h"
#include "foon/meaning/wordnet.h"
#include "foon/merge/merge.h"
#include "foon/merge/suggestions.h"
#include "foon/util/text_util.h"

namespace foon::merge {
namespace {

using foon::testing::data_dir;
using foon::testing::files_in;

using LabelPair = std::tuple<LabelKind, std::string, std::string>;  // the two labels in order

LabelPair pair_of(LabelKind kind, const std::string& a, const std::string& b) {
  return a < b ? LabelPair{kind, a, b} : LabelPair{kind, b, a};
}

/// The judged pairs: pair → true when "same".
std::map<LabelPair, bool> judged_pairs() {
  std::ifstream in(foon::testing::test_data("lab-label-pairs.tsv"));
  std::map<LabelPair, bool> judged;
  std::string line;
  const std::map<std::string, LabelKind> kinds = {
      {"object", LabelKind::object}, {"state", LabelKind::state}, {"motion", LabelKind::motion}};
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto fields = split(line, '\t');
    EXPECT_GE(fields.size(), 4u) << line;
    if (fields.size() < 4) continue;
    EXPECT_TRUE(fields[3] == "same" || fields[3] == "different") << line;
    const bool fresh = judged.emplace(pair_of(kinds.at(fields[0]), fields[1], fields[2]), fields[3] == "same").second;
    EXPECT_TRUE(fresh) << "judged twice: " << line;
  }
  return judged;
}

/// The pairs a suggestion file makes one: every two labels that map to one canonical label,
/// or one to the other.
std::set<LabelPair> pairs_made_one(const std::vector<Suggestion>& suggestions) {
  std::map<std::pair<LabelKind, std::string>, std::vector<std::string>> groups;
  for (const auto& s : suggestions) groups[{s.kind, s.canonical}].push_back(s.variant);
  std::set<LabelPair> pairs;
  for (auto& [key, variants] : groups) {
    variants.push_back(key.second);
    for (std::size_t i = 0; i < variants.size(); ++i) {
      for (std::size_t j = i + 1; j < variants.size(); ++j) pairs.insert(pair_of(key.first, variants[i], variants[j]));
    }
  }
  return pairs;
}

MergeResult merge_revised(const LabelRules& rules = {}) {
  MergeOptions options;
  options.rules = rules;
  return merge_files(files_in("foon-lab/task-tree-generation/subgraphs/TXT", ".txt"), options);
}

TEST(LabelSuggestionsOnTheLabData, AreRightNineTimesInTenAndFindMostOfTheJudgedPairs) {
  REQUIRE_DATASET();
  ASSERT_TRUE(WordNet::instance().available()) << WordNet::instance().missing_note();
  const auto judged = judged_pairs();
  const auto made_one = pairs_made_one(suggestions_of(merge_revised().likely_duplicates));
  std::size_t right = 0, same = 0, found = 0;
  for (const auto& pair : made_one) {
    const auto verdict = judged.find(pair);
    // A pair nobody judged counts as wrong: the list must keep up with the rules.
    EXPECT_NE(verdict, judged.end()) << "not judged: " << std::get<1>(pair) << " / " << std::get<2>(pair);
    if (verdict != judged.end() && verdict->second) ++right;
  }
  for (const auto& [pair, is_same] : judged) {
    if (!is_same) continue;
    ++same;
    found += made_one.count(pair);
  }
  const double precision = static_cast<double>(right) / static_cast<double>(made_one.size());
  const double recall = static_cast<double>(found) / static_cast<double>(same);
  // The figures docs/merging.md reports: 25 of 26 pairs right, 25 of the 29 judged the same.
  EXPECT_EQ(made_one.size(), 26u);
  EXPECT_EQ(right, 25u);
  EXPECT_EQ(same, 29u);
  EXPECT_GE(precision, 0.90);
  EXPECT_GE(recall, 0.85);
}

TEST(LabelSuggestionsOnTheLabData, AdoptedAsTheLabelsFileReconcileExactlyTheSuggestedPairs) {
  REQUIRE_DATASET();
  ASSERT_TRUE(WordNet::instance().available());
  const MergeResult first = merge_revised();
  const auto suggestions = suggestions_of(first.likely_duplicates);
  const std::string path = ::testing::TempDir() + "/suggested-labels.yaml";
  std::ofstream(path) << suggestion_file(first.likely_duplicates, first.stats.files_read, true);
  std::vector<Diagnostic> diagnostics;
  const LabelRules rules = read_label_rules(path, diagnostics);
  ASSERT_TRUE(diagnostics.empty()) << diagnostics.front().message;
  const MergeResult second = merge_revised(rules);
  std::set<std::tuple<std::string, std::string, std::string>> reconciled, suggested;
  for (const auto& d : second.diagnostics) {
    // "object label 'ribs' reconciled (FILE) to 'rib' (36 times)"
    const auto reconciled_at = d.message.find("' reconciled (");
    if (reconciled_at == std::string::npos) continue;
    const auto kind_end = d.message.find(" label '");
    const auto to_at = d.message.find(") to '", reconciled_at) + 6;
    reconciled.emplace(d.message.substr(0, kind_end), d.message.substr(kind_end + 8, reconciled_at - kind_end - 8),
                       d.message.substr(to_at, d.message.find('\'', to_at) - to_at));
  }
  for (const auto& s : suggestions) suggested.emplace(vocabulary_kind_name(s.kind), s.variant, s.canonical);
  EXPECT_EQ(reconciled, suggested);
  EXPECT_TRUE(second.likely_duplicates.empty());
}

}  // namespace
}  // namespace foon::merge
