// optimal against an exhaustive enumeration: on small generated FOONs with shared
// sub-trees and alternative producers, every subset of units is tried, and the cheapest
// set that makes the goal executably from the kitchen is what optimal must match.
#include "foon/search/minimal_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "foon/formats/formats.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"
#include "generated_foon.h"

namespace foon::search {
namespace {

/// The cheapest cost of a set of units from which the goal can be made in order, by trying
/// every subset (infinity when none).
double cheapest_by_enumeration(const Problem& problem, std::size_t goal, Cost cost) {
  const std::size_t units = problem.foon().unit_count();
  double best = std::numeric_limits<double>::infinity();
  for (std::uint32_t subset = 0; subset < (1u << units); ++subset) {
    std::vector<std::size_t> tree;
    double sum = 0;
    for (std::size_t u = 0; u < units; ++u) {
      if (subset & (1u << u)) {
        tree.push_back(u);
        sum += step_cost(problem, u, cost);
      }
    }
    if (sum >= best) continue;
    const TreeCheck check = check_tree(problem, goal, tree);
    if (check.complete && check.executable) best = sum;
  }
  return best;
}

/// The two exact searches of optimal: its own branch and bound of hitting sets, as the
/// small FOONs below always take it, and the integer programme from the first landmark on.
const ProofEffort branch_and_bound, integer_programme{.branch_and_bound_nodes = 0};

void matches_an_exhaustive_enumeration(const ProofEffort& effort) {
  std::size_t trees = 0, shorter_than_knuth = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const Generated g = generate(seed, 11 + seed % 3);
    const Problem problem(g.foon, g.kitchen, {}, g.rates);
    for (std::size_t goal = 0; goal < g.foon.object_count(); ++goal) {
      if (problem.in_kitchen(goal)) continue;
      for (const Cost cost : {Cost::steps, Cost::success}) {
        SCOPED_TRACE("seed " + std::to_string(seed) + ", goal " + std::to_string(goal));
        const double expected = cheapest_by_enumeration(problem, goal, cost);
        const SearchResult result =
            find_task_tree(problem, goal, Method::optimal, {.cost = cost, .proof_effort = effort});
        if (std::isinf(expected)) {
          EXPECT_EQ(result.outcome, SearchResult::Outcome::no_tree);
          continue;
        }
        ASSERT_EQ(result.outcome, SearchResult::Outcome::found);
        EXPECT_TRUE(result.proved);
        double sum = 0;
        for (const auto unit : result.units) sum += step_cost(problem, unit, cost);
        EXPECT_NEAR(sum, expected, 1e-9);
        EXPECT_NEAR(result.lower_bound, expected, 1e-9);  // proved: the bound is the tree's cost
        const TreeCheck check = check_tree(problem, goal, result.units);
        EXPECT_TRUE(check.complete && check.executable);
        EXPECT_EQ(check.execution_order, result.units);  // given in an execution order
        ++trees;
        if (cost == Cost::steps) {
          const auto knuth = find_task_tree(problem, goal, Method::knuth);
          shorter_than_knuth += knuth.units.size() > result.units.size();
        }
      }
    }
  }
  EXPECT_GT(trees, 200u);             // the generated FOONs have many goals with trees
  EXPECT_GT(shorter_than_knuth, 2u);  // and some where counting shared steps once matters
}

TEST(MinimalTree, MatchesAnExhaustiveEnumerationOnGeneratedFoons) {
  matches_an_exhaustive_enumeration(branch_and_bound);
}

TEST(MinimalTree, TheIntegerProgrammeMatchesAnExhaustiveEnumerationToo) {
  matches_an_exhaustive_enumeration(integer_programme);
}

/// A unit of one input and one output, each an object in the state "s".
std::string unit(const std::string& input, const std::string& output) {
  return "O\t" + input + "\t0\nS\ts\nM\tstep\t<Assumed>\nO\t" + output + "\t0\nS\ts\n//\n";
}

// The goal needs a; the kitchen's k makes a in three steps, or b makes a and a makes b:
// two steps, in a loop. The integer programme's first set is the loop (it has each step's
// input made), which a landmark then rules out: the tree is the three steps and the last.
TEST(MinimalTree, TheIntegerProgrammeRulesOutALoopByALandmarkAndProvesTheTree) {
  const std::string text =
      unit("k", "c1") + unit("c1", "c2") + unit("c2", "a") + unit("b", "a") + unit("a", "b") + unit("a", "goal");
  const Foon foon = read_text(text, "loop.txt", ObjectModel::assignment).foon;
  const Problem problem(foon, {{"k", {"s"}, {}, std::nullopt}}, {}, {});
  const std::size_t goal = *foon.find_object(AssignmentObject{"goal", {"s"}, {}, std::nullopt});
  Deadline no_limit(0);
  const MinimalTree tree =
      minimal_tree(problem, goal, std::vector<double>(foon.unit_count(), 1.0), no_limit, 0, integer_programme);
  EXPECT_TRUE(tree.found);
  EXPECT_TRUE(tree.proved);
  EXPECT_EQ(tree.units, (std::vector<std::size_t>{0, 1, 2, 5}));
  EXPECT_EQ(tree.landmarks, 1u);
}

TEST(MinimalTree, TheTimeLimitGivesTheBestTreeFoundUnproved) {
  const Generated g = generate(7, 14);
  const Problem problem(g.foon, g.kitchen, {}, g.rates);
  for (std::size_t goal = 0; goal < g.foon.object_count(); ++goal) {
    if (problem.in_kitchen(goal)) continue;
    std::vector<double> costs(g.foon.unit_count(), 1.0);
    Deadline passed(1e-12);
    for (int i = 0; i < 2048; ++i) passed.passed();  // the clock is read every 1024 calls
    const MinimalTree tree = minimal_tree(problem, goal, costs, passed);
    const auto knuth = find_task_tree(problem, goal, Method::knuth);
    if (knuth.outcome != SearchResult::Outcome::found) continue;
    EXPECT_TRUE(tree.found);
    EXPECT_FALSE(tree.proved);
    EXPECT_LE(tree.units.size(), knuth.units.size());  // the first upper bound: Knuth's, pruned
    const TreeCheck check = check_tree(problem, goal, tree.units);
    EXPECT_TRUE(check.executable);
  }
}

TEST(PruneTree, DropsAStepWhoseOutputsAnotherStepMakes) {
  // Two ways to make the juice: of a tree holding both, the first tried goes.
  const std::string text =
      "O\tlemon\nS\twhole\nM\tsqueeze\nO\tjuice\nS\tfresh\n//\n"
      "O\tlemon\nS\twhole\nM\tpress\nO\tjuice\nS\tfresh\n//\n"
      "O\tjuice\nS\tfresh\nM\tpour\nO\tglass\nS\tfull\n//\n";
  const Foon foon = read_text(text, "p.txt", ObjectModel::assignment).foon;
  const Problem problem(foon, {{"lemon", {"whole"}, {}, {}}}, {}, {});
  const std::size_t glass = *foon.find_object(AssignmentObject{"glass", {"full"}, {}, {}});
  EXPECT_EQ(prune_tree(problem, glass, {0, 1, 2}), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(prune_tree(problem, glass, {1, 0, 2}), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(prune_tree(problem, glass, {0, 2}), (std::vector<std::size_t>{0, 2}));
}

}  // namespace
}  // namespace foon::search
