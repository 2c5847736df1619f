#include "foon/search/task_tree.h"

#include <algorithm>
#include <unordered_set>

#include "foon/writers.h"

namespace foon::search {

TreeCheck check_tree(const Problem& problem, std::size_t goal, const std::vector<std::size_t>& units) {
  TreeCheck check;
  const Foon& foon = problem.foon();
  std::unordered_set<std::size_t> made;
  for (const auto unit : units) {
    for (const auto output : foon.unit_outputs(unit)) made.insert(output);
  }
  std::unordered_set<std::size_t> missing;
  for (const auto unit : units) {
    for (const auto input : problem.explored_inputs(unit)) {
      if (!problem.in_kitchen(input) && !made.count(input)) missing.insert(input);
    }
  }
  if (!problem.in_kitchen(goal) && !made.count(goal)) missing.insert(goal);
  check.missing.assign(missing.begin(), missing.end());
  std::sort(check.missing.begin(), check.missing.end());
  check.complete = missing.empty();
  if (!check.complete) return check;

  // Schedule: repeatedly the first remaining unit (in the given order) whose inputs are in
  // the kitchen or made by a step already scheduled. Trees are small; this is quadratic
  // in their size, not in the FOON's.
  std::unordered_set<std::size_t> available;
  std::vector<std::size_t> remaining = units;
  while (!remaining.empty()) {
    const auto ready = std::find_if(remaining.begin(), remaining.end(), [&](std::size_t unit) {
      const auto& inputs = problem.explored_inputs(unit);
      return std::all_of(inputs.begin(), inputs.end(),
                         [&](std::size_t input) { return problem.in_kitchen(input) || available.count(input); });
    });
    if (ready == remaining.end()) break;
    for (const auto output : foon.unit_outputs(*ready)) available.insert(output);
    check.execution_order.push_back(*ready);
    remaining.erase(ready);
  }
  check.executable = remaining.empty();
  if (!check.executable) {
    std::unordered_set<std::size_t> loop;
    for (const auto unit : remaining) {
      for (const auto input : problem.explored_inputs(unit)) {
        if (!problem.in_kitchen(input) && !available.count(input)) loop.insert(input);
      }
    }
    check.loop.assign(loop.begin(), loop.end());
    std::sort(check.loop.begin(), check.loop.end());
    check.execution_order.clear();
  }
  return check;
}

std::string write_task_tree(const Problem& problem, const std::vector<std::size_t>& units) {
  Foon tree(ObjectModel::assignment);
  for (const auto unit : units) tree.add_unit(problem.foon().units()[unit]);
  return write_foon(tree, Format::assignment);
}

}  // namespace foon::search
