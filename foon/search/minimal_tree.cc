#include "foon/search/minimal_tree.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <queue>

#include "foon/search/hitting_set.h"
#include "foon/search/support_programme.h"

namespace foon::search {

namespace {

constexpr double epsilon = 1e-9;

/// The part of the FOON that can matter: units that the kitchen can reach and that make,
/// directly or through other such units, the goal. Objects of the kitchen are not facts
/// here (they are always there); the others are numbered from 0, the goal first.
struct Relevant {
  std::vector<std::size_t> unit_of;         // action -> FOON unit
  std::vector<std::vector<int>> pre, add;   // action -> facts
  std::vector<std::vector<int>> needed_by;  // fact -> actions needing it
  std::vector<double> cost;                 // action -> cost
  std::size_t facts = 0;
  static constexpr int goal = 0;
};

/// The reachable units that the goal needs, backwards from it.
Relevant relevant_part(const Problem& problem, std::size_t goal, const std::vector<double>& unit_cost) {
  const Foon& foon = problem.foon();
  const std::vector<char>& applicable = problem.reachable_units();
  std::vector<int> fact_of(foon.object_count(), -1), action_of(foon.unit_count(), -1);
  Relevant part;
  std::vector<std::size_t> objects{goal}, stack{goal};
  fact_of[goal] = 0;
  while (!stack.empty()) {
    const std::size_t object = stack.back();
    stack.pop_back();
    for (const auto unit : problem.producers(object)) {
      if (!applicable[unit] || action_of[unit] >= 0) continue;
      action_of[unit] = static_cast<int>(part.unit_of.size());
      part.unit_of.push_back(unit);
      for (const auto input : problem.explored_inputs(unit)) {
        if (problem.in_kitchen(input) || fact_of[input] >= 0) continue;
        fact_of[input] = static_cast<int>(objects.size());
        objects.push_back(input);
        stack.push_back(input);
      }
    }
  }
  part.facts = objects.size();
  part.needed_by.resize(part.facts);
  for (std::size_t action = 0; action < part.unit_of.size(); ++action) {
    const std::size_t unit = part.unit_of[action];
    std::vector<int> pre, add;
    for (const auto input : problem.explored_inputs(unit)) {
      if (problem.in_kitchen(input)) continue;
      pre.push_back(fact_of[input]);
      part.needed_by[fact_of[input]].push_back(static_cast<int>(action));
    }
    for (const auto output : problem.outputs(unit)) {
      if (fact_of[output] >= 0 && !problem.bare(output)) add.push_back(fact_of[output]);
    }
    part.pre.push_back(std::move(pre));
    part.add.push_back(std::move(add));
    part.cost.push_back(unit_cost[unit]);
  }
  return part;
}

/// A tree made of some of the chosen actions, in an execution order, if they make the goal:
/// the chosen actions are applied as soon as they can be, each fact is made by the first
/// that adds it, and from the goal back only those makers are kept (post-order).
std::vector<int> tree_of(const Relevant& part, const std::vector<char>& chosen) {
  std::vector<int> maker(part.facts, -1);
  std::vector<char> applied(part.unit_of.size(), 0);
  for (bool progress = true; progress && maker[Relevant::goal] < 0;) {
    progress = false;
    for (std::size_t action = 0; action < part.unit_of.size(); ++action) {
      if (!chosen[action] || applied[action]) continue;
      const auto& pre = part.pre[action];
      if (!std::all_of(pre.begin(), pre.end(), [&](int fact) { return maker[fact] >= 0; })) continue;
      applied[action] = 1;
      progress = true;
      for (const int fact : part.add[action]) {
        if (maker[fact] < 0) maker[fact] = static_cast<int>(action);
      }
    }
  }
  if (maker[Relevant::goal] < 0) return {};
  // Each maker's inputs were made before it was applied, so the walk cannot loop.
  std::vector<int> order;
  std::vector<char> placed(part.unit_of.size(), 0), entered(part.unit_of.size(), 0);
  std::vector<std::pair<int, std::size_t>> stack{{maker[Relevant::goal], 0}};  // (action, next input)
  entered[maker[Relevant::goal]] = 1;
  while (!stack.empty()) {
    auto& [action, next] = stack.back();
    const auto& pre = part.pre[action];
    if (next < pre.size()) {
      const int input_maker = maker[pre[next++]];
      if (!entered[input_maker]) {
        entered[input_maker] = 1;
        stack.emplace_back(input_maker, 0);
      }
      continue;
    }
    if (!placed[action]) {
      placed[action] = 1;
      order.push_back(action);
    }
    stack.pop_back();
  }
  return order;
}

/// The chosen actions completed into a tree by the cheapest way to make what they do not
/// (Knuth's sum-cost, the chosen actions costing nothing): an upper bound.
std::vector<int> completed_tree(const Relevant& part, const std::vector<char>& chosen) {
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> fact_cost(part.facts, infinity);
  std::vector<int> supporter(part.facts, -1);
  std::vector<double> action_cost(part.unit_of.size());
  std::vector<std::size_t> pending(part.unit_of.size());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier;
  const auto fire = [&](std::size_t action) {
    for (const int fact : part.add[action]) {
      if (action_cost[action] < fact_cost[fact] - epsilon) {
        fact_cost[fact] = action_cost[action];
        supporter[fact] = static_cast<int>(action);
        frontier.emplace(fact_cost[fact], fact);
      }
    }
  };
  for (std::size_t action = 0; action < part.unit_of.size(); ++action) {
    action_cost[action] = chosen[action] ? 0 : part.cost[action];
    pending[action] = part.pre[action].size();
    if (pending[action] == 0) fire(action);
  }
  std::vector<char> settled(part.facts, 0);
  while (!frontier.empty()) {
    const auto [cost, fact] = frontier.top();
    frontier.pop();
    if (settled[fact] || cost > fact_cost[fact]) continue;
    settled[fact] = 1;
    for (const int action : part.needed_by[fact]) {
      action_cost[action] += cost;
      if (--pending[action] == 0) fire(action);
    }
  }
  std::vector<char> in_tree(part.unit_of.size(), 0);
  std::vector<int> stack{Relevant::goal};
  std::vector<char> seen(part.facts, 0);
  seen[Relevant::goal] = 1;
  while (!stack.empty()) {
    const int fact = stack.back();
    stack.pop_back();
    const int action = supporter[fact];
    if (action < 0 || in_tree[action]) continue;
    in_tree[action] = 1;
    for (const int input : part.pre[action]) {
      if (!seen[input]) {
        seen[input] = 1;
        stack.push_back(input);
      }
    }
  }
  return tree_of(part, in_tree);
}

/// The actions' cost: the sum of theirs but the `assists` costliest.
double cost_of(const Relevant& part, const std::vector<int>& actions, std::size_t assists) {
  std::vector<double> costs;
  costs.reserve(actions.size());
  for (const int action : actions) costs.push_back(part.cost[action]);
  return sum_but_costliest(std::move(costs), assists);
}

/// The `assists` costliest of the actions, those with a cost (a person's step is free).
std::vector<int> handed_over(const Relevant& part, std::vector<int> actions, std::size_t assists) {
  std::stable_sort(actions.begin(), actions.end(), [&](int a, int b) { return part.cost[a] > part.cost[b]; });
  std::erase_if(actions, [&](int action) { return part.cost[action] <= 0; });
  if (actions.size() > assists) actions.resize(assists);
  return actions;
}

/// A landmark that the chosen actions do not hit: from what they reach, every other action
/// is added in turn unless, with it, the goal is reached; the actions refused so are the
/// landmark (any tree must hold one: the first of its steps to make something beyond that
/// goal-less closure is one of them).
std::vector<int> new_landmark(const Relevant& part, const std::vector<char>& chosen) {
  const std::size_t actions = part.unit_of.size();
  std::vector<char> reached(part.facts, 0), in_set(chosen), applied(actions, 0), refused(actions, 0);
  std::vector<std::size_t> missing(actions);
  for (std::size_t action = 0; action < actions; ++action) missing[action] = part.pre[action].size();
  // Applying an action adds its facts, which may let actions of the set apply in turn;
  // each change is logged, so that a try that reaches the goal can be undone.
  std::vector<int> facts_log, applied_log;
  const auto apply = [&](int first) {
    std::vector<int> stack{first};
    applied[first] = 1;
    applied_log.push_back(first);
    while (!stack.empty()) {
      const int action = stack.back();
      stack.pop_back();
      for (const int fact : part.add[action]) {
        if (reached[fact]) continue;
        reached[fact] = 1;
        facts_log.push_back(fact);
        for (const int next : part.needed_by[fact]) {
          if (--missing[next] == 0 && in_set[next] && !applied[next]) {
            applied[next] = 1;
            applied_log.push_back(next);
            stack.push_back(next);
          }
        }
      }
    }
  };
  const auto undo = [&] {
    for (const int fact : facts_log) {
      reached[fact] = 0;
      for (const int next : part.needed_by[fact]) ++missing[next];
    }
    for (const int action : applied_log) applied[action] = 0;
  };
  for (std::size_t action = 0; action < actions; ++action) {
    if (in_set[action] && missing[action] == 0 && !applied[action]) apply(static_cast<int>(action));
  }
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t action = 0; action < actions; ++action) {
      if (in_set[action] || refused[action] || missing[action] != 0) continue;
      const auto& add = part.add[action];
      if (std::all_of(add.begin(), add.end(), [&](int fact) { return reached[fact] != 0; })) continue;
      facts_log.clear();
      applied_log.clear();
      in_set[action] = 1;
      apply(static_cast<int>(action));
      if (reached[Relevant::goal]) {
        undo();
        in_set[action] = 0;
        refused[action] = 1;
      } else {
        progress = true;
      }
    }
  }
  std::vector<int> landmark;
  for (std::size_t action = 0; action < actions; ++action) {
    if (refused[action]) landmark.push_back(static_cast<int>(action));
  }
  return landmark;
}

}  // namespace

