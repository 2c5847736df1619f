// The PDDL of the course's task trees, read back: in the foon form, the tree's steps in
// execution order reach the goal from the kitchen, and nothing else is in the domain.

#include "../unit/pddl_support.h"
#include "dataset_support.h"
#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/search/pddl.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"

namespace foon::search {
namespace {

using foon::testing::data_dir;

TEST(PddlOnTheCoursesData, EachOptimalTreesDomainIsItsStepsAndTheyReachTheGoal) {
  REQUIRE_DATASET();
  const std::string folder = data_dir() + "/foon-assignment/";
  const ReadResult read = read_file(folder + "FOON.txt", ObjectModel::assignment);
  std::vector<Diagnostic> diagnostics;
  const auto kitchen = read_object_list(folder + "kitchen.json", diagnostics);
  const auto goals = read_object_list(folder + "goal_nodes.json", diagnostics);
  const auto utensils = read_utensils(folder + "utensils.txt", diagnostics);
  const Problem problem(read.foon, kitchen, utensils, {});
  std::size_t trees = 0;
  for (const auto& goal_object : goals) {
    const std::size_t goal = *read.foon.find_object(goal_object);
    const auto tree = find_task_tree(problem, goal, Method::optimal);
    if (tree.outcome != SearchResult::Outcome::found) continue;  // whipped cream
    const auto order = check_tree(problem, goal, tree.units).execution_order;
    const Pddl pddl = write_pddl(problem, goal, order, PddlForm::foon, goal_object.label);
    const auto task = foon::testing::read_pddl(pddl.domain, pddl.problem);
    ASSERT_EQ(task.actions.size(), order.size());
    std::set<std::string> state(task.init.begin(), task.init.end());
    for (std::size_t i = 0; i < order.size(); ++i) {
      const auto& action = task.actions[i];
      EXPECT_EQ(action.name, "functional_unit_" + std::to_string(order[i]));
      for (const auto& atom : action.pre) EXPECT_TRUE(state.count(atom)) << goal_object.label << ": " << atom;
      EXPECT_TRUE(action.del.empty());
      state.insert(action.add.begin(), action.add.end());
    }
    ASSERT_EQ(task.goal.size(), 1u);
    EXPECT_TRUE(state.count(task.goal[0])) << goal_object.label;
    // The init holds the goal only when the tree is empty.
    EXPECT_EQ(std::count(task.init.begin(), task.init.end(), task.goal[0]), order.empty() ? 1 : 0);
    ++trees;
  }
  EXPECT_EQ(trees, 4u);
}

}  // namespace
}  // namespace foon::search
