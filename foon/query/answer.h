#pragma once
/// One goal answered by one method: the search, its check, and what the options add to it
/// (--assist: a tree for each number of steps handed over; --substitute: a tree with
/// substitutes when there is no executable one without). Every search of one answer shares
/// the one --time-limit (search::TimeBudget).

#include <chrono>
#include <optional>

#include "foon/query/report.h"
#include "foon/query/search_request.h"
#include "foon/query/substitutes.h"
#include "foon/search/deadline.h"

namespace foon::retrieve {

struct AnswerRequest {
  search::Method method = search::Method::optimal;
  search::Options options;
  std::optional<std::size_t> assist;                                 ///< --assist N
  bool substitute = false;                                           ///< --substitute
  const SearchInputs& inputs;                                        ///< what a substituted FOON is searched with
  search::TimeBudget::Clock clock = std::chrono::steady_clock::now;  ///< for --time-limit
};

/// --assist N asks for a tree for each number of steps handed over from 0 to N; past the
/// number of steps of the tree found, every step is handed over already (the chance is 1)
/// and more cannot change it, so the trees stop there: N costs no more than the tree does.

/// Whether any unit of the FOON carries its own success rate (a weighted FOON's): without
/// one, and without motion rates, an assist request is refused (every robot step would
/// weigh as sure to fail), by foon-retrieve and by Python's retrieve(assist=...) alike.
bool has_own_success_rates(const Foon& foon);

Answer answer_goal(const search::Problem& problem, const ResolvedGoal& goal, const AnswerRequest& request);
/// --any: the best of the answers for each of the goal's candidates (an executable tree
/// before one that is not, a tree before none, then the fewest steps; the first of equals).
Answer answer_any(const search::Problem& problem, const ResolvedGoal& goal, const AnswerRequest& request);

/// Every goal that has an object node, by every method of the request (methods as
/// checked() gives them), goal by goal and the methods in the order asked. Each answer is
/// searched on its own (the problem is shared, never changed), on up to `threads` threads:
/// the answers are the same for any number, but for what a time limit cuts short.
std::vector<Answer> answer_all(const search::Problem& problem, const std::vector<ResolvedGoal>& goals,
                               const SearchRequest& request, const SearchInputs& inputs, std::size_t threads);

}  // namespace foon::retrieve
