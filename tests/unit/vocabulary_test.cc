#include "foon/formats/vocabulary.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
