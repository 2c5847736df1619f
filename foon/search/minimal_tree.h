#pragma once
/// The cheapest task tree that can be executed in order from the kitchen: the fewest
/// distinct steps, or the highest product of their success rates; proved.
///
/// Such a tree is a plan of a delete-free planning problem: objects are facts, the kitchen
/// is the initial state, and a unit is an action that needs its explored inputs and adds its
/// outputs. Its cheapest plan (h+ in the planning literature) is NP-hard to find in general.
/// It is found exactly here by the hitting-set method of Haslum, Slaney and Thiébaux
/// ("Minimal landmarks for optimal delete-free planning", ICAPS 2012):
///   - a landmark is a set of units of which every tree holds at least one;
///   - the cheapest set of units that hits every landmark found so far costs no more than
///     any tree: a lower bound;
///   - when those units make the goal, they are the cheapest tree; when they do not, what
///     they reach gives a new landmark, and the search goes on.
/// Knuth's sum-cost tree, pruned, is the first upper bound, improved by completing each
/// hitting set into a tree: when the lower bound meets it, that tree is the cheapest.
///
/// The hitting sets are found by a branch and bound of their own (hitting_set.h), in
/// milliseconds for most goals. Where the landmarks grow many, or a hitting set takes long
/// to find, the search goes on with an integer programme that also knows what each unit
/// needs (support_programme.h), solved by COIN-OR CBC: its sets need far fewer landmarks.

#include <cstddef>
#include <vector>

#include "foon/search/deadline.h"
#include "foon/search/problem.h"

namespace foon::search {

struct MinimalTree {
  bool found = false;              ///< a tree exists, and units holds the cheapest one known
  bool proved = false;             ///< no tree costs less (false: the deadline passed first)
  std::vector<std::size_t> units;  ///< in an execution order: inputs are made before they are used
  double cost = 0;                 ///< the sum of the units' costs, but the handed ones
  /// No tree costs less: the cost of the cheapest set that hits every landmark found, or
  /// what the integer programme's solver had proved (the tree's own cost when proved; 0
  /// when the deadline passed before the first).
  double lower_bound = 0;
  std::vector<std::size_t> handed;  ///< with assists: the costliest units, a person's to do
  std::size_t landmarks = 0;        ///< how many were needed: the size of the proof
  std::size_t relevant_objects = 0;
};

/// When the branch and bound hands over to the integer programme; the answer's cost is the
/// same either way (a test runs both). A call of the solver costs milliseconds, so the
/// goals the branch and bound proves at once keep it: on the course's and the lab's FOONs,
/// all but a few, which the programme proves faster (two of them in a second, not minutes).
struct ProofEffort {
  std::size_t branch_and_bound_nodes = 100'000;  ///< over all its hitting sets; 0: none at all
  std::size_t landmarks = 200;                   ///< once there are more, the programme
};

/// unit_cost gives each FOON unit's cost (1 for the fewest steps; -log of its success
/// rate for the most likely tree), and must not be negative. A goal in the kitchen needs
/// the empty tree.
///
/// With assists, a tree costs the sum of its units' costs but the `assists` costliest, which
/// a person takes over: the tree found is the cheapest so counted, over every tree (the
/// best tree for two assists need not be the best for none), with the units handed over.
MinimalTree minimal_tree(const Problem& problem, std::size_t goal, const std::vector<double>& unit_cost,
                         Deadline& deadline, std::size_t assists = 0, const ProofEffort& effort = {});

}  // namespace foon::search
