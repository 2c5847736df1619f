// One goal answered: --assist stops at the tree's number of steps whatever N is, and
// --time-limit is one limit for every search of the goal (the tree, each number of steps
// handed over, each choice of substitutes), on a clock the test moves itself.

#include "foon/query/answer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "foon/formats/formats.h"
#include "foon/meaning/wordnet.h"

namespace foon::retrieve {
namespace {

// Alone the robot washes and tosses (0.8 each); with a step handed over, shredding (0.1) by
// hand and mixing (0.95) does better. Every tree has 2 steps.
constexpr const char* salad_foon =
    "O\tlettuce\t0\nS\twhole\nM\twash\t<Assumed>\trobot\t0.8\nO\tlettuce\t0\nS\tclean\n//\n"
    "O\tlettuce\t0\nS\tclean\nM\ttoss\t<Assumed>\trobot\t0.8\nO\tsalad\t0\nS\ttossed\n//\n"
    "O\tlettuce\t0\nS\twhole\nM\tshred\t<Assumed>\trobot\t0.1\nO\tlettuce\t0\nS\tshredded\n//\n"
    "O\tlettuce\t0\nS\tshredded\nM\tmix\t<Assumed>\trobot\t0.95\nO\tsalad\t0\nS\ttossed\n//\n";

/// A clock that moves on by `step` each time it is read.
search::TimeBudget::Clock moving_clock(double step) {
  auto now = std::make_shared<std::chrono::steady_clock::time_point>();
  return [now, step] {
    *now += std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(step));
    return *now;
  };
}

struct Salad {
  Foon foon = read_text(salad_foon, "salad.txt", ObjectModel::assignment).foon;
  std::vector<AssignmentObject> kitchen = {{"lettuce", {"whole"}, {}, {}}};
  std::set<std::string> utensils;
  std::map<std::string, double> rates;
  search::Problem problem{foon, kitchen, utensils, rates};
  SearchInputs inputs{kitchen, utensils, rates};
  ResolvedGoal goal = resolve_goal(foon, {{"salad", {"tossed"}, {}, {}}, false, "goals.json"});

