// Kitchens and goals say every relation a FOON object has, in "states", as annotations
// write them: {"covered": "aluminium foil"}, {"seasoned": ["salt"]}. A malformed one is
// said where it stands.

#include <gtest/gtest.h>

#include "foon/formats/kitchen.h"
#include "test_support.h"

namespace foon {
namespace {

State related(const std::string& label, const std::string& object) {
  return State{.label = label, .related_object = object};
}

State listing(const std::string& label, const std::vector<std::string>& ingredients) {
  return State{.label = label, .ingredients = ingredients};
}

TEST(KitchenRelations, JsonAndYamlReadEveryRelationBesideTheCoursesFields) {
  const AssignmentObject bread{"bread",
                               {"baked"},
                               {"garlic butter"},
                               "baking tray",
                               {related("covered", "Aluminium Foil"), listing("seasoned", {"salt", "black pepper"})}};
  std::vector<Diagnostic> diagnostics;
  const auto json = read_object_list_text(
      R"([{"label": "Bread", "states": ["Baked", {"Covered": "Aluminium Foil"}, {"seasoned ": ["salt", "black pepper"]}],)"
      R"( "ingredients": ["garlic butter"], "container": "baking tray"}])",
      "k.json", false, diagnostics);
  const auto yaml = read_object_list_text(
      "- label: bread\n"
      "  states: [baked, {covered: Aluminium Foil}, {seasoned: [salt, black pepper]}]\n"
      "  ingredients: [garlic butter]\n"
      "  container: baking tray\n",
      "k.yaml", true, diagnostics);
  EXPECT_TRUE(diagnostics.empty()) << testing::messages(diagnostics)[0];
  ASSERT_EQ(json.size(), 1u);
  ASSERT_EQ(yaml.size(), 1u);
  // Words spelled as kitchens spell them, related objects and ingredients as written.
  EXPECT_EQ(json[0], bread);
  EXPECT_EQ(yaml[0], bread);
}

TEST(KitchenRelations, AGoalsFileSaysThemToo) {
  std::vector<Diagnostic> diagnostics;
  const auto goals =
      read_goal_list_text(R"([{"label": "bread", "states": [{"covered": "aluminium foil"}], "any": true}])",
                          "goals.json", false, diagnostics);
  EXPECT_TRUE(diagnostics.empty());
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_TRUE(goals[0].any);
  EXPECT_EQ(goals[0].object.relations, std::vector<State>{related("covered", "aluminium foil")});
  EXPECT_TRUE(goals[0].object.states.empty());
}

TEST(KitchenRelations, AMalformedRelationIsSaidWhereItStands) {
  const struct {
    std::string text;
    bool yaml;
    const char* diagnostic;
  } cases[] = {
      {R"([{"label": "bread", "states": [{"covered": "foil", "on": "tray"}]}])", false,
       "test: error: k:1:32: a relation is a map of one key, not 2: write each relation as a state of its own"},
      {R"([{"label": "bread", "states": [{"covered": 3}]}])", false,
       "test: error: k:1:44: the object of 'covered' must be a string (the related object) or a list of strings (its "
       "ingredients)"},
      {R"([{"label": "bread", "states": [{"seasoned": ["salt", null]}]}])", false,
       "test: error: k:1:45: the object of 'seasoned' must be a string (the related object) or a list of strings (its "
       "ingredients)"},
      {R"([{"label": "bread", "states": [{"covered": " "}]}])", false,
       "test: error: k:1:44: the object of 'covered' must be a word or words, not blank"},
      {R"([{"label": "bread", "states": [{"": "foil"}]}])", false,
       "test: error: k:1:32: a relation must be a word or words, not blank"},
      {R"([{"label": "bread", "states": [{}]}])", false,
       "test: error: k:1:32: a relation is a map of one key, not 0: write each relation as a state of its own"},
      {R"([{"label": "bread", "states": ["baked", 7]}])", false,
       "test: error: k:1:41: a state is a word, or a one-key map of a relation and its object ({\"covered\": "
       "\"aluminium foil\"})"},
      {R"([{"label": "bread", "states": "baked"}])", false,
       "test: error: k:1:31: \"states\" must be a list of states: words, or one-key maps of a relation and its "
       "object"},
      {R"([{"label": "bread", "states": [{"covered": "foil\tsheet"}]}])", false,
       "test: error: k:1:44: the string holds a tab (FOON text cannot hold it)"},
      // YAML: an annotation's long form is not a kitchen's (said at the value); a map at its first key.
      {"- label: bread\n  states: [baked, {covered: {object: foil}}]\n", true,
       "test: error: k:2:29: the object of 'covered' must be a string (the related object) or a list of strings "
       "(its ingredients)"},
      {"- label: bread\n  states:\n    - covered: foil\n      on: tray\n", true,
       "test: error: k:3:7: a relation is a map of one key, not 2: write each relation as a state of its own"},
  };
  for (const auto& c : cases) {
    std::vector<Diagnostic> diagnostics;
    const auto objects = read_object_list_text(c.text, "k", c.yaml, diagnostics);
    EXPECT_TRUE(objects.empty()) << c.text;
    ASSERT_EQ(diagnostics.size(), 1u) << c.text;
    EXPECT_EQ(testing::messages(diagnostics)[0], c.diagnostic) << c.text;
  }
}

TEST(KitchenRelations, EveryMalformedRelationOfAnEntryIsSaidAndTheOthersAreRead) {
  std::vector<Diagnostic> diagnostics;
  const auto objects = read_object_list_text(
      "[{\"label\": \"bread\", \"states\": [{\"covered\": 1},\n {\"on\": []}, {\"in\": {}}]},\n"
      " {\"label\": \"tray\", \"states\": [{\"on\": \"oven rack\"}]}]",
      "k.json", false, diagnostics);
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].relations, std::vector<State>{related("on", "oven rack")});
  EXPECT_EQ(testing::messages(diagnostics),
            (std::vector<std::string>{
                "test: error: k.json:1:44: the object of 'covered' must be a string (the related object) or a list "
                "of strings (its ingredients)",
                "test: error: k.json:2:21: the object of 'in' must be a string (the related object) or a list of "
                "strings (its ingredients)",
            }));
}

}  // namespace
}  // namespace foon
