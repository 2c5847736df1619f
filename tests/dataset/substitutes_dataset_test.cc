// Substitutes on the course's data: its kitchen without olive oil still makes the greek
// salad, with another oil of the kitchen, and says so; without --substitute, no tree.

#include <algorithm>

#include "dataset_support.h"
#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/meaning/wordnet.h"
#include "foon/query/report.h"
#include "foon/query/substitutes.h"

namespace foon::retrieve {
namespace {

using foon::testing::data_dir;
using search::Method;

struct WithoutOliveOil {
  ReadResult foon = read_file(data_dir() + "/foon-assignment/FOON.txt", ObjectModel::assignment);
  std::vector<AssignmentObject> kitchen, goals;
  std::set<std::string> utensils;
  std::map<std::string, double> rates;
  std::vector<Diagnostic> diagnostics;

  WithoutOliveOil() {
    const std::string folder = data_dir() + "/foon-assignment/";
    kitchen = read_object_list(folder + "kitchen.json", diagnostics);
    goals = read_object_list(folder + "goal_nodes.json", diagnostics);
    utensils = read_utensils(folder + "utensils.txt", diagnostics);
    rates = read_motion_rates(folder + "motion.txt", diagnostics);
    // Every item that is or holds olive oil.
    std::erase_if(kitchen, [](const AssignmentObject& item) {
      return item.label == "olive oil" || std::count(item.ingredients.begin(), item.ingredients.end(), "olive oil") > 0;
    });
  }
  GoalRequest greek_salad() const {
    const auto goal = std::find_if(goals.begin(), goals.end(), [](const auto& g) { return g.label == "greek salad"; });
    return {*goal, false, "goal_nodes.json"};
  }
};

TEST(SubstitutesOnTheCourseData, AKitchenWithoutOliveOilMakesTheGreekSaladWithAnotherOilAndSaysSo) {
  REQUIRE_DATASET();
  ASSERT_TRUE(WordNet::instance().available());
  const WithoutOliveOil data;
  ASSERT_TRUE(data.diagnostics.empty());
  EXPECT_EQ(data.kitchen.size(), 1174u - 15u);
  const search::Problem problem(data.foon.foon, data.kitchen, data.utensils, data.rates);
  const ResolvedGoal goal = resolve_goal(data.foon.foon, data.greek_salad());
  ASSERT_TRUE(goal.object);

  // Without substitutes: no tree, and what is missing, as before.
  Answer plain;
  plain.goal = &goal;
  plain.method = Method::optimal;
  plain.result = search::find_task_tree(problem, *goal.object, Method::optimal);
  EXPECT_EQ(plain.result.outcome, search::SearchResult::Outcome::no_tree);
  EXPECT_EQ(plain.verdict(problem),
            "no tree: the kitchen lacks, and no unit makes, olive oil (liquid, in bottle) (1 in all)");

  // With them, by every method: an executable tree with one oil of the kitchen for olive oil.
  std::set<std::string> kitchen_labels;
  for (const auto& item : data.kitchen) kitchen_labels.insert(item.label);
  const SearchInputs inputs{data.kitchen, data.utensils, data.rates};
  for (const auto method : {Method::bfs, Method::ids, Method::success_rate, Method::fewest_inputs, Method::optimal}) {
    const auto tree = search_with_substitutes(problem, goal, inputs, method, {});
    ASSERT_TRUE(tree) << search::method_info(method).name;
    EXPECT_TRUE(tree->check.executable);
    ASSERT_EQ(tree->world->substitutions.size(), 1u);
    const Substitution& s = tree->world->substitutions[0];
    EXPECT_EQ(s.needed, "olive oil");
    EXPECT_TRUE(kitchen_labels.count(s.used) && s.used.ends_with("oil")) << s.used;
    // The goal contains the oil used, not olive oil.
    const auto made = to_assignment_object(tree->world->foon.object(*tree->world->goal.object));
    EXPECT_TRUE(std::count(made.ingredients.begin(), made.ingredients.end(), s.used));
    EXPECT_FALSE(std::count(made.ingredients.begin(), made.ingredients.end(), "olive oil"));
    if (method != Method::optimal) continue;
    // The fewest steps over every oil tried: vegetable oil, the hypernym, in 24 (olive oil
    // itself takes 25 in the full kitchen).
    EXPECT_EQ(s.used, "vegetable oil");
    EXPECT_EQ(s.relation, Relation::hypernym);
    EXPECT_EQ(tree->result.units.size(), 24u);
    EXPECT_TRUE(tree->result.proved);
    Answer answer;
    answer.goal = &goal;
    answer.method = method;
    answer.result = tree->result;
    answer.check = tree->check;
    answer.substituted = tree->world;
    EXPECT_EQ(answer.verdict(*tree->world->problem),
              "executable, 24 steps, the fewest (proved), with 'vegetable oil' for 'olive oil' (hypernym)");
  }
}

}  // namespace
}  // namespace foon::retrieve
