// The rules of a retrieval request (foon/query/search_request.h), as foon-retrieve and
// Python both have them checked, each in its own words.

#include "foon/query/search_request.h"

#include <gtest/gtest.h>

#include <cmath>

#include "foon/util/diagnostics.h"

namespace foon::retrieve {
namespace {

std::string refusal(const SearchRequest& request, RequestSpelling spell) {
  try {
    (void)checked(request, spell);
  } catch (const RequestError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SearchRequest, AssistIsOptimalByTheChanceOfSuccess) {
  SearchRequest request;
  request.assist = 2;
  const SearchRequest searched = checked(request, option_spelling);
  EXPECT_EQ(searched.methods, std::vector<search::Method>{search::Method::optimal});
  EXPECT_EQ(searched.options.cost, search::Cost::success);
}

TEST(SearchRequest, NoMethodNamedIsEveryMethod) {
  EXPECT_EQ(checked({}, option_spelling).methods.size(), search::methods().size());
}

TEST(SearchRequest, EachFrontEndIsToldInItsOwnWords) {
  SearchRequest with_bfs;
  with_bfs.assist = 1;
  with_bfs.methods = {search::Method::bfs};
  EXPECT_EQ(refusal(with_bfs, option_spelling), "--assist goes with --method optimal only");
  EXPECT_EQ(refusal(with_bfs, keyword_spelling), "assist goes with method='optimal' only");

  SearchRequest by_steps;
  by_steps.assist = 1;
  by_steps.cost_given = true;
  EXPECT_EQ(refusal(by_steps, keyword_spelling),
            "assist goes with cost='success' (the chance that the robot's steps succeed)");

  SearchRequest too_long;
  too_long.options.time_limit = most_seconds + 1;
  EXPECT_EQ(refusal(too_long, keyword_spelling), "time_limit: a number of seconds from 0 to 1000000");
  too_long.options.time_limit = std::nan("");
  EXPECT_EQ(refusal(too_long, option_spelling), "--time-limit: a number of seconds from 0 to 1000000");

  SearchRequest too_many;
  too_many.assist = most_assists + 1;
  EXPECT_EQ(refusal(too_many, keyword_spelling), "assist: from 0 to 1000000");
  SearchRequest no_depth;
  no_depth.options.max_depth = 0;
  EXPECT_EQ(refusal(no_depth, option_spelling), "--max-depth: from 1 to 1000000");
}

TEST(SearchRequest, AssistNeedsSuccessRates) {
  SearchRequest request;
  request.assist = 1;
  EXPECT_EQ(success_rates_problem(request, true, option_spelling), std::nullopt);
  EXPECT_EQ(success_rates_problem({}, false, option_spelling), std::nullopt);
  EXPECT_EQ(*success_rates_problem(request, false, option_spelling),
            "--assist weighs each step by its success rate, and none is given: --motions FILE gives each motion's "
            "(motion<TAB>rate lines), or the FOON's own (an M line's rate, an annotation's success_rate); without "
            "any, every robot step would count as sure to fail");
}

}  // namespace
}  // namespace foon::retrieve
