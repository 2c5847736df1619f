// Human–robot plans (--assist): the tree and the steps handed to a person that give the
// robot's steps the highest chance of success, against an exhaustive enumeration; a small
// FOON where the best tree changes with the number of steps handed over; the rates a unit
// carries itself, and the steps a person does anyway.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>

#include "foon/formats/formats.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"
#include "generated_foon.h"

namespace foon::search {
namespace {

/// The best chance of success of a tree with at most `assists` steps handed over, by trying
/// every subset of units and handing over its weakest steps (0 when no tree exists).
double best_by_enumeration(const Problem& problem, std::size_t goal, std::size_t assists) {
  const std::size_t units = problem.foon().unit_count();
  double best = 0;
  for (std::uint32_t subset = 1; subset < (1u << units); ++subset) {
    std::vector<std::size_t> tree;
    std::vector<double> rates;
    for (std::size_t u = 0; u < units; ++u) {
      if (!(subset & (1u << u))) continue;
      tree.push_back(u);
      if (!problem.by_human(u)) rates.push_back(problem.success_rate(u));
    }
    std::sort(rates.begin(), rates.end());
    double success = 1;
    for (std::size_t i = std::min(assists, rates.size()); i < rates.size(); ++i) success *= rates[i];
    if (success <= best) continue;
    const TreeCheck check = check_tree(problem, goal, tree);
    if (check.complete && check.executable) best = success;
  }
  return best;
}

Options assisted(std::size_t assists, const ProofEffort& effort = {}) {
  Options options;
  options.cost = Cost::success;
  options.assists = assists;
  options.proof_effort = effort;
  return options;
}

// By optimal's own branch and bound of hitting sets (effort's default, on FOONs this
// small), or by its integer programme from the start (no node for the branch and bound).
void matches_an_exhaustive_enumeration(const ProofEffort& effort) {
  std::size_t trees = 0, other_tree_wins = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const Generated g = generate(seed, 11 + seed % 3);
    const Problem problem(g.foon, g.kitchen, {}, g.rates);
    for (std::size_t goal = 0; goal < g.foon.object_count(); ++goal) {
      if (problem.in_kitchen(goal)) continue;
      double previous = 0;
      std::vector<double> none_rates;  // the rates of the tree with no step handed over
      for (std::size_t assists = 0; assists <= 2; ++assists) {
        SCOPED_TRACE("seed " + std::to_string(seed) + ", goal " + std::to_string(goal) + ", assists " +
                     std::to_string(assists));
        const double expected = best_by_enumeration(problem, goal, assists);
        const SearchResult result = find_task_tree(problem, goal, Method::optimal, assisted(assists, effort));
        if (expected == 0) {
          EXPECT_NE(result.outcome, SearchResult::Outcome::found);
          break;
        }
        ASSERT_EQ(result.outcome, SearchResult::Outcome::found);
        EXPECT_TRUE(result.proved);
        EXPECT_LE(result.handed.size(), assists);
        for (const auto unit : result.handed) EXPECT_NE(std::count(result.units.begin(), result.units.end(), unit), 0);
        const double success = robot_success(problem, result);
        EXPECT_NEAR(success, expected, 1e-9);
        EXPECT_GE(success, previous - 1e-12);  // one more person's step never hurts
        previous = success;
        const TreeCheck check = check_tree(problem, goal, result.units);
        EXPECT_TRUE(check.complete && check.executable);
        if (assists == 0) {
          for (const auto unit : result.units) none_rates.push_back(problem.success_rate(unit));
          std::sort(none_rates.begin(), none_rates.end());
        } else {
          // FGA's rule: the weakest steps of the tree that is best with none handed over.
          double fga = 1;
          for (std::size_t i = std::min(assists, none_rates.size()); i < none_rates.size(); ++i) fga *= none_rates[i];
          EXPECT_GE(success, fga - 1e-12);
          other_tree_wins += success > fga * (1 + 1e-9);
        }
        ++trees;
      }
    }
  }
  EXPECT_GT(trees, 300u);
  EXPECT_GT(other_tree_wins, 2u);  // the best tree for one or two assists is sometimes another
}

TEST(Assist, MatchesAnExhaustiveEnumerationOnGeneratedFoons) {
  matches_an_exhaustive_enumeration({});
}

TEST(Assist, TheIntegerProgrammeMatchesAnExhaustiveEnumerationToo) {
  matches_an_exhaustive_enumeration({.branch_and_bound_nodes = 0});
}

// Two ways to the salad: two fair steps (0.8, 0.8), or one bad and one near-sure step
// (0.1, 0.95). Alone the robot does better the first way (0.64 against 0.095); with one
// step handed to a person, the second (0.95 against 0.8).
constexpr const char* two_ways =
    "O\tlettuce\t0\nS\twhole\nM\twash\t<Assumed>\trobot\t0.8\nO\tlettuce\t0\nS\tclean\n//\n"
    "O\tlettuce\t0\nS\tclean\nM\ttoss\t<Assumed>\trobot\t0.8\nO\tsalad\t0\nS\ttossed\n//\n"
    "O\tlettuce\t0\nS\twhole\nM\tshred\t<Assumed>\trobot\t0.1\nO\tlettuce\t0\nS\tshredded\n//\n"
    "O\tlettuce\t0\nS\tshredded\nM\tmix\t<Assumed>\trobot\t0.95\nO\tsalad\t0\nS\ttossed\n//\n";

struct TwoWays {
  Foon foon = read_text(two_ways, "two.txt", ObjectModel::level3).foon;
  std::vector<AssignmentObject> kitchen = {{"lettuce", {"whole"}, {}, {}}};
  std::map<std::string, double> motion_rates = {{"wash", 0.99}};  // the unit's own 0.8 wins
};

std::vector<std::string> motions(const Problem& problem, const std::vector<std::size_t>& units) {
  std::vector<std::string> names;
  for (const auto unit : units) names.push_back(problem.foon().unit(unit).motion.label);
  return names;
}

TEST(Assist, TheBestTreeChangesWithTheStepsHandedOver) {
  TwoWays w;
  w.foon.set_model(ObjectModel::assignment);
  const Problem problem(w.foon, w.kitchen, {}, w.motion_rates);
  EXPECT_DOUBLE_EQ(problem.success_rate(0), 0.8);  // its own rate, not wash's 0.99
  const std::size_t salad = *w.foon.find_object(AssignmentObject{"salad", {"tossed"}, {}, {}});
  const auto none = find_task_tree(problem, salad, Method::optimal, assisted(0));
  EXPECT_EQ(motions(problem, none.units), (std::vector<std::string>{"wash", "toss"}));
  EXPECT_TRUE(none.handed.empty());
  EXPECT_NEAR(robot_success(problem, none), 0.64, 1e-12);
  const auto one = find_task_tree(problem, salad, Method::optimal, assisted(1));
  EXPECT_EQ(motions(problem, one.units), (std::vector<std::string>{"shred", "mix"}));
  EXPECT_EQ(motions(problem, one.handed), std::vector<std::string>{"shred"});
  EXPECT_NEAR(robot_success(problem, one), 0.95, 1e-12);
  EXPECT_NEAR(best_by_enumeration(problem, salad, 1), 0.95, 1e-12);
  const auto two = find_task_tree(problem, salad, Method::optimal, assisted(2));
  EXPECT_NEAR(robot_success(problem, two), 1.0, 1e-12);
}

TEST(Assist, AStepMarkedHumanIsAPersonsAlreadyAndTakesNoAssist) {
  std::string text = two_ways;
  const std::string bad = "M\tshred\t<Assumed>\trobot\t0.1";
  text.replace(text.find(bad), bad.size(), "M\tshred\t<Assumed>\thuman");
  const Foon foon = read_text(text, "two.txt", ObjectModel::assignment).foon;
  const Problem problem(foon, {{"lettuce", {"whole"}, {}, {}}}, {}, {});
  EXPECT_TRUE(problem.by_human(2));
  EXPECT_DOUBLE_EQ(problem.success_rate(2), 1.0);
  const std::size_t salad = *foon.find_object(AssignmentObject{"salad", {"tossed"}, {}, {}});
  // With nothing handed over, the person's shredding and the robot's mixing: 0.95.
  const auto none = find_task_tree(problem, salad, Method::optimal, assisted(0));
  EXPECT_EQ(motions(problem, none.units), (std::vector<std::string>{"shred", "mix"}));
  EXPECT_NEAR(robot_success(problem, none), 0.95, 1e-12);
  // One assist goes to the robot's weakest step, not to the person's.
  const auto one = find_task_tree(problem, salad, Method::optimal, assisted(1));
  EXPECT_EQ(motions(problem, one.handed), std::vector<std::string>{"mix"});
  EXPECT_NEAR(robot_success(problem, one), 1.0, 1e-12);
}

}  // namespace
}  // namespace foon::search
