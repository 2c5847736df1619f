// Substitutes in retrieval: which kitchen labels may stand for a needed one, and a salad
// made with another oil, renamed through the whole tree and the goal.

#include "foon/query/substitutes.h"

#include <gtest/gtest.h>

#include "foon/formats/formats.h"
#include "foon/meaning/wordnet.h"

namespace foon::retrieve {
namespace {

std::vector<std::string> used(const std::vector<Substitution>& substitutions, Relation relation) {
  std::vector<std::string> labels;
  for (const auto& s : substitutions) {
    if (s.relation == relation) labels.push_back(s.used);
  }
  return labels;
}

class Substitutes : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(WordNet::instance().available()) << WordNet::instance().missing_note(); }
};

TEST_F(Substitutes, ASynonymTheHypernymOrASiblingAndNothingFurther) {
  const std::set<std::string> kitchen = {"skillet",    "vegetable oil", "sesame oil", "canola oil",
                                         "edible fat", "butter",        "tomato",     "oil"};
  EXPECT_EQ(used(substitutes_for("frying pan", kitchen), Relation::synonym), std::vector<std::string>{"skillet"});
  const auto for_olive_oil = substitutes_for("olive oil", kitchen);
  EXPECT_EQ(used(for_olive_oil, Relation::hypernym), (std::vector<std::string>{"oil", "vegetable oil"}));
  EXPECT_EQ(used(for_olive_oil, Relation::sibling), (std::vector<std::string>{"canola oil", "sesame oil"}));
  // "edible fat" is two steps up, butter another branch, a tomato no oil at all.
  EXPECT_EQ(for_olive_oil.size(), 4u);
  // Best first: the hypernyms before the siblings.
  EXPECT_EQ(for_olive_oil.front().relation, Relation::hypernym);
  EXPECT_EQ(for_olive_oil.back().relation, Relation::sibling);
}

TEST_F(Substitutes, NoneForALabelWithoutAKitchenSenseOrAKitchenWithoutAnyOfItsKind) {
  EXPECT_TRUE(substitutes_for("olive oil", {"tomato", "knife"}).empty());
  EXPECT_TRUE(substitutes_for("<script>alert(1)</script>", {"skillet", "<script>"}).empty());
  EXPECT_TRUE(substitutes_for("olive oil", {"<b>vegetable oil</b>", "../vegetable oil", "Vegetable Oil"}).empty());
}

// A greek salad of the shape of the course's, small: oil poured from its bottle into the
// bowl of tomatoes, then mixed.
constexpr const char* salad =
    "O\tbottle\t0\nS\tcontains\t{olive oil}\nO\tolive oil\t0\nS\tliquid\nS\tin\t[bottle]\nO\tbowl\t0\n"
    "S\tcontains\t{tomato}\nM\tpour\t<Assumed>\nO\tbowl\t0\nS\tcontains\t{tomato,olive oil}\nO\tolive oil\t0\n"
    "S\tliquid\nS\tin\t[bowl]\n//\n"
    "O\tbowl\t0\nS\tcontains\t{tomato,olive oil}\nO\tspoon\t0\nM\tmix\t<Assumed>\nO\tsalad\t0\nS\tmixed\n"
    "S\tcontains\t{tomato,olive oil}\nS\tin\t[bowl]\n//\n";

struct Kitchen {
  Foon foon = read_text(salad, "salad.txt", ObjectModel::assignment).foon;
  std::vector<AssignmentObject> items = {{"bottle", {}, {"vegetable oil"}, {}},
                                         {"vegetable oil", {"liquid"}, {}, "bottle"},
                                         {"bowl", {}, {"tomato"}, {}},
                                         {"spoon", {}, {}, {}}};
  std::set<std::string> utensils;
  std::map<std::string, double> rates;
  search::Problem problem{foon, items, utensils, rates};
  GoalRequest request{{"salad", {"mixed"}, {"tomato", "olive oil"}, "bowl"}, false, "goals.json"};
};

