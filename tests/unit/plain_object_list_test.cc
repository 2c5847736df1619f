// The kitchen's fast path (foon/formats/detail/plain_object_list.h) gives what the full
// reader gives, and gives up on everything it does not read, leaving the full reader to
// say what and where.

#include "foon/formats/detail/plain_object_list.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace foon {
namespace {

/// The full reader's entries: the same text read as YAML (every JSON here is YAML too),
/// which never takes the fast path.
std::vector<ListedGoal> in_full(const std::string& text, bool goals) {
  std::vector<Diagnostic> diagnostics;
  auto entries = goals ? read_goal_list_text(text, "k.yaml", true, diagnostics) : [&] {
    std::vector<ListedGoal> listed;
    for (auto& object : read_object_list_text(text, "k.yaml", true, diagnostics))
      listed.push_back({std::move(object), false});
    return listed;
  }();
  EXPECT_TRUE(diagnostics.empty()) << testing::messages(diagnostics)[0];
  return entries;
}

void expect_same(const std::vector<ListedGoal>& a, const std::vector<ListedGoal>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].object, b[i].object) << i;
    EXPECT_EQ(a[i].any, b[i].any) << i;
  }
}

TEST(PlainObjectList, ReadsWhatTheFullReaderReads) {
  const std::string kitchen =
      "[\n {\"label\": \"Knife \", \"states\": [\"Clean\", \"sharp\"]},\r\n\t{\"states\": [], \"label\": \"bowl\","
      " \"ingredients\": [\"Salt\", \"black pepper\"], \"container\": null},\n"
      " {\"label\": \"egg\", \"container\": \"bowl\", \"ingredients\": []}\n]\n";
  const auto plain = detail::read_plain_object_list(kitchen, false);
  ASSERT_TRUE(plain);
  expect_same(*plain, in_full(kitchen, false));
  EXPECT_EQ((*plain)[0].object.label, "knife");  // spelled as kitchens are
  EXPECT_EQ((*plain)[1].object.ingredients, (std::vector<std::string>{"Salt", "black pepper"}));
  const std::string goals = R"([{"label": "omelette", "any": true}, {"any": false, "label": "tea"}])";
  const auto plain_goals = detail::read_plain_object_list(goals, true);
  ASSERT_TRUE(plain_goals);
  expect_same(*plain_goals, in_full(goals, true));
  EXPECT_TRUE((*plain_goals)[0].any);
  EXPECT_TRUE(detail::read_plain_object_list(" [ ] ", false)->empty());
}

TEST(PlainObjectList, GivesUpOnWhatItDoesNotReadAndTheFullReaderSaysWhere) {
  const struct {
    const char* text;
    const char* diagnostic;  // what read_object_list_text says then ("" for nothing)
  } cases[] = {
      {R"([{"label": "sal\u0074"}])", ""},      // an escape: read in full
      {"[{\"label\": \"cr\xc3\xa8me\"}]", ""},  // not ASCII: read in full
      {R"([{"label": "salt", "label": "pepper"}])",
       "test: error: k.json:1:29: key \"label\" is written twice in one object (first on line 1); only one value "
       "can be kept"},
      {R"([{"label": "salt", "colour": "white"}])", "test: error: k.json:1:30: unknown key \"colour\""},
      {R"([{"label": "salt", "any": true}])",
       "test: error: k.json:1:27: unknown key \"any\" (a goals file's, not a kitchen's)"},
      {R"([{"states": ["raw"]}])", "test: error: k.json:1:2: missing \"label\" (a string)"},
      {R"([{"label": 7}])", "test: error: k.json:1:2: missing \"label\" (a string)"},
      {R"([{"label": "salt"},])",
       "test: error: k.json:1:20: invalid JSON: syntax error while parsing value - unexpected ']'; expected '[', "
       "'{', or a literal"},
      {R"([{"label": "salt"}] x)",
       "test: error: k.json:1:21: invalid JSON: syntax error while parsing value - invalid literal; last read: "
       "'\"salt\"}] x'; expected end of input"},
      {R"({"label": "salt"})",
       "test: error: k.json:1:1: expected a list of objects, each {\"label\", \"states\", \"ingredients\", "
       "\"container\"}"},
      {"[{\"label\": \"salt\tfine\"}]", "test: error: k.json:1:"},  // a tab in a string: a JSON error
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    EXPECT_FALSE(detail::read_plain_object_list(c.text, false));
    std::vector<Diagnostic> diagnostics;
    read_object_list_text(c.text, "k.json", false, diagnostics);
    if (std::string(c.diagnostic).empty()) {
      EXPECT_TRUE(diagnostics.empty()) << testing::messages(diagnostics)[0];
    } else {
      ASSERT_EQ(diagnostics.size(), 1U);
      const std::string said = testing::messages(diagnostics)[0];
      EXPECT_EQ(said.substr(0, std::string(c.diagnostic).size()), c.diagnostic);
    }
  }
}

}  // namespace
}  // namespace foon
