#include "foon/search/search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <queue>
#include <unordered_set>

#include "foon/search/deadline.h"
#include "foon/search/minimal_tree.h"
#include "foon/search/task_tree.h"

namespace foon::search {

namespace {

/// Picks one unit among an object's producers (never empty).
using Choice = std::size_t (*)(const Problem&, const Sources&);

std::size_t first_producer(const Problem&, const Sources& producers) {
  return producers.front();
}

/// The paper's heuristic 1: the highest motion success rate; ties go to the first.
std::size_t highest_success_rate(const Problem& problem, const Sources& producers) {
  return *std::max_element(producers.begin(), producers.end(), [&](std::size_t a, std::size_t b) {
    return problem.success_rate(a) < problem.success_rate(b);
  });
}

/// The paper's heuristic 2: the fewest input nodes; ties go to the first.
std::size_t fewest_inputs(const Problem& problem, const Sources& producers) {
  return *std::min_element(producers.begin(), producers.end(), [&](std::size_t a, std::size_t b) {
    return problem.input_count(a) < problem.input_count(b);
  });
}

/// The course's breadth-first search, with the choice among producers left open: a FIFO
/// queue of objects from the goal; an object popped before, or in the kitchen, is
/// skipped; otherwise one producer is taken (unless it is in the tree already) and its
/// explored inputs not already waiting are queued. The tree is the units in reverse
/// discovery order.
SearchResult breadth_first(const Problem& problem, std::size_t goal, Choice choose) {
  SearchResult result;
  std::deque<std::size_t> queue{goal};
  std::unordered_set<std::size_t> waiting{goal}, popped, in_tree;
  std::vector<std::size_t> discovered;
  while (!queue.empty()) {
    const std::size_t object = queue.front();
    queue.pop_front();
    waiting.erase(object);
    if (!popped.insert(object).second || problem.in_kitchen(object)) continue;
    const auto producers = problem.producers(object);
    if (producers.empty()) continue;
    ++result.expanded;
    const std::size_t unit = choose(problem, producers);
    if (!in_tree.insert(unit).second) continue;
    discovered.push_back(unit);
    for (const auto input : problem.explored_inputs(unit)) {
      if (waiting.insert(input).second) queue.push_back(input);
    }
  }
  result.units.assign(discovered.rbegin(), discovered.rend());
  result.outcome =
      problem.in_kitchen(goal) || !result.units.empty() ? SearchResult::Outcome::found : SearchResult::Outcome::no_tree;
  return result;
}

/// One pass of iterative deepening at a depth limit (the paper's §IV.A).
class DepthLimitedSearch {
 public:
  DepthLimitedSearch(const Problem& problem, SearchResult& result, bool grounded, Deadline& deadline)
      : problem_(problem), result_(result), grounded_(grounded), deadline_(deadline) {}

  bool solve(std::size_t object, std::size_t depth) {
    // In the kitchen or solved already in this pass: done. On the current path: done too
    // (the reference's convention), unless grounded, where leaning on a loop is a dead end.
    if (problem_.in_kitchen(object) || solved_.count(object)) return true;
    if (on_path_.count(object)) return !grounded_;
    const auto producers = problem_.producers(object);
    if (producers.empty()) return false;
    if (depth == 0) {
      cut_off_ = true;  // a deeper limit might make it
      return false;
    }
    if (deadline_.passed()) return false;
    ++result_.expanded;
    on_path_.insert(object);
    for (const auto unit : producers) {
      const std::size_t tree_size = tree_.size();
      const auto solved_before = solved_;
      bool all = true;
      for (const auto input : problem_.explored_inputs(unit)) {
        if (!solve(input, depth - 1)) {
          all = false;
          break;
        }
      }
      if (all) {
        if (std::find(tree_.begin(), tree_.end(), unit) == tree_.end()) tree_.push_back(unit);
        solved_.insert(object);
        on_path_.erase(object);
        return true;
      }
      tree_.resize(tree_size);  // backtrack: what this producer's inputs made is not used
      solved_ = solved_before;
    }
    on_path_.erase(object);
    return false;
  }

