#pragma once
/// How a retrieval searches (the methods, their options, --assist, --substitute), and the
/// rules a request must keep, checked here once for foon-retrieve and Python alike: the
/// limits of request_limits.h, which options go together, and what needs success rates.
/// Each front end names the parts in its own words (RequestSpelling): "--cost success" on
/// the command line, "cost='success'" in Python.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "foon/query/request_limits.h"
#include "foon/search/search.h"

namespace foon::retrieve {

/// The parts of a request that its messages name.
enum class RequestPart { assist, method_optimal, cost_success, time_limit, max_depth, rates_given_by };
using RequestSpelling = std::string (*)(RequestPart part);
/// foon-retrieve's words: "--assist", "--method optimal", "--motions FILE gives ...".
std::string option_spelling(RequestPart part);
/// Python's retrieve() keywords: "assist", "method='optimal'", "the Retriever's motions give ...".
std::string keyword_spelling(RequestPart part);

/// The search's options as a request has them unless it says otherwise: each goal given
/// default_time_limit seconds by each method.
inline search::Options default_search_options() {
  search::Options options;
  options.time_limit = default_time_limit;
  return options;
}

struct SearchRequest {
  std::vector<search::Method> methods;  ///< none: every method
  search::Options options = default_search_options();
  std::optional<std::size_t> assist;  ///< --assist N
  bool substitute = false;            ///< --substitute
  bool cost_given = false;            ///< options.cost was asked for (else --assist chooses it)
};

/// The request as it is searched: every method when none is named; with --assist, optimal
/// by the chance of success. Throws RequestError, in spell's words, for a number past its
/// limit or options that do not go together.
SearchRequest checked(SearchRequest request, RequestSpelling spell);

/// Why the request cannot be answered without success rates (--assist weighs each step by
/// its own), or nothing when it can: rates_given says whether the motions or the FOON's
/// units give any.
std::optional<std::string> success_rates_problem(const SearchRequest& request, bool rates_given, RequestSpelling spell);

}  // namespace foon::retrieve
