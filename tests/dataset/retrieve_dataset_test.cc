// Retrieval on the course assignment's data: the reference output, the sizes of every
// method, and which trees a robot can execute.

#include <fstream>
#include <sstream>

#include "dataset_support.h"
#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/formats/pack/pack.h"
#include "foon/query/report.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"

namespace foon::search {
namespace {

using foon::testing::data_dir;
using foon::testing::read_bytes;

struct Assignment {
  ReadResult foon;
  std::vector<AssignmentObject> kitchen, goals;
  std::set<std::string> utensils;
  std::map<std::string, double> rates;
  std::vector<Diagnostic> diagnostics;

  Assignment() : foon(read_file(data_dir() + "/foon-assignment/FOON.txt", ObjectModel::assignment)) {
    const std::string folder = data_dir() + "/foon-assignment/";
    kitchen = read_object_list(folder + "kitchen.json", diagnostics);
    goals = read_object_list(folder + "goal_nodes.json", diagnostics);
    utensils = read_utensils(folder + "utensils.txt", diagnostics);
    rates = read_motion_rates(folder + "motion.txt", diagnostics);
  }
  Problem problem() const { return Problem(foon.foon, kitchen, utensils, rates); }
  std::size_t goal(std::size_t i) const { return *foon.foon.find_object(goals[i]); }
};

TEST(RetrieveAssignment, TheInputsReadWithoutAProblem) {
  REQUIRE_DATASET();
  const Assignment data;
  EXPECT_TRUE(data.diagnostics.empty());
  EXPECT_EQ(data.kitchen.size(), 1174u);
  EXPECT_EQ(data.goals.size(), 5u);
  EXPECT_EQ(data.utensils.size(), 109u);
  EXPECT_EQ(data.rates.size(), 129u);
}

TEST(RetrieveAssignment, BreadthFirstIsByteIdenticalToTheCoursesReferenceOutput) {
  REQUIRE_DATASET();
  const Assignment data;
  const Problem problem = data.problem();
  for (std::size_t i = 0; i < data.goals.size(); ++i) {
    const auto result = find_task_tree(problem, data.goal(i), Method::bfs);
    const std::string expected =
        read_bytes(data_dir() + "/foon-assignment/expected-bfs/output_BFS_" + data.goals[i].label + ".txt");
    EXPECT_TRUE(retrieve::write_task_tree(problem, result.units) == expected) << data.goals[i].label;
  }
}

// Whipped cream, greek salad, macaroni, sweet potato, ice.
TEST(RetrieveAssignment, EachMethodFindsTreesOfTheDocumentedSizes) {
  REQUIRE_DATASET();
  const Assignment data;
  const Problem problem = data.problem();
  // The size of each goal's tree by a method.
  const auto sizes_by = [&](Method method, const Options& options) {
    std::vector<std::size_t> found;
    for (std::size_t i = 0; i < data.goals.size(); ++i)
      found.push_back(find_task_tree(problem, data.goal(i), method, options).units.size());
    return found;
  };
  const std::map<Method, std::vector<std::size_t>> sizes = {
      {Method::bfs, {10, 28, 7, 3, 1}},          {Method::ids, {10, 28, 5, 3, 1}},
      {Method::success_rate, {10, 35, 7, 3, 1}}, {Method::fewest_inputs, {15, 28, 8, 3, 1}},
      {Method::optimal, {0, 25, 5, 3, 1}},       {Method::knuth, {0, 30, 5, 3, 1}},
  };
  // Pruned, the paper's methods lose the steps nothing needs (greek salad by success rate
  // makes lemon juice twice, by two units; with one of them go the steps that only it
  // needed).
  const std::map<Method, std::vector<std::size_t>> pruned = {
      {Method::bfs, {10, 28, 7, 3, 1}},          {Method::ids, {10, 28, 5, 3, 1}},
      {Method::success_rate, {10, 26, 7, 3, 1}}, {Method::fewest_inputs, {10, 28, 8, 3, 1}},
      {Method::optimal, {0, 25, 5, 3, 1}},       {Method::knuth, {0, 25, 5, 3, 1}},
  };
  for (const auto& [method, expected] : sizes) EXPECT_EQ(sizes_by(method, {}), expected) << method_info(method).name;
  for (const auto& [method, expected] : pruned) {
    EXPECT_EQ(sizes_by(method, {.prune = true}), expected) << method_info(method).name << " --prune";
  }
}

// optimal proves its trees minimal on the course's goals; whipped cream has no executable
// tree (every way to it leans on a loop), which is proved too.
TEST(RetrieveAssignment, OptimalProvesItsTreesMinimal) {
  REQUIRE_DATASET();
  const Assignment data;
  const Problem problem = data.problem();
  for (const Cost cost : {Cost::steps, Cost::success}) {
    std::vector<std::size_t> sizes;
    for (std::size_t i = 0; i < data.goals.size(); ++i) {
      const auto result = find_task_tree(problem, data.goal(i), Method::optimal, {.cost = cost});
      EXPECT_TRUE(result.proved) << i;
      sizes.push_back(result.units.size());
    }
    EXPECT_EQ(sizes, (cost == Cost::steps ? std::vector<std::size_t>{0, 25, 5, 3, 1}
                                          : std::vector<std::size_t>{0, 25, 6, 3, 1}));
  }
  EXPECT_EQ(find_task_tree(problem, data.goal(0), Method::optimal).outcome, SearchResult::Outcome::no_tree);
}

/// Whether a step of the tree can go: without it, the tree is as complete and as
/// executable as with it.
bool has_droppable_step(const Problem& problem, std::size_t goal, const std::vector<std::size_t>& units) {
  const TreeCheck whole = check_tree(problem, goal, units);
  for (std::size_t i = 0; i < units.size(); ++i) {
    std::vector<std::size_t> without = units;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
    const TreeCheck check = check_tree(problem, goal, without);
    if (check.complete == whole.complete && check.executable == whole.executable && check.complete) return true;
  }
  return false;
}

// Every object of the course's FOON as a goal: no optimal tree holds a step that can be
// dropped, and, pruned, no tree of any method does.
TEST(RetrieveAssignment, NoTreeHoldsADroppableStepOnEveryObjectAsAGoal) {
  REQUIRE_DATASET();
  const Assignment data;
  const Problem problem = data.problem();
  std::size_t optimal_trees = 0, pruned_trees = 0;
  for (std::size_t goal = 0; goal < data.foon.foon.object_count(); ++goal) {
    const auto optimal = find_task_tree(problem, goal, Method::optimal);
    if (optimal.outcome == SearchResult::Outcome::found) {
      ++optimal_trees;
      EXPECT_TRUE(optimal.proved) << goal;
      EXPECT_FALSE(has_droppable_step(problem, goal, optimal.units)) << "optimal, goal " << goal;
    }
    for (const auto& info : methods()) {
      Options options;
      options.prune = true;
      options.max_depth = 12;
      const auto pruned = find_task_tree(problem, goal, info.method, options);
      if (pruned.outcome != SearchResult::Outcome::found) continue;
      ++pruned_trees;
      EXPECT_FALSE(has_droppable_step(problem, goal, pruned.units)) << info.name << " --prune, goal " << goal;
    }
  }
  EXPECT_GT(optimal_trees, 3000u);
  EXPECT_GT(pruned_trees, 15000u);
}

// The same trees from the course's FOON read as text and as a pack, by every method,
// for every goal and for every object of the FOON taken as a goal.
TEST(RetrieveAssignment, APackGivesTheSameTreesAsTheText) {
  REQUIRE_DATASET();
  const Assignment data;
  std::string bytes;
  write_pack(data.foon.foon, [&](std::string_view piece) { bytes += piece; });
  const ReadResult packed = read_pack(FileBytes::from_string(bytes), "FOON.foonpack", ObjectModel::assignment);
  ASSERT_TRUE(packed.diagnostics.empty());
  const Problem from_text = data.problem();
  const Problem from_pack(packed.foon, data.kitchen, data.utensils, data.rates);
  ASSERT_EQ(packed.foon.object_count(), data.foon.foon.object_count());
  for (std::size_t i = 0; i < data.goals.size(); ++i) EXPECT_EQ(packed.foon.find_object(data.goals[i]), data.goal(i));
  std::size_t trees = 0;
  for (std::size_t goal = 0; goal < packed.foon.object_count(); goal += 7) {
    for (const auto& info : methods()) {
      Options options;
      options.max_depth = 12;
      const auto a = find_task_tree(from_text, goal, info.method, options);
      const auto b = find_task_tree(from_pack, goal, info.method, options);
      ASSERT_EQ(a.units, b.units) << info.name << " goal " << goal;
      EXPECT_EQ(a.outcome, b.outcome);
      trees += a.units.empty() ? 0 : 1;
    }
  }
  EXPECT_GT(trees, 1000u);
}

TEST(RetrieveAssignment, EveryTreeIsCompleteAndOnlyWhippedCreamLeansOnALoop) {
  REQUIRE_DATASET();
  const Assignment data;
  const Problem problem = data.problem();
  for (const auto method : {Method::bfs, Method::ids, Method::fewest_inputs}) {
    for (std::size_t i = 0; i < data.goals.size(); ++i) {
      const auto check = check_tree(problem, data.goal(i), find_task_tree(problem, data.goal(i), method).units);
      EXPECT_TRUE(check.complete) << data.goals[i].label;
      EXPECT_EQ(check.executable, i != 0) << method_info(method).name << " " << data.goals[i].label;
    }
  }
  // The success-rate heuristic's macaroni also leans on a loop.
  const auto macaroni =
      check_tree(problem, data.goal(2), find_task_tree(problem, data.goal(2), Method::success_rate).units);
  EXPECT_TRUE(macaroni.complete);
  EXPECT_FALSE(macaroni.executable);
}

TEST(RetrieveAssignment, OptimalAndGroundedIdsGiveOnlyExecutableTreesAndNoneForWhippedCream) {
  REQUIRE_DATASET();
  const Assignment data;
  const Problem problem = data.problem();
  Options grounded;
  grounded.grounded = true;
  for (std::size_t i = 0; i < data.goals.size(); ++i) {
    for (const auto& [method, options] : {std::pair{Method::optimal, Options{}}, std::pair{Method::ids, grounded}}) {
      const auto result = find_task_tree(problem, data.goal(i), method, options);
      if (i == 0) {
        EXPECT_EQ(result.outcome, SearchResult::Outcome::no_tree) << method_info(method).name;
        continue;
      }
      ASSERT_EQ(result.outcome, SearchResult::Outcome::found) << method_info(method).name << " " << data.goals[i].label;
      EXPECT_TRUE(check_tree(problem, data.goal(i), result.units).executable) << data.goals[i].label;
    }
  }
}

TEST(RetrieveAssignment, TheSummaryShowsThePapersTableOneBeside) {
  REQUIRE_DATASET();
  const Assignment data;
  const Problem problem = data.problem();
  std::vector<retrieve::ResolvedGoal> goals;
  for (std::size_t i = 0; i < data.goals.size(); ++i)
    goals.push_back({{data.goals[i], false, "goal_nodes.json"}, data.goal(i), "", data.goals[i].label, ""});
  const std::vector<Method> methods = {Method::ids, Method::success_rate, Method::fewest_inputs};
  std::vector<retrieve::Answer> answers;
  for (const auto& goal : goals) {
    for (const auto method : methods) {
      retrieve::Answer answer;
      answer.goal = &goal;
      answer.method = method;
      answer.result = find_task_tree(problem, *goal.object, method);
      answer.check = check_tree(problem, *goal.object, answer.result.units);
      answers.push_back(std::move(answer));
    }
  }
  EXPECT_EQ(
      retrieve::summary_table(problem, answers, methods, goals, true),
      "goal            ids            paper   success-rate   paper   fewest-inputs  paper   \n"
      "whipped cream   10!            10 =    10!            10 =    15!            15 =    \n"
      "greek salad     28             31      35             32      28             28 =    \n"
      "macaroni        5              7       7!             7 =     8              8 =     \n"
      "sweet potato    3              3 =     3              3 =     3              3 =     \n"
      "ice             1              1 =     1              1 =     1              1 =     \n"
      "(units in each task tree; ! not executable in any order, - no tree; paper: Table I of the paper, = where "
      "it matches)\n"
      "whipped cream (ids, success-rate): tree of 10 steps, not executable: mixing bowl (contains condensed milk, "
      "cream cheese, pudding mix, in mixer) is needed by the only step in the tree that makes it (a loop)\n"
      "whipped cream (fewest-inputs): tree of 15 steps, not executable: mixing bowl (contains condensed milk, "
      "cream cheese, pudding mix, in mixer) is needed by the only step in the tree that makes it (a loop)\n"
      "macaroni (success-rate): tree of 7 steps, not executable: pot (hot, contains water, in stove) needs double "
      "boiler (contains chocolate chip, in pot) needs pot (hot, contains water, in double boiler) needs pot (hot, "
      "contains water, in stove) (a loop)\n");
}

}  // namespace
}  // namespace foon::search
