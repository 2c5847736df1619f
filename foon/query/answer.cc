#include "foon/query/answer.h"

#include <chrono>
#include <optional>
#include <utility>

#include "foon/util/parallel.h"

namespace foon::retrieve {

bool has_own_success_rates(const Foon& foon) {
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    if (foon.motion(unit).success_rate != no_label) return true;
  }
  return false;
}

Answer answer_goal(const search::Problem& problem, const ResolvedGoal& goal, const AnswerRequest& request) {
  Answer answer;
  answer.goal = &goal;
  answer.method = request.method;
  answer.cost = request.options.cost;
  answer.time_limit = request.options.time_limit;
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
    TriedSubstitutes tried;
    if (auto tree =
            search_with_substitutes(problem, goal, request.inputs, request.method, request.options, &budget, &tried)) {
      answer.substituted = tree->world;
      answer.result = tree->result;
      answer.check = tree->check;
    } else {
      answer.substitutes_note = substitutes_tried(problem, goal, request.inputs, tried);
    }
  }
  answer.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return answer;
}

namespace {

/// Whether answer a is better than b (see answer_any).
bool better(const Answer& a, const Answer& b) {
  using Outcome = search::SearchResult::Outcome;
  if (a.executable() != b.executable()) return a.executable();
  const bool a_found = a.result.outcome == Outcome::found, b_found = b.result.outcome == Outcome::found;
  if (a_found != b_found) return a_found;
  return a.result.units.size() < b.result.units.size();
}

}  // namespace

Answer answer_any(const search::Problem& problem, const ResolvedGoal& goal, const AnswerRequest& request) {
  std::optional<Answer> best;
  for (const auto candidate : goal.candidates) {
    ResolvedGoal one = goal;
    one.object = candidate;
    Answer answer = answer_goal(problem, one, request);
    answer.goal = &goal;  // (one ends here: the answer names the goal, and its node)
    answer.chosen_object = candidate;
    if (!best || better(answer, *best)) best = std::move(answer);
  }
  return best ? std::move(*best) : answer_goal(problem, goal, request);
}

std::vector<Answer> answer_all(const search::Problem& problem, const std::vector<ResolvedGoal>& goals,
                               const SearchRequest& request, const SearchInputs& inputs, std::size_t threads) {
  std::vector<std::pair<const ResolvedGoal*, search::Method>> asked;
  for (const auto& goal : goals) {
    if (!goal.object) continue;
    for (const auto method : request.methods) asked.emplace_back(&goal, method);
  }
  std::vector<std::optional<Answer>> found(asked.size());
  parallel_for(asked.size(), threads, [&](std::size_t i) {
    const auto& [goal, method] = asked[i];
    const AnswerRequest one{method, request.options, request.assist, request.substitute, inputs};
    found[i] = goal->request.any ? answer_any(problem, *goal, one) : answer_goal(problem, *goal, one);
  });
  std::vector<Answer> answers;
  answers.reserve(found.size());
  for (auto& answer : found) answers.push_back(std::move(*answer));
  return answers;
}

}  // namespace foon::retrieve
