// The judgement of two labels as one, by meaning (WordNet) and by spelling: the clear
// cases of the lab's data, both ways.

#include "foon/merge/label_judgement.h"

#include <gtest/gtest.h>

#include "foon/meaning/label_meaning.h"
#include "foon/meaning/wordnet.h"

namespace foon::merge {
namespace {

using LabelKind = VocabularyKind;

/// The reason two labels are judged one ("misspelling", ...), or "different".
std::string verdict(const std::string& a, const std::string& b, LabelKind kind = LabelKind::object,
                    std::size_t a_uses = 1, std::size_t b_uses = 20, bool by_meaning = true) {
  const auto judgement = judge_labels({a, a_uses}, {b, b_uses}, kind, by_meaning);
  return judgement ? same_because_name(judgement->reason) : "different";
}

// One label typed in two Unicode forms is one, by meaning or not; the evidence names the
// code points, since the two look alike, and the one not in NFC is the variant.
TEST(LabelJudgementOfForms, TwoFormsOfOneTextAreOneLabel) {
  for (const bool by_meaning : {false, true}) {
    EXPECT_EQ(verdict("cafe\xCC\x81", "caf\xC3\xA9", LabelKind::object, 1, 20, by_meaning), "normal form");
    EXPECT_EQ(verdict("\xE2\x84\xAB", "\xC3\x85", LabelKind::state, 1, 20, by_meaning), "normal form");
    EXPECT_EQ(verdict("\xE1\x84\x80\xE1\x85\xA1 bowl", "\xEA\xB0\x80 bowl", LabelKind::object, 1, 20, by_meaning),
              "normal form");
  }
  const auto judgement = judge_labels({"caf\xC3\xA9", 30}, {"cafe\xCC\x81", 1}, LabelKind::object, false);
  ASSERT_TRUE(judgement);
  EXPECT_EQ(judgement->evidence,
            "the first has U+0065 U+0301 where the second has U+00E9, the same in Unicode's normal form C");
  EXPECT_EQ(judgement->first_is_variant, false);  // the composed one is kept, though rarer or not
}

class LabelJudgement : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(WordNet::instance().available()) << WordNet::instance().missing_note(); }
};

TEST_F(LabelJudgement, AMisspellingIsNoWordOfItsKind) {
  EXPECT_EQ(verdict("baking try", "baking tray"), "misspelling");
  EXPECT_EQ(verdict("choocolate", "chocolate"), "misspelling");
  EXPECT_EQ(verdict("scrapper", "scraper"), "misspelling");   // a scrapper is a fighter, no kitchen noun
  EXPECT_EQ(verdict("cinammon", "cinnamon"), "misspelling");  // two letters moved
  EXPECT_EQ(verdict("choppped", "chopped", LabelKind::state), "misspelling");
  EXPECT_EQ(verdict("uncook", "uncooked", LabelKind::state), "misspelling");
}

TEST_F(LabelJudgement, TwoWordsAreNotMisspellingsOfEachOther) {
  EXPECT_EQ(verdict("batter", "butter"), "different");
  EXPECT_EQ(verdict("cutter", "butter"), "different");
  EXPECT_EQ(verdict("stem", "item"), "different");
  EXPECT_EQ(verdict("green leaf", "green bean"), "different");
  EXPECT_EQ(verdict("vegetable mix", "vegetable oil"), "different");
  EXPECT_EQ(verdict("tuna paste", "tuna patty"), "different");
  EXPECT_EQ(verdict("loaf", "leaf", LabelKind::state), "different");
  EXPECT_EQ(verdict("broil", "boil", LabelKind::motion), "different");
  EXPECT_EQ(verdict("shave", "shape", LabelKind::motion), "different");
  EXPECT_EQ(verdict("unpeeled", "peeled", LabelKind::state), "different");  // opposites
  EXPECT_EQ(verdict("scrapper", "wrapper"), "different");                   // a changed letter is two
}