  AnswerRequest request(std::optional<std::size_t> assist, double seconds = 0) const {
    search::Options options;
    options.cost = search::Cost::success;
    options.time_limit = seconds;
    return {search::Method::optimal, options, assist, false, inputs};
  }
};

TEST(Answer, AssistsPastTheTreesStepsAddNothingAndAreNotSearched) {
  const Salad salad;
  ASSERT_TRUE(salad.goal.object);
  for (const std::size_t n : {2u, 5u, 1000000u}) {
    const Answer answer = answer_goal(salad.problem, salad.goal, salad.request(n));
    ASSERT_EQ(answer.assisted.size(), 3u) << n;  // 0, 1 and 2 steps handed over
    EXPECT_DOUBLE_EQ(answer.assisted[0].success, 0.8 * 0.8);
    EXPECT_DOUBLE_EQ(answer.assisted[1].success, 0.95);
    EXPECT_DOUBLE_EQ(answer.assisted[2].success, 1);
  }
  EXPECT_EQ(answer_goal(salad.problem, salad.goal, salad.request(1)).assisted.size(), 2u);
}

// The clock moves 40 s at each reading: the budget starts at 40, the tree for no step
// handed over starts at 80 (40 s of 100 spent), the one for one step at 120 (80 s), and
// at 160 the time is spent: no search starts for two steps.
TEST(Answer, TheTimeLimitIsOneForEverySearchOfTheGoal) {
  const Salad salad;
  AnswerRequest request = salad.request(5, 100);
  request.clock = moving_clock(40);
  const Answer answer = answer_goal(salad.problem, salad.goal, request);
  ASSERT_EQ(answer.assisted.size(), 3u);
  EXPECT_EQ(answer.assisted[0].result.outcome, search::SearchResult::Outcome::found);
  EXPECT_EQ(answer.assisted[1].result.outcome, search::SearchResult::Outcome::found);
  EXPECT_EQ(answer.assisted[2].result.outcome, search::SearchResult::Outcome::time_limit);
  EXPECT_EQ(answer.assisted[2].result.units.size(), 0u);
  // Without a limit the clock is never a reason to stop.
  AnswerRequest unlimited = salad.request(5);
  unlimited.clock = moving_clock(1e9);
  EXPECT_EQ(answer_goal(salad.problem, salad.goal, unlimited).assisted.back().result.outcome,
            search::SearchResult::Outcome::found);
}

// A salad with olive oil, which the kitchen lacks: its tree needs vegetable oil for it, but
// once the time is spent by the search without a substitute, none is tried.
TEST(Answer, NoSubstituteIsSearchedOnceTheGoalsTimeIsSpent) {
  ASSERT_TRUE(WordNet::instance().available()) << WordNet::instance().missing_note();
  const Foon foon = read_text(
                        "O\tbottle\t0\nS\tcontains\t{olive oil}\nO\tolive oil\t0\nS\tliquid\nS\tin\t[bottle]\n"
                        "O\tbowl\t0\nM\tpour\t<Assumed>\nO\tbowl\t0\nS\tcontains\t{olive oil}\n//\n",
                        "oil.txt", ObjectModel::assignment)
                        .foon;
  const std::vector<AssignmentObject> kitchen = {
      {"bottle", {}, {"vegetable oil"}, {}}, {"vegetable oil", {"liquid"}, {}, "bottle"}, {"bowl", {}, {}, {}}};
  const std::set<std::string> utensils;
  const std::map<std::string, double> rates;
  const search::Problem problem(foon, kitchen, utensils, rates);
  const SearchInputs inputs{kitchen, utensils, rates};
  const ResolvedGoal goal = resolve_goal(foon, {{"bowl", {}, {"olive oil"}, {}}, false, "goals.json"});
  ASSERT_TRUE(goal.object);
  search::Options options;
  options.time_limit = 100;
  AnswerRequest enough{search::Method::bfs, options, std::nullopt, true, inputs};
  enough.clock = moving_clock(1);
  EXPECT_TRUE(answer_goal(problem, goal, enough).substituted);
  AnswerRequest spent{search::Method::bfs, options, std::nullopt, true, inputs};
  // 60 s a reading: the first search starts with 40 s of 100 left, the next would start past them.
  spent.clock = moving_clock(60);
  const Answer answer = answer_goal(problem, goal, spent);
  EXPECT_FALSE(answer.substituted);
  EXPECT_FALSE(answer.executable());
  EXPECT_EQ(answer.substitutes_note, "--substitute had no time left (--time-limit) to try its 1 set of substitutes");
}

// A tree the time limit stopped the proof of says what the search proved of every tree.
TEST(Answer, ATreeNotProvedSaysTheBoundTheSearchProved) {
  const Salad salad;
  Answer answer = answer_goal(salad.problem, salad.goal, salad.request(std::nullopt));
  ASSERT_TRUE(answer.result.proved);
  EXPECT_EQ(answer.plain_verdict(salad.problem), "executable, 2 steps, the likeliest to succeed (proved)");
  EXPECT_FALSE(answer.cut_short());
  answer.result.proved = false;
  EXPECT_TRUE(answer.cut_short());  // a warning, which -q does not silence
  answer.time_limit = 10;
  answer.result.lower_bound = -std::log(0.9);
  EXPECT_EQ(answer.plain_verdict(salad.problem),
            "executable, 2 steps, the likeliest to succeed found within the time limit of 10 s (--time-limit), not "
            "proved; none succeeds more often than 0.9");
  answer.cost = search::Cost::steps;
  answer.result.lower_bound = 1.2;  // a bound in whole steps: 2
  answer.time_limit = 0.5;
  EXPECT_EQ(answer.plain_verdict(salad.problem),
            "executable, 2 steps, at least 2: the fewest found within the time limit of 0.5 s (--time-limit), not "
            "proved");
  const auto json = nlohmann::json::parse(json_text(salad.problem, answer));
  EXPECT_EQ(json["proved"], false);
  EXPECT_EQ(json["at_least_steps"], 2);
}

}  // namespace
}  // namespace foon::retrieve
