#pragma once
/// Checking a task tree, and putting it in an order a robot can execute.

#include <string>
#include <vector>

#include "foon/search/problem.h"

namespace foon::search {

struct TreeCheck {
  /// Every explored input of every unit is in the kitchen or made by a unit of the tree,
  /// and the goal is made (or in the kitchen); or, with left_out, of every unit but those.
  bool complete = false;
  /// A step can follow every step that makes its inputs (true implies complete), but the
  /// left_out ones.
  bool executable = false;
  /// complete && executable: the units, each after the steps that make its inputs (those
  /// left out are not in it).
  std::vector<std::size_t> execution_order;
  /// Steps the goal does not need that cannot run (they wait on each other, or on what
  /// nothing makes), while the others make the goal in order: the tree is executable once
  /// they are dropped, as --prune drops them. In the tree's order; empty for the others.
  std::vector<std::size_t> left_out;
  /// Inputs that nothing in the tree makes and the kitchen lacks.
  std::vector<std::size_t> missing;
  /// When not executable: objects that wait on each other, each needed to make the next
  /// (the last, the first): the loop.
  std::vector<std::size_t> loop;
};

/// Checks the tree and puts it in an execution order. A tree whose steps that can run make
/// the goal is executable, and the steps that cannot are left out; "not executable" is
/// only a tree whose steps that can run do not make the goal.
TreeCheck check_tree(const Problem& problem, std::size_t goal, const std::vector<std::size_t>& units);

/// The tree without the steps the goal does not need: first those check_tree leaves out;
/// then a step goes when the tree without it is still complete (and still executable, when
/// it was), as a step does whose outputs are all unused, or all made by another step of the
/// tree, and with it the steps that needed what it made if the goal needs them not (those
/// check_tree then leaves out). Steps are tried in the tree's order, again until none goes;
/// the order of those that stay is kept.
std::vector<std::size_t> prune_tree(const Problem& problem, std::size_t goal, const std::vector<std::size_t>& units);

}  // namespace foon::search