TEST_F(LabelJudgement, InflectionsShareABaseFormAndAForm) {
  EXPECT_EQ(verdict("ribs", "rib"), "inflection");
  EXPECT_EQ(verdict("sesame seeds", "sesame seed"), "inflection");
  EXPECT_EQ(verdict("leaves", "leaf", LabelKind::state), "inflection");
  EXPECT_EQ(verdict("contain", "contains", LabelKind::state), "inflection");
  EXPECT_EQ(verdict("sauted", "sauteed", LabelKind::state), "inflection");
  EXPECT_EQ(verdict("boiling", "boiled", LabelKind::state), "different");
  EXPECT_EQ(verdict("skin", "skinned", LabelKind::state), "different");
  // A bare state and a participle are one when said of one object.
  const std::vector<std::string> butter = {"butter"}, salmon = {"salmon"}, both = {"butter", "salmon"};
  auto said_of = [](const std::vector<std::string>& a, const std::vector<std::string>& b) {
    const auto judgement = judge_labels({"cube", 7, &a}, {"cubed", 33, &b}, LabelKind::state, true);
    return judgement ? judgement->evidence : "different";
  };
  EXPECT_EQ(said_of(butter, both), "both are forms of 'cube' said of 'butter'");
  EXPECT_EQ(said_of(butter, salmon), "different");
}

TEST_F(LabelJudgement, SynonymsShareAKitchenSenseAsAnotherNameOfIt) {
  EXPECT_EQ(verdict("cilantro", "coriander"), "synonym");
  EXPECT_EQ(verdict("frying pan", "skillet"), "synonym");
  EXPECT_EQ(verdict("scallion", "green onion"), "synonym");
  EXPECT_EQ(verdict("spring onion", "scallion"), "synonym");
  EXPECT_EQ(verdict("chicken broth", "chicken stock"), "synonym");
  EXPECT_EQ(verdict("can", "tin can"), "synonym");
  const auto judgement = judge_labels({"cilantro", 1}, {"coriander", 2}, LabelKind::object, true);
  ASSERT_TRUE(judgement);
  EXPECT_EQ(judgement->evidence, "one sense in WordNet (noun.food: coriander, chinese parsley, cilantro)");
}

TEST_F(LabelJudgement, NoSynonymsBySlangByAnotherSenseOrByHypernym) {
  EXPECT_EQ(verdict("bread", "dough"), "different");  // only the slang "money"
  EXPECT_EQ(verdict("can", "pot"), "different");      // only "toilet"
  EXPECT_EQ(verdict("cake", "patty"), "different");   // "cake" heads its own sense
  EXPECT_EQ(verdict("biscuit", "cookie"), "different");
  EXPECT_EQ(verdict("jalapeno", "chili pepper"), "different");  // a kind of chili pepper
  EXPECT_EQ(verdict("olive oil", "vegetable oil"), "different");
  EXPECT_EQ(verdict("black pepper", "white pepper"), "different");     // one plant, two spices
  EXPECT_EQ(verdict("blend", "mix", LabelKind::motion), "different");  // no synonyms among motions
}

TEST_F(LabelJudgement, SpacingNeedsNoWordNet) {
  EXPECT_EQ(verdict("table spoon", "tablespoon"), "spacing");
  EXPECT_EQ(verdict("hash brown", "hash-brown", LabelKind::object, 1, 1, false), "spacing");
}

TEST_F(LabelJudgement, ByMeaningNeedsPlainLabelsAndOtherwiseFallsBackToSpelling) {
  EXPECT_FALSE(wordnet_can_look_up("Cilantro"));
  EXPECT_FALSE(wordnet_can_look_up("crème fraîche"));
  EXPECT_FALSE(wordnet_can_look_up(std::string(WordNet::longest_word + 1, 'a')));
  EXPECT_TRUE(wordnet_can_look_up("7-up"));
  // "crème brulée" cannot be looked up: spelling alone judges it, with its rarity rule.
  EXPECT_EQ(verdict("crème brulée", "crème brûlée", LabelKind::object, 1, 20), "misspelling");
  EXPECT_EQ(verdict("crème brulée", "crème brûlée", LabelKind::object, 10, 20), "different");
  // Hostile labels are no words, and nothing of them reaches the C library.
  EXPECT_FALSE(is_word("<script>alert(1)</script>", LabelKind::object));
  EXPECT_FALSE(is_word("../../etc/passwd", LabelKind::object));
  EXPECT_FALSE(is_word(std::string(100000, 'x'), LabelKind::object));
  EXPECT_TRUE(base_forms("\"quoted\"", LabelKind::object).empty());
}

TEST(LabelJudgementBySpelling, IsTodaysRule) {
  EXPECT_EQ(verdict("drinking glas", "drinking glass", LabelKind::object, 1, 8, false), "misspelling");
  EXPECT_EQ(verdict("batter", "butter", LabelKind::object, 11, 761, false), "misspelling");
  EXPECT_EQ(verdict("fried", "dried", LabelKind::state, 10, 10, false), "different");
  EXPECT_EQ(verdict("tongs", "tong", LabelKind::object, 1, 1, false), "inflection");
}

}  // namespace
}  // namespace foon::merge
