// --assist on the course's data with its motion.txt: for the five goals, the chance of
// success never falls as steps are handed to a person, none handed over is --cost
// success's tree, and every number handed over does at least as well as FGA's rule (its
// weakest steps of the best tree for none), better where another tree wins.

#include <algorithm>

#include "dataset_support.h"
#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"

namespace foon::search {
namespace {

using foon::testing::data_dir;

TEST(AssistOnTheCourseData, NeverWorseThanFgasRuleAndBetterWhereAnotherTreeWins) {
  REQUIRE_DATASET();
  const std::string folder = data_dir() + "/foon-assignment/";
  std::vector<Diagnostic> diagnostics;
  const ReadResult read = read_file(folder + "FOON.txt", ObjectModel::assignment);
  const auto kitchen = read_object_list(folder + "kitchen.json", diagnostics);
  const auto goals = read_object_list(folder + "goal_nodes.json", diagnostics);
  const auto utensils = read_utensils(folder + "utensils.txt", diagnostics);
  const auto rates = read_motion_rates(folder + "motion.txt", diagnostics);
  ASSERT_TRUE(diagnostics.empty());
  const Problem problem(read.foon, kitchen, utensils, rates);
  std::map<std::string, std::vector<double>> success_by_goal;
  std::vector<std::string> wins;
  for (const auto& goal_object : goals) {
    const std::size_t goal = *read.foon.find_object(goal_object);
    Options success_cost;
    success_cost.cost = Cost::success;
    const SearchResult plain = find_task_tree(problem, goal, Method::optimal, success_cost);
    std::vector<double> none_rates;
    for (std::size_t assists = 0; assists <= 4; ++assists) {
      SCOPED_TRACE(goal_object.label + ", assists " + std::to_string(assists));
      Options options = success_cost;
      options.assists = assists;
      const SearchResult result = find_task_tree(problem, goal, Method::optimal, options);
      if (plain.outcome != SearchResult::Outcome::found) {  // whipped cream: only loops lead there
        EXPECT_NE(result.outcome, SearchResult::Outcome::found);
        continue;
      }
      ASSERT_EQ(result.outcome, SearchResult::Outcome::found);
      EXPECT_TRUE(result.proved);
      EXPECT_TRUE(check_tree(problem, goal, result.units).executable);
      const double success = robot_success(problem, result);
      auto& series = success_by_goal[goal_object.label];
      if (!series.empty()) {
        EXPECT_GE(success, series.back() - 1e-15);
      }
      series.push_back(success);
      if (assists == 0) {
        EXPECT_EQ(result.units, plain.units);  // none handed over: --cost success's tree
        for (const auto unit : result.units) none_rates.push_back(problem.success_rate(unit));
        std::sort(none_rates.begin(), none_rates.end());
        continue;
      }
      double fga = 1;
      for (std::size_t i = std::min(assists, none_rates.size()); i < none_rates.size(); ++i) fga *= none_rates[i];
      EXPECT_GE(success, fga * (1 - 1e-12));
      if (success > fga * (1 + 1e-9)) wins.push_back(goal_object.label + " " + std::to_string(assists));
    }
  }
  EXPECT_EQ(success_by_goal.size(), 4u);  // all but whipped cream
  EXPECT_NEAR(success_by_goal["macaroni"][0], 0.02187, 1e-12);
  EXPECT_NEAR(success_by_goal["sweet potato"][2], 0.8, 1e-12);
  // Macaroni with four steps handed over: another tree succeeds with 0.9, where handing
  // over the four weakest steps of the best tree for none leaves 0.81. For every other goal
  // and number, handing over the weakest steps of the best tree for none is already best.
  EXPECT_EQ(wins, std::vector<std::string>{"macaroni 4"});
  EXPECT_NEAR(success_by_goal["macaroni"][4], 0.9, 1e-12);
}

}  // namespace
}  // namespace foon::search
