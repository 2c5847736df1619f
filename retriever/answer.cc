#include "retriever/answer.h"

#include <chrono>

namespace foon::retrieve {

Answer answer_goal(const search::Problem& problem, const ResolvedGoal& goal, const AnswerRequest& request) {
  Answer answer;
  answer.goal = &goal;
  answer.method = request.method;
  answer.cost = request.options.cost;
  const auto start = std::chrono::steady_clock::now();
  search::TimeBudget budget(request.options.time_limit, request.clock);
  // A search with the time that is left; none once it is spent.
  const auto timed_search = [&](search::Options options) {
    const auto limit = budget.for_next_search();
    if (!limit) {
      search::SearchResult none;
      none.outcome = search::SearchResult::Outcome::time_limit;
      return none;
    }
    options.time_limit = *limit;
    return search::find_task_tree(problem, *goal.object, request.method, options);
  };
  answer.substitutes_allowed = request.substitute;
  if (!request.assist) {
    answer.result = timed_search(request.options);
    answer.check = search::check_tree(problem, *goal.object, answer.result.units);
  } else {
    answer.assist_mode = true;
    for (std::size_t m = 0; m <= *request.assist; ++m) {
      search::Options with_assists = request.options;
      with_assists.assists = m;
      AssistedTree tree;
      tree.human_steps = m;
      tree.result = timed_search(with_assists);
      tree.check = search::check_tree(problem, *goal.object, tree.result.units);
      tree.success = search::robot_success(problem, tree.result);
      answer.assisted.push_back(std::move(tree));
      const search::SearchResult& found = answer.assisted.back().result;
      if (found.outcome != search::SearchResult::Outcome::found || m >= found.units.size()) break;
    }
    answer.result = answer.assisted.front().result;
    answer.check = answer.assisted.front().check;
  }
  if (request.substitute && !answer.executable()) {
    if (auto tree = search_with_substitutes(problem, goal, request.inputs, request.method, request.options, &budget)) {
      answer.substituted = tree->world;
      answer.result = tree->result;
      answer.check = tree->check;
    }
  }
  answer.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return answer;
}

}  // namespace foon::retrieve
