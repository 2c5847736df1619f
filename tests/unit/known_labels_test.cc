// What an annotation's labels are checked against (foon/annotation/known_labels.h): the
// labels near a new one, as a slip of the keys.

#include "foon/annotation/known_labels.h"

#include <gtest/gtest.h>

#include <string>

#include "foon/annotation/annotation.h"

namespace foon::annotate {
namespace {

using Nearest = std::vector<std::pair<std::string, std::size_t>>;

TEST(KnownLabels, OneSlipOfTheKeysInAShortLabelAndTwoFromADozenLettersOn) {
  KnownLabels known;
  known.add(VocabularyKind::object, "mixing bowl", "other.yaml", 4);
  known.add(VocabularyKind::object, "sweet potato fries", "other.yaml", 2);
  known.add(VocabularyKind::state, "contains", "other.yaml", 3);
  EXPECT_EQ(known.nearest(VocabularyKind::state, "contians", "mine.yaml", 3), (Nearest{{"contains", 3}}));
  EXPECT_EQ(known.nearest(VocabularyKind::object, "mixing bowel", "mine.yaml", 3), (Nearest{{"mixing bowl", 4}}));
  EXPECT_EQ(known.nearest(VocabularyKind::object, "mixin bowel", "mine.yaml", 3), Nearest{});  // two, in 11 letters
  EXPECT_EQ(known.nearest(VocabularyKind::object, "swete potato frie", "mine.yaml", 3),
            (Nearest{{"sweet potato fries", 2}}));
  EXPECT_EQ(known.nearest(VocabularyKind::object, "swete potato fr", "mine.yaml", 3), Nearest{});  // three
}

TEST(KnownLabels, ALongLabelIsNotNearAnotherWordAndItsOwnUsesDoNotCount) {
  KnownLabels known;
  const std::string label = "sweet potato, peeled and cut into thin matchsticks for the fries";
  known.add(VocabularyKind::object, label, "other.yaml");
  // Three edits in 64 letters: another label, however long (the limit stays at two).
  EXPECT_EQ(known.nearest(VocabularyKind::object, "sweet tomato, peeled and cut into thin matchsticks for the frie",
                          "mine.yaml", 3),
            Nearest{});
  EXPECT_EQ(known.nearest(VocabularyKind::object, label + "s", "mine.yaml", 3), (Nearest{{label, 1}}));
  EXPECT_EQ(known.nearest(VocabularyKind::object, label + "s", KnownLabels::file_key("other.yaml"), 3), Nearest{});
}

std::string annotation_of(const std::string& id, const std::string& bowl) {
  return "video:\n  id: " + id +
         "\n  source: clip.webm\nunits:\n  - motion: pour\n    inputs:\n      - object: milk\n"
         "      - object: " +
         bowl + "\n    outputs:\n      - object: " + bowl + "\n        states: [{contains: [milk]}]\n";
}

TEST(KnownLabels, AnotherFileOfTheSameVideoDoesNotVouchForItsLabels) {
  KnownLabels known;
  for (const auto& [file, id, bowl] : {std::tuple{"pancakes.yaml", "pancakes", "mixing bowel"},
                                       std::tuple{"pancakes.orig.yaml", "pancakes", "mixing bowel"},
                                       std::tuple{"salad.yaml", "salad", "mixing bowl"}}) {
    const auto read = read_annotation(annotation_of(id, bowl), file);
    ASSERT_TRUE(read.annotation) << file;
    known.add_annotation(*read.annotation, file);
  }
  const std::string mine = KnownLabels::file_key("pancakes.yaml");
  EXPECT_EQ(known.uses_besides(VocabularyKind::object, "mixing bowel", mine), 0u);  // only the copy uses it
  EXPECT_EQ(known.nearest(VocabularyKind::object, "mixing bowel", mine, 3), (Nearest{{"mixing bowl", 2}}));
  EXPECT_EQ(known.uses_besides(VocabularyKind::object, "mixing bowel", KnownLabels::file_key("salad.yaml")), 4u);
}

}  // namespace
}  // namespace foon::annotate
