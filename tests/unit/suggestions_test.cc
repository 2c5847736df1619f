// The draft reconciliation file of --suggest-labels: its exact text, hostile labels and
// file names kept in their place, and read back as the --labels file it claims to be.

#include "foon/merge/suggestions.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace foon::merge {
namespace {

LabelCensus::Pair pair(LabelKind kind, std::string variant, std::string canonical, SameBecause reason,
                       std::size_t variant_uses, std::size_t canonical_uses, std::string file = "a.txt") {
  return {kind,   std::move(variant), std::move(canonical), variant_uses, canonical_uses, file, file, 3, 1,
          reason, "the evidence"};
}

TEST(SuggestionFile, GroupsPairsAndMapsEveryLabelStraightToTheMostUsedWord) {
  const std::vector<LabelCensus::Pair> pairs = {
      pair(LabelKind::object, "green onion", "scallion", SameBecause::synonym, 56, 106),
      pair(LabelKind::object, "spring onion", "green onion", SameBecause::synonym, 17, 56),
      pair(LabelKind::state, "choppped", "chopped", SameBecause::misspelling, 50, 40),
  };
  const auto suggestions = suggestions_of(pairs);
  ASSERT_EQ(suggestions.size(), 3u);
  EXPECT_EQ(suggestions[0].variant, "green onion");
  EXPECT_EQ(suggestions[0].canonical, "scallion");
  EXPECT_EQ(suggestions[1].variant, "spring onion");
  EXPECT_EQ(suggestions[1].canonical, "scallion");  // not chained through "green onion"
  // A misspelling is never the canonical label, however often it is used.
  EXPECT_EQ(suggestions[2].variant, "choppped");
  EXPECT_EQ(suggestions[2].canonical, "chopped");
  EXPECT_EQ(suggestion_file(pairs, 2, true),
            "# A draft reconciliation file, written by foon-merge --suggest-labels over 2 files,\n"
            "# judging labels by meaning (WordNet) and spelling. Each map sends a variant label to its canonical "
            "label.\n"
            "# Review every group: delete the mappings that are wrong, then merge with --labels FILE.\n"
            "objects:\n"
            "  # 'green onion': 56 uses, first at a.txt:1\n"
            "  # 'scallion': 106 uses, first at a.txt:1\n"
            "  # 'spring onion': 17 uses, first at a.txt:3\n"
            "  # synonym: 'green onion' and 'scallion': the evidence\n"
            "  # synonym: 'spring onion' and 'green onion': the evidence\n"
            "  green onion: scallion\n"
            "  spring onion: scallion\n"
            "states:\n"
            "  # 'chopped': 40 uses, first at a.txt:1\n"
            "  # 'choppped': 50 uses, first at a.txt:3\n"
            "  # misspelling: 'choppped' and 'chopped': the evidence\n"
            "  choppped: chopped\n"
            "motions: {}\n");
}

TEST(SuggestionFile, HostileLabelsAndFileNamesStayInTheirPlaceAndReadBack) {
  const std::string script = "<script>alert('x')</script>";
  const std::vector<LabelCensus::Pair> pairs = {
      pair(LabelKind::object, script, "tongs", SameBecause::misspelling, 1, 9, "../evil\nobjects: {}.txt"),
      pair(LabelKind::object, "yes", "no: # not a comment", SameBecause::spacing, 1, 2),
      pair(LabelKind::motion, "say \"hi\"", "pick-and-place", SameBecause::inflection, 1, 2),
      pair(LabelKind::state, std::string(1100, 'a') + " b", std::string(1100, 'a') + "b", SameBecause::spacing, 1, 2),
  };
  const std::string text = suggestion_file(pairs, 1, false);
  // The file name's line break cannot start a line of its own.
  EXPECT_NE(text.find("first at ../evil?objects: {}.txt:3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# judging labels by spelling alone (no WordNet)."), std::string::npos);
  const auto path = std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "-suggested.yaml");
  std::ofstream(path) << text;
  std::vector<Diagnostic> diagnostics;
  const LabelRules rules = read_label_rules(path.string(), diagnostics);
  std::filesystem::remove(path);
  ASSERT_TRUE(diagnostics.empty()) << diagnostics.front().message;
  EXPECT_EQ(rules.objects, (std::map<std::string, std::string>{{script, "tongs"}, {"yes", "no: # not a comment"}}));
  EXPECT_EQ(rules.motions, (std::map<std::string, std::string>{{"say \"hi\"", "pick-and-place"}}));
  EXPECT_EQ(rules.states,
            (std::map<std::string, std::string>{{std::string(1100, 'a') + " b", std::string(1100, 'a') + "b"}}));
}

}  // namespace
}  // namespace foon::merge