  std::vector<std::size_t> tree() const { return tree_; }
  /// Whether the depth limit stopped the pass anywhere: an object with producers was met
  /// with no depth left. A pass that failed without it fails at every deeper limit too.
  bool cut_off() const { return cut_off_; }

 private:
  const Problem& problem_;
  SearchResult& result_;
  bool grounded_;
  Deadline& deadline_;
  std::unordered_set<std::size_t> on_path_, solved_;
  std::vector<std::size_t> tree_;  // post-order
  bool cut_off_ = false;
};

SearchResult iterative_deepening(const Problem& problem, std::size_t goal, const Options& options) {
  SearchResult result;
  if (problem.in_kitchen(goal)) {
    result.outcome = SearchResult::Outcome::found;
    return result;
  }
  Deadline deadline(options.time_limit);
  for (std::size_t depth = 1; depth <= options.max_depth; ++depth) {
    DepthLimitedSearch pass(problem, result, options.grounded, deadline);
    if (pass.solve(goal, depth)) {
      result.outcome = SearchResult::Outcome::found;
      result.units = pass.tree();
      result.depth = depth;
      return result;
    }
    if (deadline.passed()) {
      result.outcome = SearchResult::Outcome::time_limit;
      result.depth = depth - 1;  // the last limit searched in full
      return result;
    }
    // Nothing was cut off by the limit: a deeper one searches the same, and fails the same.
    // (How many objects a pass expands says nothing of this: a deeper limit can make an
    // input by its first producer where a shallower one tried, and expanded, all the others.)
    if (!pass.cut_off()) {
      result.depth = depth;
      return result;
    }
  }
  result.outcome = SearchResult::Outcome::depth_limit;
  result.depth = options.max_depth;
  return result;
}

/// Knuth's generalisation of Dijkstra's algorithm to AND-OR graphs: an object costs the
/// least of its producers, a unit 1 plus what its explored inputs cost. Objects are settled
/// in order of cost, and a unit counts only once every explored input is settled, so the
/// tree never leans on a loop: its steps can be done in order from the kitchen.
SearchResult knuth_tree(const Problem& problem, std::size_t goal, Cost cost_kind) {
  SearchResult result;
  const Foon& foon = problem.foon();
  const std::size_t objects = foon.object_count();
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> cost(objects, infinity);
  std::vector<std::size_t> best_unit(objects, SIZE_MAX);
  std::vector<bool> settled(objects, false);
  std::vector<std::size_t> pending(foon.unit_count());
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) pending[unit] = problem.explored_input_count(unit);
  std::vector<double> unit_cost(foon.unit_count());
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) unit_cost[unit] = step_cost(problem, unit, cost_kind);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier;
  for (std::size_t object = 0; object < objects; ++object) {
    if (problem.in_kitchen(object)) {
      cost[object] = 0;
      frontier.emplace(0.0, object);
    }
  }
  while (!frontier.empty()) {
    const auto [object_cost, object] = frontier.top();
    frontier.pop();
    if (settled[object] || object_cost > cost[object]) continue;
    settled[object] = true;
    ++result.expanded;
    if (object == goal) break;
    for (const auto unit : problem.explored_consumers(object)) {
      unit_cost[unit] += object_cost;
      if (--pending[unit] > 0) continue;
      for (const auto output : problem.outputs(unit)) {
        if (settled[output] || problem.bare(output)) continue;
        if (unit_cost[unit] < cost[output]) {
          cost[output] = unit_cost[unit];
          best_unit[output] = unit;
          frontier.emplace(cost[output], output);
        }
      }
    }
  }
  if (!settled[goal]) return result;
  // The tree: the best unit of each object needed, inputs before the units that use them
  // (a post-order walk, with its own stack: trees can be deeper than the call stack).
  std::vector<bool> done(objects, false);
  std::unordered_set<std::size_t> in_tree;
  std::vector<std::pair<std::size_t, Sources::iterator>> stack;  // (object, its best unit's next input)
  const auto visit = [&](std::size_t object) {
    done[object] = true;
    stack.emplace_back(object, problem.explored_inputs(best_unit[object]).begin());
  };
  if (!problem.in_kitchen(goal)) visit(goal);
  while (!stack.empty()) {
    auto& [object, next] = stack.back();
    const std::size_t unit = best_unit[object];
    if (next != problem.explored_inputs(unit).end()) {
      const std::size_t input = *next++;
      if (!done[input] && !problem.in_kitchen(input)) visit(input);
      continue;
    }
    if (in_tree.insert(unit).second) result.units.push_back(unit);
    stack.pop_back();
  }
  result.outcome = SearchResult::Outcome::found;
  return result;
}

