#include "foon/merge/merge.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "foon/formats/pack/pack.h"
#include "foon/formats/writers.h"
#include "tests/support/string_keys.h"

namespace foon::merge {
namespace {

std::vector<std::string> messages(const std::vector<Diagnostic>& diagnostics, Severity severity) {
  std::vector<std::string> lines;
  for (const auto& d : diagnostics) {
    if (d.severity == severity) lines.push_back(format_diagnostic("test", d));
  }
  return lines;
}

MergeResult merge_texts(const std::vector<std::pair<std::string, std::string>>& files, MergeOptions options = {}) {
  std::vector<Foon> foons;
  std::vector<std::string> names;
  for (const auto& [name, text] : files) {
    foons.push_back(read_text(text, name, options.model).foon);
    names.push_back(name);
  }
  std::vector<const Foon*> pointers;
  for (const auto& foon : foons) pointers.push_back(&foon);
  return merge_foons(pointers, names, options);
}

std::set<std::string> unit_keys(const Foon& foon, ObjectModel model = ObjectModel::level3) {
  std::set<std::string> keys;
  for (const auto& unit : foon.all_units()) keys.insert(reference::unit_key(unit, model));
  return keys;
}

constexpr const char* chop = "O\tonion\t1\nS\twhole\nO\tknife\t0\nM\tchop\t<0:05,0:10>\nO\tonion\t1\nS\tchopped\n//\n";
constexpr const char* chop_again =
    "O\tknife\t1\nO\tonion\t0\nS\twhole\nM\tchop\t<1:05,1:10>\nO\tonion\t0\nS\tchopped\n//\n";
constexpr const char* fry = "O\tonion\t1\nS\tchopped\nO\tpan\t0\nM\tfry\t<Assumed>\nO\tonion\t0\nS\tfried\n//\n";

TEST(MergeSubgraphs, DuplicateUnitsFromTwoVideosCollapseToOne) {
  const MergeResult merged = merge_texts({{"a.txt", chop}, {"b.txt", chop_again}});
  ASSERT_EQ(merged.foon.unit_count(), 1u);
  EXPECT_EQ(merged.stats.units_read, 2u);
  EXPECT_EQ(merged.stats.duplicates_removed, 1u);
  const auto& unit = merged.foon.unit(0);
  EXPECT_EQ(unit.motion.time_fields, std::vector<std::string>{"<0:05,0:10>"});  // the first one's
  // Each video's own times are kept with its source: both demonstrations of the unit.
  EXPECT_EQ(unit.sources,
            (std::vector<Provenance>{{"a.txt", 1, "a", "", {"<0:05,0:10>"}}, {"b.txt", 1, "b", "", {"<1:05,1:10>"}}}));
}

TEST(MergeSubgraphs, UnitsKeepTheOrderOfTheirFirstAppearance) {
  const MergeResult merged = merge_texts({{"a.txt", fry}, {"b.txt", std::string(chop) + fry}});
  ASSERT_EQ(merged.foon.unit_count(), 2u);
  EXPECT_EQ(merged.foon.unit(0).motion.label, "fry");
  EXPECT_EQ(merged.foon.unit(1).motion.label, "chop");
}

TEST(MergeSubgraphs, IsCommutativeAndAssociativeAsASet) {
  const std::string c = "O\tpot\t0\nM\tboil\t<Assumed>\nO\tpot\t0\nS\thot\n//\n";
  const auto flat = unit_keys(merge_texts({{"a", chop}, {"b", fry}, {"c", c}}).foon);
  EXPECT_EQ(unit_keys(merge_texts({{"c", c}, {"b", fry}, {"a", chop_again}}).foon), flat);
  const std::string left = write_text(merge_texts({{"a", chop}, {"b", fry}}).foon, Format::idless, {});
  const std::string right = write_text(merge_texts({{"b", fry}, {"c", c}}).foon, Format::idless, {});
  EXPECT_EQ(unit_keys(merge_texts({{"left", left}, {"right", right}}).foon), flat);
}

TEST(MergeSubgraphs, TheObjectModelDecidesWhatIsADuplicate) {
  const std::string raw_chop = "O\tonion\t1\nS\traw\nO\tknife\t0\nM\tchop\t<Assumed>\nO\tonion\t1\nS\tchopped\n//\n";
  MergeOptions by_label;
  by_label.model = ObjectModel::level1;
  EXPECT_EQ(merge_texts({{"a", chop}, {"b", raw_chop}}).foon.unit_count(), 2u);
  EXPECT_EQ(merge_texts({{"a", chop}, {"b", raw_chop}}, by_label).foon.unit_count(), 1u);
}

TEST(MergeSubgraphs, NormalisesLabelsAndReportsEachChangeOnce) {
  const std::string shouting =
      "O\tOnion \t1\nS\twhole\nO\tknife\t0\nM\tchop\t<Assumed>\nO\tOnion \t1\nS\tchopped\n//\n";
  const MergeResult merged = merge_texts({{"a.txt", chop}, {"b.txt", shouting}});
  EXPECT_EQ(merged.foon.unit_count(), 1u);
  EXPECT_EQ(messages(merged.diagnostics, Severity::note),
            std::vector<std::string>{"test: note: b.txt:1: object label 'Onion ' normalised to 'onion' (2 times)"});
  EXPECT_EQ(merged.stats.labels_reconciled, 2u);
}

TEST(MergeSubgraphs, ATrailingStarLeftAfterTrimmingBecomesTheCompositeFlag) {
  const MergeResult merged = merge_texts({{"a.txt", "O\tpot\t0\nM\tpour *\t<Assumed>\nO\tpot\t0\n//\n"}});
  EXPECT_EQ(merged.foon.unit(0).motion.label, "pour");
  EXPECT_TRUE(merged.foon.unit(0).motion.composite);
}

TEST(MergeSubgraphs, AReconciliationFileMapsVariantsEverywhereAndDropsStaleIds) {
  MergeOptions options;
  options.rules.objects = {{"tongs", "tong"}};
  options.rules.file = "labels.yaml";
  const std::string a =
      "O1\ttongs\t1\nO2\tbowl\t0\nS3\tcontains\t{tongs}\nM4\tpick\tAssumed\tAssumed\nO1\ttongs\t1\n//\n";
  const MergeResult merged = merge_texts({{"a.txt", a}}, options);
  const auto& unit = merged.foon.unit(0);
  EXPECT_EQ(unit.inputs[0].label, "tong");
  EXPECT_FALSE(unit.inputs[0].id.has_value());
  EXPECT_EQ(unit.inputs[1].states[0].ingredients, std::vector<std::string>{"tong"});
  EXPECT_EQ(messages(merged.diagnostics, Severity::note),
            std::vector<std::string>{
                "test: note: a.txt:1: object label 'tongs' reconciled (labels.yaml) to 'tong' (3 times)"});
}

TEST(MergeSubgraphs, OneIdWithTwoLabelsIsReportedWithBothPlaces) {
  const std::string a = "O7\tbowl\t0\nM1\tpour\tAssumed\tAssumed\nO7\tbowl\t0\n//\n";
  const std::string b = "O5\tcup\t0\nO7\tplate\t0\nM1\tpour\tAssumed\tAssumed\nO5\tcup\t0\n//\n";
  const MergeResult merged = merge_texts({{"a.txt", a}, {"b.txt", b}});
  EXPECT_EQ(messages(merged.diagnostics, Severity::warning),
            std::vector<std::string>{"test: warning: b.txt:2:1: object id 7 is 'plate' here but 'bowl' at a.txt:1"});
}

TEST(MergeSubgraphs, OneLabelWithTwoIdsAndDisagreementsWithTheIndexAreReported) {
  MergeOptions options;
  options.index.add(VocabularyKind::motion, {9, "stir", ""});
  options.index_folder = "index";
  const std::string a = "O7\tbowl\t0\nM1\tpour\tAssumed\tAssumed\nO7\tbowl\t0\n//\n";
  const std::string b = "O8\tbowl\t0\nM9\tpour*\tAssumed\tAssumed\nO8\tbowl\t0\n//\n";
  const MergeResult merged = merge_texts({{"a.txt", a}, {"b.txt", b}}, options);
  EXPECT_EQ(messages(merged.diagnostics, Severity::warning),
            (std::vector<std::string>{
                "test: warning: b.txt:1:1: object 'bowl' has id 8 here but 7 at a.txt:1",
                "test: warning: b.txt:2:1: motion 'pour' has id 9 here but 1 at a.txt:2",
                "test: warning: b.txt:2:1: motion id 9 is 'pour' here but 'stir' in index/FOON-motion_index.txt",
            }));
}

TEST(MergeSubgraphs, ReportsLabelsThatAreProbablyTheSameWordAndWhy) {
  std::string text;
  for (int i = 0; i < 4; ++i) text += "O\tdrinking glass\t0\nM\tfill\t<Assumed>\nO\tdrinking glass\t0\nS\tfull\n//\n";
  text += "O\tdrinking glas\t0\nO\ttongs\t1\nM\tfill\t<Assumed>\nO\tdrinking glas\t0\nS\tfull\nO\ttong\t1\n//\n";
  const std::string tail = "; if so, map one to the other in a reconciliation file (--labels, or --suggest-labels)";
  const std::vector<std::string> by_meaning = {
      "test: warning: a.txt:21: object labels 'drinking glas' (2 uses) and 'drinking glass' (8 uses, first at a.txt:1) "
      "are probably the same (misspelling: 'glas' is not a kitchen noun in WordNet)" +
          tail,
      "test: warning: a.txt:26: object labels 'tong' (1 use) and 'tongs' (1 use, first at a.txt:22) are probably the "
      "same (inflection: one is the plural of the other)" +
          tail};
  EXPECT_EQ(messages(merge_texts({{"a.txt", text}}).diagnostics, Severity::warning), by_meaning);
  MergeOptions spelling;
  spelling.by_meaning = false;
  const std::vector<std::string> by_spelling = {
      "test: warning: a.txt:21: object labels 'drinking glas' (2 uses) and 'drinking glass' (8 uses, first at a.txt:1) "
      "are probably the same (misspelling: one edit apart, and one is used a quarter as often)" +
          tail,
      "test: warning: a.txt:26: object labels 'tong' (1 use) and 'tongs' (1 use, first at a.txt:22) are probably the "
      "same (inflection: one is the plural of the other)" +
          tail};
  EXPECT_EQ(messages(merge_texts({{"a.txt", text}}, spelling).diagnostics, Severity::warning), by_spelling);
}

TEST(MergeSubgraphs, TwoCommonWordsOneLetterApartAreNotReported) {
  std::string text;
  for (int i = 0; i < 3; ++i) text += "O\tbowl\t0\nS\tfried\nM\tfill\t<Assumed>\nO\tbowl\t0\nS\tdried\n//\n";
  EXPECT_TRUE(messages(merge_texts({{"a.txt", text}}).diagnostics, Severity::warning).empty());
  // Two words by meaning, however rare one is: "batter" is no misspelling of "butter".
  text = "O\tbatter\t0\nM\tmix\t<Assumed>\nO\tbutter\t0\n//\n";
  for (int i = 0; i < 5; ++i) text += "O\tbutter\t0\nM\tmelt\t<Assumed>\nO\tbutter\t0\nS\tmelted\n//\n";
  EXPECT_TRUE(messages(merge_texts({{"a.txt", text}}).diagnostics, Severity::warning).empty());
}

TEST(MergeSubgraphs, SynonymsAreReportedUnlessBothNameNodesOfOneFile) {
  const std::string a = "O\tskillet\t1\nO\tegg\t0\nM\tfry\t<Assumed>\nO\tegg\t0\nS\tfried\n//\n";
  const std::string b = "O\tfrying pan\t1\nO\tegg\t0\nM\tfry\t<Assumed>\nO\tegg\t0\nS\tfried\n//\n";
  const auto warnings = messages(merge_texts({{"a.txt", a}, {"b.txt", b}}).diagnostics, Severity::warning);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("object labels 'frying pan' (1 use) and 'skillet' (1 use, first at a.txt:1) are probably "
                             "the same (synonym: one sense in WordNet (noun.artifact: frying pan, frypan, skillet))"),
            std::string::npos)
      << warnings[0];
  // An annotator who wrote both in one video told two things apart.
  EXPECT_TRUE(messages(merge_texts({{"a.txt", a + b}}).diagnostics, Severity::warning).empty());
}

TEST(MergeSubgraphs, VocabularyOfKeepsTheIdsTheInputsCarried) {
  const std::string a = "O7\tbowl\t0\nM3\tpour\tAssumed\tAssumed\nO7\tbowl\t0\nS2\tfull\n//\n";
  const std::string b = "O\tcup\t0\nM\tpour\t<Assumed>\nO\tcup\t0\n//\n";
  const MergeResult merged = merge_texts({{"a.txt", a}, {"b.txt", b}});
  const Vocabulary vocabulary = vocabulary_of(merged, {});
  EXPECT_EQ(vocabulary.id_of(VocabularyKind::object, "bowl"), 7);
  EXPECT_EQ(vocabulary.id_of(VocabularyKind::object, "cup"), 8);
  EXPECT_EQ(vocabulary.id_of(VocabularyKind::motion, "pour"), 3);
  EXPECT_EQ(vocabulary.id_of(VocabularyKind::state, "full"), 2);
}

std::string write_temporary(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(ReadLabelRules, ReadsTheThreeMapsAsText) {
  const auto path = write_temporary(
      "rules.yaml", "objects:\n  Tongs: tong\nstates:\n  on: off\nmotions:\n  pick and place: pick-and-place\n");
  std::vector<Diagnostic> diagnostics;
  const LabelRules rules = read_label_rules(path, diagnostics);
  EXPECT_TRUE(diagnostics.empty());
  EXPECT_EQ(rules.objects.at("tongs"), "tong");
  EXPECT_EQ(rules.states.at("on"), "off");  // not the booleans of YAML 1.1
  EXPECT_EQ(rules.motions.at("pick and place"), "pick-and-place");
}

TEST(ReadLabelRules, ReportsProblemsWithLineAndColumn) {
  const auto path =
      write_temporary("bad-rules.yaml", "objects:\n  tongs: tong\n  tongs: tongs2\n  tong: pincers\nstats:\n  x: y\n");
  std::vector<Diagnostic> diagnostics;
  read_label_rules(path, diagnostics);
  std::vector<std::string> lines;
  for (const auto& d : diagnostics) lines.push_back(format_diagnostic("test", d));
  EXPECT_EQ(lines, (std::vector<std::string>{
                       "test: error: " + path + ":3:3: duplicate key 'tongs' in 'objects'",
                       "test: warning: " + path +
                           ":2:10: 'tong' is itself mapped to 'pincers'; rules are applied once, not in chains",
                       "test: error: " + path + ":5:1: unknown key 'stats'; did you mean 'states'?",
                   }));
}

// A merge of batches judges the labels as one flat merge does: each batch's pack keeps
// the census it counted (every use, duplicates too, and where each label was first used),
// and the merge of the batches adds them up instead of counting its inputs' units again.
TEST(MergeCensus, AMergeOfBatchesWarnsOfLikelyDuplicatesAsAFlatMergeDoes) {
  const char* a =
      "//\nO\tdrinking glass\t0\nM\tfill\nO\tdrinking glass\t0\nS\tfull\n//\n"
      "O\tdrinking glass\t0\nS\tfull\nM\tempty\nO\tdrinking glass\t0\n//\n";
  // A label of a node in the same file as another is another thing: the variant is in a
  // file of its own.
  const char* b = "//\nO\tdrinking glas\t0\nM\tfill\nO\tdrinking glas\t0\nS\tfull\n//\n";
  const ReadResult read_a = read_text(a, "a.txt");
  const ReadResult read_b = read_text(b, "b.txt");
  MergeOptions options;
  options.by_meaning = false;
  const MergeResult flat =
      merge_foons({&read_a.foon, &read_a.foon, &read_b.foon}, {"a.txt", "a2.txt", "b.txt"}, options);
  ASSERT_EQ(flat.likely_duplicates.size(), 1u);
  const std::string expected = format_diagnostic("test", LabelCensus::warning(flat.likely_duplicates[0]));
  EXPECT_EQ(expected,
            "test: warning: b.txt:2: object labels 'drinking glas' (2 uses) and 'drinking glass' (8 uses, first at "
            "a.txt:2) are probably the same (misspelling: one edit apart, and one is used a quarter as often); if so, "
            "map one to the other in a reconciliation file (--labels, or --suggest-labels)");

  const auto packed = [](const Foon& foon) {
    std::string bytes;
    write_pack(foon, [&](std::string_view piece) { bytes += piece; });
    return read_pack(FileBytes::from_string(std::move(bytes)), "batch.foonpack", ObjectModel::level3);
  };
  MergeOptions batch = options;
  batch.find_likely_duplicates = false;  // as the Makefile's batches: counted, not judged
  // Batches {a, a2} and {b}: the first one's units hold each of a's units once.
  const MergeResult batch_1 = merge_foons({&read_a.foon, &read_a.foon}, {"a.txt", "a2.txt"}, batch);
  EXPECT_TRUE(batch_1.likely_duplicates.empty());
  const ReadResult pack_1 = packed(batch_1.foon);
  const ReadResult pack_2 = packed(merge_foons({&read_b.foon}, {"b.txt"}, batch).foon);
  ASSERT_TRUE(pack_1.foon.label_census);
  EXPECT_EQ(pack_1.foon.label_census, batch_1.foon.label_census);
  const MergeResult whole = merge_foons({&pack_1.foon, &pack_2.foon}, {"1.foonpack", "2.foonpack"}, options);
  ASSERT_EQ(whole.likely_duplicates.size(), 1u);
  EXPECT_EQ(format_diagnostic("test", LabelCensus::warning(whole.likely_duplicates[0])), expected);

  // A pack without a census (an older one) is counted from its units, each once: its
  // merge removed a2.txt's units as duplicates, so 'drinking glass' has 4 uses there, not
  // 8, against 2: too many for a misspelling judged by spelling alone.
  Foon older = pack_1.foon;
  older.label_census.reset();
  const ReadResult older_pack = packed(older);
  const MergeResult counted = merge_foons({&older_pack.foon, &pack_2.foon}, {"1.foonpack", "2.foonpack"}, options);
  EXPECT_TRUE(counted.likely_duplicates.empty());
}

}  // namespace
}  // namespace foon::merge

