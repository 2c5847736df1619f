// What an annotation's labels are checked against (foon/annotation/known_labels.h): the
// labels near a new one, as a slip of the keys.

#include "foon/annotation/known_labels.h"

#include <gtest/gtest.h>

#include <string>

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

}  // namespace
}  // namespace foon::annotate
