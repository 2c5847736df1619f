#pragma once
/// The answers of foon-retrieve: one per goal and method, checked, and written as the
/// course's task-tree text, JSON, a plan for people, or DOT; and the summary table.

#include <string>
#include <vector>

#include "foon/search/search.h"
#include "foon/search/task_tree.h"
#include "retriever/goals.h"

namespace foon::retrieve {

struct Answer {
  const ResolvedGoal* goal = nullptr;
  search::Method method = search::Method::bfs;
  search::SearchResult result;
  search::Cost cost = search::Cost::steps;
  search::TreeCheck check;
  double seconds = 0;

  /// A tree whose steps can be done in order from the kitchen.
  bool executable() const;
  /// One line for people: "executable, 7 steps", "not executable: ... wait on each other".
  std::string verdict(const search::Problem& problem) const;
};

enum class Order { reference, execution };

/// The course's layout, units in the reference order or in execution order.
std::string course_text(const search::Problem& problem, const Answer& answer, Order order);
std::string plan_text(const search::Problem& problem, const Answer& answer);
std::string json_text(const search::Problem& problem, const Answer& answer);
std::string dot_text(const search::Problem& problem, const Answer& answer);

/// Units per goal (rows) and method (columns); "!" marks a tree that is not executable,
/// "-" no tree. With paper, the paper's Table I beside it, "=" on matching cells.
std::string summary_table(const std::vector<Answer>& answers, const std::vector<search::Method>& methods,
                          const std::vector<ResolvedGoal>& goals, bool paper);

}  // namespace foon::retrieve