namespace foon::merge {
namespace {

// A merge of merges counts the whole run: each pack brings the tally of the merge that
// made it, so that batches merged give a flat merge's counts (but for files read).
TEST(MergeTally, AMergeOfBatchesCountsWhatTheBatchesRead) {
  const char* a = "//\nO\tegg\t0\nS\twhole\nM\tcrack\nO\tegg\t0\nS\tcracked\n//\n";
  const char* b =
      "//\nO\tegg\t0\nS\twhole\nM\tcrack\nO\tegg\t0\nS\tcracked\n//\nO\tEgg "
      "\t0\nS\tcracked\nM\twhisk\nO\tegg\t0\nS\tbeaten\n//\n";
  const ReadResult read_a = read_text(a, "a.txt");
  const ReadResult read_b = read_text(b, "b.txt");
  const MergeResult flat = merge_foons({&read_a.foon, &read_b.foon, &read_a.foon}, {"a.txt", "b.txt", "a2.txt"}, {});
  EXPECT_EQ(flat.stats.subgraphs, 3u);
  EXPECT_EQ(flat.stats.units_read, 4u);
  EXPECT_EQ(flat.stats.duplicates_removed, 2u);
  EXPECT_EQ(flat.stats.labels_reconciled, 1u);  // "Egg " normalised
  ASSERT_TRUE(flat.foon.merge_tally);

  // Batches {a, b} and {a2}, each through a pack, then merged.
  const auto packed = [](const Foon& foon) {
    std::string bytes;
    write_pack(foon, [&](std::string_view piece) { bytes += piece; });
    return read_pack(FileBytes::from_string(std::move(bytes)), "batch.foonpack", ObjectModel::level3);
  };
  const ReadResult batch_1 = packed(merge_foons({&read_a.foon, &read_b.foon}, {"a.txt", "b.txt"}, {}).foon);
  const ReadResult batch_2 = packed(merge_foons({&read_a.foon}, {"a2.txt"}, {}).foon);
  ASSERT_TRUE(batch_1.diagnostics.empty());
  EXPECT_EQ(batch_1.foon.merge_tally, (MergeTally{2, 3, 1, 1}));
  const MergeResult whole = merge_foons({&batch_1.foon, &batch_2.foon}, {"1.foonpack", "2.foonpack"}, {});
  EXPECT_EQ(whole.stats.files_read, 2u);
  EXPECT_EQ(*whole.foon.merge_tally, *flat.foon.merge_tally);
  EXPECT_EQ(whole.stats.units_read - whole.stats.duplicates_removed, whole.stats.units_written);
}

}  // namespace
}  // namespace foon::merge