MinimalTree minimal_tree(const Problem& problem, std::size_t goal, const std::vector<double>& unit_cost,
                         Deadline& deadline, std::size_t assists, const ProofEffort& effort) {
  MinimalTree result;
  if (problem.in_kitchen(goal)) {
    result.found = result.proved = true;
    return result;
  }
  const Relevant part = relevant_part(problem, goal, unit_cost);
  result.relevant_objects = part.facts;
  const std::size_t actions = part.unit_of.size();
  std::vector<int> best = completed_tree(part, std::vector<char>(actions, 0));
  if (best.empty()) {  // the goal cannot be reached: no tree at all
    result.proved = true;
    return result;
  }
  double best_cost = cost_of(part, best, assists);
  HittingSetSearch hitting(actions, part.cost, deadline, assists);
  std::unique_ptr<SupportProgramme> programme;  // once the branch and bound hands over
  const auto hand_over = [&] {
    programme = std::make_unique<SupportProgramme>(part.facts, part.pre, part.add, part.cost, assists);
    for (const auto& landmark : hitting.landmarks()) programme->add_landmark(landmark);
  };
  if (effort.branch_and_bound_nodes == 0) {
    hand_over();
  } else {
    hitting.set_node_budget(effort.branch_and_bound_nodes);
  }
  double lower_bound = 0;
  while (true) {
    std::optional<std::vector<char>> chosen;
    if (!programme) {
      hitting.set_floor(lower_bound);
      chosen = hitting.solve(best_cost);
      if (hitting.timed_out()) break;
      if (hitting.gave_up()) {
        hand_over();
        continue;
      }
    } else {
      auto answer = programme->solve(best_cost, deadline);
      if (answer.outcome == SupportProgramme::Answer::Outcome::timed_out) {
        lower_bound = std::max(lower_bound, answer.lower_bound);
        break;
      }
      if (answer.outcome == SupportProgramme::Answer::Outcome::found) chosen = std::move(answer.chosen);
    }
    if (!chosen) {  // nothing hitting every landmark is cheaper than the best tree
      result.proved = true;
      break;
    }
    std::vector<int> chosen_actions;
    for (std::size_t action = 0; action < actions; ++action) {
      if ((*chosen)[action]) chosen_actions.push_back(static_cast<int>(action));
    }
    lower_bound = cost_of(part, chosen_actions, assists);
    if (auto tree = tree_of(part, *chosen); !tree.empty()) {
      best = std::move(tree);  // as cheap as the lower bound: the cheapest
      best_cost = cost_of(part, best, assists);
      result.proved = true;
      break;
    }
    if (auto tree = completed_tree(part, *chosen); cost_of(part, tree, assists) < best_cost - epsilon) {
      best = std::move(tree);
      best_cost = cost_of(part, best, assists);
    }
    auto landmark = new_landmark(part, *chosen);
    if (landmark.empty()) break;  // cannot happen (the goal is reachable); never loop on it
    if (programme) programme->add_landmark(landmark);
    hitting.add_landmark(std::move(landmark));
    if (!programme && hitting.landmark_count() > effort.landmarks) hand_over();
  }
  result.found = true;
  result.cost = best_cost;
  result.lower_bound = result.proved ? best_cost : std::min(lower_bound, best_cost);
  result.landmarks = hitting.landmark_count();
  for (const int action : best) result.units.push_back(part.unit_of[action]);
  for (const int action : handed_over(part, best, assists)) result.handed.push_back(part.unit_of[action]);
  return result;
}

}  // namespace foon::search
