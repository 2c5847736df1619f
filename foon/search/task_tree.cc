#include "foon/search/task_tree.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "foon/core/demonstration.h"

namespace foon::search {

namespace {

/// Among the steps that could not be scheduled, objects that wait on each other: each is
/// an input of a step that waits for the next (the last for the first).
std::vector<std::size_t> find_loop(const Problem& problem, const std::vector<std::size_t>& blocked,
                                   const std::unordered_set<std::size_t>& available) {
  // An object waits on the missing inputs of the blocked steps that make it.
  std::unordered_map<std::size_t, std::vector<std::size_t>> waits_on;
  std::vector<std::size_t> starts;
  for (const auto unit : blocked) {
    std::vector<std::size_t> missing;
    for (const auto input : problem.explored_inputs(unit)) {
      if (!problem.in_kitchen(input) && !available.count(input)) missing.push_back(input);
    }
    for (const auto output : problem.outputs(unit)) {
      auto& edges = waits_on[output];
      edges.insert(edges.end(), missing.begin(), missing.end());
    }
    starts.insert(starts.end(), missing.begin(), missing.end());
  }
  // Depth-first, iteratively: the first edge back to an object on the path closes a loop.
  enum class Mark { unseen, on_path, done };
  std::unordered_map<std::size_t, Mark> mark;
  for (const auto start : starts) {
    if (mark[start] != Mark::unseen) continue;
    std::vector<std::pair<std::size_t, std::size_t>> path{{start, 0}};  // (object, next edge)
    mark[start] = Mark::on_path;
    while (!path.empty()) {
      auto& [object, next] = path.back();
      const auto& edges = waits_on[object];
      if (next == edges.size()) {
        mark[object] = Mark::done;
        path.pop_back();
        continue;
      }
      const std::size_t target = edges[next++];
      if (mark[target] == Mark::on_path) {
        std::vector<std::size_t> loop;
        for (auto it = path.rbegin(); it != path.rend(); ++it) {
          loop.push_back(it->first);
          if (it->first == target) break;
        }
        std::reverse(loop.begin(), loop.end());
        return loop;
      }
      if (mark[target] == Mark::unseen) {
        mark[target] = Mark::on_path;
        path.emplace_back(target, 0);
      }
    }
  }
  return {};
}

}  // namespace

TreeCheck check_tree(const Problem& problem, std::size_t goal, const std::vector<std::size_t>& units) {
  TreeCheck check;
  std::unordered_set<std::size_t> made;
  for (const auto unit : units) {
    for (const auto output : problem.outputs(unit)) made.insert(output);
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
  // An incomplete tree may still make the goal with the steps that can run: scheduled on.
  if (!check.complete && !made.count(goal) && !problem.in_kitchen(goal)) return check;

  // Schedule: repeatedly, of the remaining units whose inputs are in the kitchen or made by
  // a step already scheduled, the one seen first (seen_keys: its video, its start there,
  // its place in the tree), so that a plan follows each video's order wherever the graph
  // leaves a choice, and a FOON that knows no times (the course's) keeps the tree's order.
  // Trees are small; this is quadratic in their size, not in the FOON's.
  const auto keys = seen_keys(problem.foon(), units);
  std::unordered_set<std::size_t> available;
  std::vector<std::size_t> remaining(units.size());  // positions in units
  for (std::size_t i = 0; i < remaining.size(); ++i) remaining[i] = i;
  while (!remaining.empty()) {
    auto ready = remaining.end();
    for (auto at = remaining.begin(); at != remaining.end(); ++at) {
      const auto& inputs = problem.explored_inputs(units[*at]);
      const bool can_start = std::all_of(inputs.begin(), inputs.end(), [&](std::size_t input) {
        return problem.in_kitchen(input) || available.count(input);
      });
      if (can_start && (ready == remaining.end() || keys[*at] < keys[*ready])) ready = at;
    }
    if (ready == remaining.end()) break;
    for (const auto output : problem.outputs(units[*ready])) available.insert(output);
    check.execution_order.push_back(units[*ready]);
    remaining.erase(ready);
  }
  check.executable = remaining.empty();
  if (check.executable) return check;
  std::sort(remaining.begin(), remaining.end());
  std::vector<std::size_t> blocked;
  blocked.reserve(remaining.size());
  for (const auto at : remaining) blocked.push_back(units[at]);
  if (problem.in_kitchen(goal) || available.count(goal)) {
    // The steps that ran make the goal: those that cannot are not needed (every input of a
    // step that ran is in the kitchen or made by another that ran).
    check.complete = check.executable = true;
    check.missing.clear();
    check.left_out = std::move(blocked);
    return check;
  }
  if (check.complete) check.loop = find_loop(problem, blocked, available);
  check.execution_order.clear();
  return check;
}

std::vector<std::size_t> prune_tree(const Problem& problem, std::size_t goal, const std::vector<std::size_t>& units) {
  std::vector<std::size_t> tree = units;
  const TreeCheck first = check_tree(problem, goal, units);
  for (const auto unit : first.left_out) tree.erase(std::find(tree.begin(), tree.end(), unit));
  const TreeCheck before = first.left_out.empty() ? first : check_tree(problem, goal, tree);
  for (std::size_t i = 0; i < tree.size();) {
    std::vector<std::size_t> without = tree;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
    const TreeCheck after = check_tree(problem, goal, without);
    if (after.complete == before.complete && after.executable == before.executable &&
        (before.complete || after.missing == before.missing)) {
      // The steps that needed what it made, and that the goal does not need, go with it.
      for (const auto unit : after.left_out) without.erase(std::find(without.begin(), without.end(), unit));
      tree = std::move(without);
      i = 0;  // a step kept so far may have become droppable
    } else {
      ++i;
    }
  }
  return tree;
}

}  // namespace foon::search
