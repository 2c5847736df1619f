#include "foon/formats/vocabulary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "foon/formats/formats.h"
#include "foon/merge/vocabulary_schema.h"

namespace foon {
namespace {

std::string temporary_folder(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / ("foon-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder.string();
}

TEST(Vocabulary, AssignKeepsGivenIdsAndNumbersNewLabelsAfterTheLargest) {
  Vocabulary vocabulary;
  ASSERT_TRUE(vocabulary.add(VocabularyKind::object, {10, "bowl", "bowl.n.01"}));
  EXPECT_FALSE(vocabulary.add(VocabularyKind::object, {10, "cup", ""}));
  EXPECT_EQ(vocabulary.assign(VocabularyKind::object, "bowl"), 10);
  EXPECT_EQ(vocabulary.assign(VocabularyKind::object, "cup"), 11);
  EXPECT_EQ(vocabulary.assign(VocabularyKind::state, "empty"), 0);
}

TEST(Vocabulary, WritesAndReadsTheThreeIndexFiles) {
  const std::string folder = temporary_folder("vocabulary");
  Vocabulary vocabulary;
  vocabulary.add(VocabularyKind::object, {3, "bowl", "bowl.n.01"});
  vocabulary.add(VocabularyKind::motion, {1, "pour", "transfer"});
  vocabulary.assign(VocabularyKind::state, "empty");
  vocabulary.write_folder(folder);
  std::ifstream objects(folder + "/FOON-object_index.txt");
  std::string line;
  std::getline(objects, line);
  EXPECT_EQ(line, "3\tbowl\tbowl.n.01");
  std::vector<Diagnostic> diagnostics;
  const Vocabulary again = Vocabulary::read_folder(folder, diagnostics);
  EXPECT_TRUE(diagnostics.empty());
  EXPECT_EQ(again.id_of(VocabularyKind::motion, "pour"), 1);
  EXPECT_EQ(again.entry_with_id(VocabularyKind::motion, 1)->extra, "transfer");
  EXPECT_EQ(again.id_of(VocabularyKind::state, "empty"), 0);
}

TEST(Vocabulary, ReportsBadLinesAndTakenIds) {
  const std::string folder = temporary_folder("vocabulary-bad");
  std::ofstream(folder + "/FOON-state_index.txt") << "// states\n0\tempty\nx\tfull\n0\tclean\n1\tempty\n";
  std::ofstream(folder + "/FOON-object_index.txt");  // empty tables: an index folder holds all three
  std::ofstream(folder + "/FOON-motion_index.txt");
  std::vector<Diagnostic> diagnostics;
  Vocabulary::read_folder(folder, diagnostics);
  std::vector<std::string> lines;
  for (const auto& d : diagnostics) lines.push_back(format_diagnostic("test", d));
  const std::string path = folder + "/FOON-state_index.txt";
  EXPECT_EQ(lines, (std::vector<std::string>{
                       "test: error: " + path + ":3:1: expected 'id<TAB>label', with a whole number as the id",
                       "test: warning: " + path + ":4:1: id 0 is given to 'empty' already; 'clean' is ignored",
                       "test: warning: " + path + ":5:3: 'empty' has id 0 already; id 1 is ignored",
                   }));
}

}  // namespace
}  // namespace foon

namespace foon {
namespace {

// The state words an editor offers in flow lists come from files anyone may write: a word
// that would change the list's meaning is left out, and the snippet syntax is escaped.
TEST(VocabularySchema, OffersOnlyPlainStateWordsAsSnippetsEscaped) {
  const std::string text =
      "O\tegg\t1\nS\tplain\nS\t${1:evil}\nS\t$0gone\nS\t12\nS\t.inf\nS\tNull\nS\tchef's\nS\tx:y\nS\tback\\slash\nS\ta, "
      "b\nS\t#hash\nS\ttrue\nS\t-dash\nS\tx: y\n"
      "S\ton\t[plate]\nS\tcontains\t{salt}\nM\tcrack\nO\tegg\t0\nS\tcracked\nS\ton\n//\n";
  const auto read = read_text(text, "hostile.txt");
  const auto schema = nlohmann::json::parse(merge::vocabulary_schema(read.foon, "a test"));
  std::vector<std::pair<std::string, std::string>> snippets;
  for (const auto& snippet : schema["definitions"]["state_words"]["defaultSnippets"])
    snippets.emplace_back(snippet["label"], snippet["bodyText"]);
  EXPECT_EQ(snippets, (std::vector<std::pair<std::string, std::string>>{{"$0gone", "\\$0gone"},
                                                                        {"back\\slash", "back\\\\slash"},
                                                                        {"chef's", "chef's"},
                                                                        {"cracked", "cracked"},
                                                                        {"plain", "plain"},
                                                                        {"x:y", "x:y"}}));
  // The enum lists every word alone, but not "on", written with a related object too, nor
  // "contains", with its ingredients.
  const auto words = schema["definitions"]["state"]["anyOf"][0]["enum"];
  EXPECT_EQ(words.size(), 15U) << words.dump();
  EXPECT_EQ(std::count(words.begin(), words.end(), "on"), 0);
  EXPECT_EQ(std::count(words.begin(), words.end(), "contains"), 0);
}

}  // namespace
}  // namespace foon