TEST_F(Substitutes, MakeTheSaladWithTheOilTheKitchenHasRenamedEverywhere) {
  const Kitchen kitchen;
  const ResolvedGoal goal = resolve_goal(kitchen.foon, kitchen.request);
  ASSERT_TRUE(goal.object);
  EXPECT_EQ(search::find_task_tree(kitchen.problem, *goal.object, search::Method::optimal).outcome,
            search::SearchResult::Outcome::no_tree);
  EXPECT_EQ(needed_labels(kitchen.problem, *goal.object, {"bottle", "vegetable oil", "bowl", "spoon"}),
            std::vector<std::string>{"olive oil"});
  const SearchInputs inputs{kitchen.items, kitchen.utensils, kitchen.rates};
  const auto tree = search_with_substitutes(kitchen.problem, goal, inputs, search::Method::optimal, {});
  ASSERT_TRUE(tree);
  ASSERT_EQ(tree->world->substitutions.size(), 1u);
  EXPECT_EQ(tree->world->substitutions[0].used, "vegetable oil");
  EXPECT_EQ(tree->world->substitutions[0].relation, Relation::hypernym);
  EXPECT_TRUE(tree->check.executable);
  EXPECT_EQ(tree->result.units.size(), 2u);
  // The goal says so too: a salad that contains vegetable oil.
  const ObjectNode made = tree->world->foon.object(*tree->world->goal.object);
  EXPECT_EQ(to_assignment_object(made), (AssignmentObject{"salad", {"mixed"}, {"tomato", "vegetable oil"}, "bowl"}));
  // Objects, containers and ingredients alike: no olive oil is left anywhere.
  EXPECT_FALSE(tree->world->foon.labels().find("olive oil"));
}

TEST_F(Substitutes, NoTreeWhenTheKitchenHasNothingOfItsKind) {
  Kitchen kitchen;
  kitchen.items = {{"bottle", {}, {"vinegar"}, {}}, {"bowl", {}, {"tomato"}, {}}, {"spoon", {}, {}, {}}};
  const search::Problem problem(kitchen.foon, kitchen.items, kitchen.utensils, kitchen.rates);
  const ResolvedGoal goal = resolve_goal(kitchen.foon, kitchen.request);
  const SearchInputs inputs{kitchen.items, kitchen.utensils, kitchen.rates};
  EXPECT_FALSE(search_with_substitutes(problem, goal, inputs, search::Method::bfs, {}));
}

TEST_F(Substitutes, AGoalNotInTheFoonIsFoundByMeaningAndSaysSo) {
  const Foon foon = read_text(
                        "O\tegg\t0\nM\tfry\t<Assumed>\nO\tomelette\t0\nS\tcooked\n//\n"
                        "O\tlettuce\t0\nM\ttoss\t<Assumed>\nO\tgreek salad\t0\nS\tmixed\n//\n",
                        "t.txt", ObjectModel::assignment)
                        .foon;
  const auto by_label = [&](const std::string& label) {
    return resolve_goal(foon, {{label, {}, {}, {}}, true, "--goal"});
  };
  const ResolvedGoal omelet = by_label("omelet");
  ASSERT_TRUE(omelet.object);
  EXPECT_EQ(foon.object(*omelet.object).label, "omelette");
  EXPECT_EQ(omelet.note, "the goal 'omelet' is not in the FOON; 'omelette', its synonym in WordNet, is used");
  EXPECT_EQ(by_label("greek salads").note,
            "the goal 'greek salads' is not in the FOON; 'greek salad', its singular, is used");
  const ResolvedGoal unknown = by_label("flying saucer");
  EXPECT_FALSE(unknown.object);
  EXPECT_EQ(unknown.note, "");
  EXPECT_EQ(unknown.problem.rfind("the goal 'flying saucer' is not in the FOON; the nearest labels are", 0), 0u);
}

}  // namespace
}  // namespace foon::retrieve