SearchResult optimal_tree(const Problem& problem, std::size_t goal, const Options& options) {
  std::vector<double> unit_cost(problem.foon().unit_count());
  for (std::size_t unit = 0; unit < unit_cost.size(); ++unit) unit_cost[unit] = step_cost(problem, unit, options.cost);
  Deadline deadline(options.time_limit);
  const MinimalTree tree = minimal_tree(problem, goal, unit_cost, deadline, options.assists, options.proof_effort);
  SearchResult result;
  result.outcome = tree.found    ? SearchResult::Outcome::found
                   : tree.proved ? SearchResult::Outcome::no_tree
                                 : SearchResult::Outcome::time_limit;
  result.units = tree.units;
  result.handed = tree.handed;
  result.proved = tree.proved;
  result.lower_bound = tree.lower_bound;
  result.landmarks = tree.landmarks;
  result.expanded = tree.relevant_objects;
  return result;
}

SearchResult search(const Problem& problem, std::size_t goal, Method method, const Options& options) {
  switch (method) {
    case Method::bfs:
      return breadth_first(problem, goal, first_producer);
    case Method::success_rate:
      return breadth_first(problem, goal, highest_success_rate);
    case Method::fewest_inputs:
      return breadth_first(problem, goal, fewest_inputs);
    case Method::ids:
      return iterative_deepening(problem, goal, options);
    case Method::optimal:
      return optimal_tree(problem, goal, options);
    case Method::knuth:
      return knuth_tree(problem, goal, options.cost);
  }
  return {};
}

}  // namespace

double step_cost(const Problem& problem, std::size_t unit, Cost cost) {
  if (cost == Cost::steps) return 1.0;
  if (problem.by_human(unit)) return 0.0;
  return -std::log(std::max(problem.success_rate(unit), 0.01));
}

double robot_success(const Problem& problem, const SearchResult& tree) {
  double success = 1.0;
  for (const auto unit : tree.units) {
    if (problem.by_human(unit) || std::count(tree.handed.begin(), tree.handed.end(), unit) > 0) continue;
    success *= problem.success_rate(unit);
  }
  return success;
}

const std::vector<MethodInfo>& methods() {
  static const std::vector<MethodInfo> table = {
      {Method::ids, "ids", "", "iterative deepening search (the paper's IV.A)"},
      {Method::success_rate, "success-rate", "h1", "greedy: the producer whose motion succeeds most often"},
      {Method::fewest_inputs, "fewest-inputs", "h2", "greedy: the producer with the fewest inputs"},
      {Method::bfs, "bfs", "", "the course's reference breadth-first search (first producer)"},
      {Method::optimal, "optimal", "", "the fewest distinct steps (or --cost success), executable, proved"},
      {Method::knuth, "knuth", "", "Knuth's sum-cost search: linear; a shared step counts once per use"},
  };
  return table;
}

std::optional<Method> parse_method(std::string_view name) {
  for (const auto& info : methods()) {
    if (name == info.name || (!info.alias.empty() && name == info.alias)) return info.method;
  }
  return std::nullopt;
}

const MethodInfo& method_info(Method method) {
  for (const auto& info : methods()) {
    if (info.method == method) return info;
  }
  return methods().front();
}

SearchResult find_task_tree(const Problem& problem, std::size_t goal, Method method, const Options& options) {
  SearchResult result = search(problem, goal, method, options);
  if (options.prune && result.outcome == SearchResult::Outcome::found) {
    result.units = prune_tree(problem, goal, result.units);
  }
  return result;
}

}  // namespace foon::search
