#include "foon/query/search_request.h"

#include <algorithm>
#include <cmath>

#include "foon/util/diagnostics.h"
#include "foon/util/enum_names.h"

namespace foon::retrieve {

namespace {

constexpr EnumNames<RequestPart, 6> options{{{
    {RequestPart::assist, "--assist"},
    {RequestPart::method_optimal, "--method optimal"},
    {RequestPart::cost_success, "--cost success"},
    {RequestPart::time_limit, "--time-limit"},
    {RequestPart::max_depth, "--max-depth"},
    {RequestPart::rates_given_by, "--motions FILE gives each motion's (motion<TAB>rate lines)"},
}}};

constexpr EnumNames<RequestPart, 6> keywords{{{
    {RequestPart::assist, "assist"},
    {RequestPart::method_optimal, "method='optimal'"},
    {RequestPart::cost_success, "cost='success'"},
    {RequestPart::time_limit, "time_limit"},
    {RequestPart::max_depth, "max_depth"},
    {RequestPart::rates_given_by, "the Retriever's motions give each motion's (motion.txt, or a dict)"},
}}};

}  // namespace

std::string option_spelling(RequestPart part) {
  return options.name(part);
}

std::string keyword_spelling(RequestPart part) {
  return keywords.name(part);
}

SearchRequest checked(SearchRequest request, RequestSpelling spell) {
  const auto limit = [](double value) { return std::to_string(static_cast<long long>(value)); };
  if (!(request.options.time_limit >= 0 && request.options.time_limit <= most_seconds)) {
    throw RequestError(spell(RequestPart::time_limit) + ": a number of seconds from 0 to " + limit(most_seconds));
  }
  if (request.options.max_depth < 1 || request.options.max_depth > most_depth) {
    throw RequestError(spell(RequestPart::max_depth) + ": from 1 to " + std::to_string(most_depth));
  }
  if (request.assist) {
    if (*request.assist > most_assists) {
      throw RequestError(spell(RequestPart::assist) + ": from 0 to " + std::to_string(most_assists));
    }
    const bool only_optimal = std::all_of(request.methods.begin(), request.methods.end(),
                                          [](search::Method m) { return m == search::Method::optimal; });
    if (!only_optimal) {
      throw RequestError(spell(RequestPart::assist) + " goes with " + spell(RequestPart::method_optimal) + " only");
    }
    if (request.cost_given && request.options.cost != search::Cost::success) {
      throw RequestError(spell(RequestPart::assist) + " goes with " + spell(RequestPart::cost_success) +
                         " (the chance that the robot's steps succeed)");
    }
    request.methods = {search::Method::optimal};
    request.options.cost = search::Cost::success;
  }
  if (request.methods.empty()) {
    for (const auto& info : search::methods()) request.methods.push_back(info.method);
  }
  return request;
}

std::optional<std::string> success_rates_problem(const SearchRequest& request, bool rates_given,
                                                 RequestSpelling spell) {
  if (!request.assist || rates_given) return std::nullopt;
  return spell(RequestPart::assist) +
         " weighs each step by its success rate, and none is given: " + spell(RequestPart::rates_given_by) +
         ", or the FOON's own (an M line's rate, an annotation's success_rate); without any, every robot step "
         "would count as sure to fail";
}

}  // namespace foon::retrieve
