#pragma once
/// The task-tree searches, behind one table: a name, a line of help, and what it does.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/search/minimal_tree.h"
#include "foon/search/problem.h"

namespace foon::search {

enum class Method { bfs, ids, success_rate, fewest_inputs, optimal, knuth };

struct MethodInfo {
  Method method;
  std::string name;   ///< for --method and for output file names
  std::string alias;  ///< the paper's name, or ""
  std::string help;
};

/// Every method, in the order of the paper's Table I then ours.
const std::vector<MethodInfo>& methods();
/// A name or an alias; nullopt when unknown.
std::optional<Method> parse_method(std::string_view name);
const MethodInfo& method_info(Method method);

/// How optimal (and knuth) count a tree's cost.
enum class Cost {
  steps,    ///< each distinct step counts 1 (knuth: each use of a step)
  success,  ///< -log of the motion's success rate: the most likely tree to succeed
};

struct Options {
  std::size_t max_depth = 100;  ///< ids: the largest depth limit tried
  double time_limit = 0;        ///< seconds a goal may take; 0: no limit
  bool grounded = false;        ///< ids: an object on the current path is a dead end, not done
  Cost cost = Cost::steps;      ///< optimal and knuth
  /// Drops every step the goal does not need (prune_tree in task_tree.h); optimal's trees
  /// never hold one.
  bool prune = false;
  /// optimal: this many steps may be handed to a person, and the tree is the cheapest of
  /// the steps left to the robot (minimal_tree.h); with Cost::success, the tree and the
  /// steps handed over that give the robot's part the highest chance of success.
  std::size_t assists = 0;
  /// optimal: when its own branch and bound hands over to the integer programme
  /// (minimal_tree.h); the trees' costs are the same either way.
  ProofEffort proof_effort;
};

/// What a search found.
struct SearchResult {
  enum class Outcome { found, no_tree, depth_limit, time_limit };
  Outcome outcome = Outcome::no_tree;
  /// The units, in the method's own order (the course's reference order for bfs and the
  /// greedy searches: reverse discovery; post-order for ids and optimal).
  std::vector<std::size_t> units;
  std::size_t expanded = 0;  ///< objects expanded
  std::size_t depth = 0;     ///< ids: the depth limit that succeeded, or the last one tried
  /// optimal: no tree is cheaper. False when the time limit stopped the search, which then
  /// gives the cheapest tree it found.
  bool proved = false;
  /// optimal: no tree costs less (in the cost's own terms: steps, or -log of the chance of
  /// success); the tree's cost when proved.
  double lower_bound = 0;
  std::size_t landmarks = 0;  ///< optimal: the landmarks the proof needed
  /// optimal with assists: the steps handed to a person (the costliest of the tree).
  std::vector<std::size_t> handed;
};

/// What one step costs under the cost kind: 1, or -log of its motion's success rate (a
/// motion without a rate is taken as rarely succeeding, 0.01, not as impossible).
double step_cost(const Problem& problem, std::size_t unit, Cost cost);

/// The chance that every step of the tree left to the robot succeeds: the product of the
/// success rates of its units but those handed over and those a person does anyway.
double robot_success(const Problem& problem, const SearchResult& tree);

/// Searches for a tree that makes object `goal`. An object already in the kitchen needs
/// none: the tree is empty.
SearchResult find_task_tree(const Problem& problem, std::size_t goal, Method method, const Options& options = {});

}  // namespace foon::search
