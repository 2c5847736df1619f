#pragma once
/// One goal answered by one method: the search, its check, and what the options add to it
/// (--assist: a tree for each number of steps handed over; --substitute: a tree with
/// substitutes when there is no executable one without).

#include <optional>

#include "retriever/report.h"
#include "retriever/substitutes.h"

namespace foon::retrieve {

struct AnswerRequest {
  search::Method method = search::Method::optimal;
  search::Options options;
  std::optional<std::size_t> assist;  ///< --assist N
  bool substitute = false;            ///< --substitute
  const SearchInputs& inputs;         ///< what a substituted FOON is searched with
};

Answer answer_goal(const search::Problem& problem, const ResolvedGoal& goal, const AnswerRequest& request);

}  // namespace foon::retrieve
