#include "foon/search/search.h"

#include <gtest/gtest.h>

#include "foon/formats/formats.h"
#include "foon/search/task_tree.h"

namespace foon::search {
namespace {

// Tea: boil water (two ways: by kettle, or by pot, whose motion succeeds more often and
// which takes fewer inputs), then pour it into a cup holding a tea bag.
constexpr const char* tea =
    "O\twater\t0\nS\tcold\nS\tin\t[kettle]\nO\tstove\t0\nS\ton\nM\tboil\t<Assumed>\nO\twater\t0\nS\thot\nS\tin\t["
    "kettle]\n//\n"
    "O\twater\t0\nS\tcold\nS\tin\t[pot]\nM\theat\t<Assumed>\nO\twater\t0\nS\thot\nS\tin\t[kettle]\n//\n"
    "O\twater\t0\nS\thot\nS\tin\t[kettle]\nO\tcup\t0\nS\tcontains\t{tea bag}\nM\tpour\t<Assumed>\n"
    "O\ttea\t0\nS\tbrewed\nS\tin\t[cup]\n//\n";

struct Fixture {
  Foon foon;
  std::vector<AssignmentObject> kitchen;
  std::set<std::string> utensils;
  std::map<std::string, double> rates;

  explicit Fixture(const std::string& text) : foon(read_text(text, "t.txt", ObjectModel::assignment).foon) {}
  Problem problem() const { return Problem(foon, kitchen, utensils, rates); }
  std::size_t object(const AssignmentObject& o) const { return *foon.find_object(o); }
};

const AssignmentObject tea_goal{"tea", {"brewed"}, {}, "cup"};

Fixture tea_fixture() {
  Fixture f(tea);
  f.kitchen = {{"water", {"cold"}, {}, "kettle"},
               {"water", {"cold"}, {}, "pot"},
               {"stove", {"on"}, {}, {}},
               {"cup", {}, {"tea bag"}, {}}};
  f.rates = {{"boil", 0.5}, {"heat", 0.8}, {"pour", 0.9}};
  return f;
}

std::vector<std::string> motions(const Problem& problem, const std::vector<std::size_t>& units) {
  std::vector<std::string> names;
  for (const auto unit : units) names.push_back(problem.foon().unit(unit).motion.label);
  return names;
}

TEST(FindTaskTree, BreadthFirstTakesTheFirstProducerAndListsUnitsInReverseDiscoveryOrder) {
  const Fixture f = tea_fixture();
  const Problem problem = f.problem();
  const auto result = find_task_tree(problem, f.object(tea_goal), Method::bfs);
  EXPECT_EQ(motions(problem, result.units), (std::vector<std::string>{"boil", "pour"}));
}

TEST(FindTaskTree, TheGreedyHeuristicsChooseAmongProducers) {
  const Fixture f = tea_fixture();
  const Problem problem = f.problem();
  EXPECT_EQ(motions(problem, find_task_tree(problem, f.object(tea_goal), Method::success_rate).units),
            (std::vector<std::string>{"heat", "pour"}));
  EXPECT_EQ(motions(problem, find_task_tree(problem, f.object(tea_goal), Method::fewest_inputs).units),
            (std::vector<std::string>{"heat", "pour"}));
}

TEST(FindTaskTree, TiesGoToTheFirstInFoonOrder) {
  Fixture f = tea_fixture();
  f.rates["heat"] = 0.5;  // as likely as boil
  const Problem problem = f.problem();
  EXPECT_EQ(motions(problem, find_task_tree(problem, f.object(tea_goal), Method::success_rate).units),
            (std::vector<std::string>{"boil", "pour"}));
}

TEST(FindTaskTree, IterativeDeepeningAndOptimalGiveTreesInPostOrder) {
  const Fixture f = tea_fixture();
  const Problem problem = f.problem();
  for (const auto method : {Method::ids, Method::optimal}) {
    const auto result = find_task_tree(problem, f.object(tea_goal), method);
    EXPECT_EQ(result.outcome, SearchResult::Outcome::found);
    EXPECT_EQ(motions(problem, result.units), (std::vector<std::string>{"boil", "pour"}));
  }
  EXPECT_EQ(find_task_tree(problem, f.object(tea_goal), Method::ids).depth, 2u);
}

TEST(FindTaskTree, AGoalInTheKitchenNeedsNoStep) {
  Fixture f = tea_fixture();
  f.kitchen.push_back(tea_goal);
  const Problem problem = f.problem();
  for (const auto& info : methods()) {
    const auto result = find_task_tree(problem, f.object(tea_goal), info.method);
    EXPECT_EQ(result.outcome, SearchResult::Outcome::found) << info.name;
    EXPECT_TRUE(result.units.empty()) << info.name;
    EXPECT_TRUE(check_tree(problem, f.object(tea_goal), result.units).executable) << info.name;
  }
}

TEST(FindTaskTree, AnUnreachableGoalHasNoTree) {
  Fixture f = tea_fixture();
  f.kitchen.pop_back();  // no cup with a tea bag
  const Problem problem = f.problem();
  for (const auto method : {Method::ids, Method::optimal}) {
    EXPECT_EQ(find_task_tree(problem, f.object(tea_goal), method).outcome, SearchResult::Outcome::no_tree);
  }
  // The breadth-first searches return what they found; the check says what is missing.
  const auto bfs = find_task_tree(problem, f.object(tea_goal), Method::bfs);
  const auto check = check_tree(problem, f.object(tea_goal), bfs.units);
  EXPECT_FALSE(check.complete);
  EXPECT_EQ(check.missing, std::vector<std::size_t>{f.object({"cup", {}, {"tea bag"}, {}})});
}

TEST(FindTaskTree, TheDepthLimitIsReportedAsSuch) {
  const Fixture f = tea_fixture();
  Options shallow;
  shallow.max_depth = 1;
  EXPECT_EQ(find_task_tree(f.problem(), f.object(tea_goal), Method::ids, shallow).outcome,
            SearchResult::Outcome::depth_limit);
}

// The shape of two goals of the lab's 111 videos (bread toast on a cooking pan, and
// watermelon lemonade): the pan can be heated five ways, and at depth limit 3 every way is
// tried, and expanded, before the first one's burner is cut off; at 4 the first way works,
// the other four are not tried, and the bread, deeper down, is cut off in their stead. The
// two passes expand 7 objects each, and yet 5 finds the tree.
std::string toast_text() {
  std::string text;
  const auto unit = [&](const std::string& motion, const std::vector<std::string>& inputs, const std::string& output) {
    for (const auto& input : inputs) {
      const auto colon = input.find(':');
      text += "O\t" + input.substr(0, colon) + "\t0\nS\t" + input.substr(colon + 1) + "\n";
    }
    const auto colon = output.find(':');
    text += "M\t" + motion + "\t<Assumed>\nO\t" + output.substr(0, colon) + "\t0\nS\t" + output.substr(colon + 1) +
            "\n//\n";
  };
  unit("toast", {"pan:hot", "bread:buttered"}, "toast:golden");
  unit("heat", {"burner:lit"}, "pan:hot");
  for (const std::string way : {"oven", "grill", "fire", "coals"}) {
    unit("heat", {way + ":hot"}, "pan:hot");
    unit("light", {way + ":on"}, way + ":hot");  // nothing makes it on, nor has it
  }
  unit("light", {"burner:on"}, "burner:lit");
  unit("turn on", {"burner:off"}, "burner:on");
  unit("spread", {"bread:sliced"}, "bread:buttered");
  unit("slice", {"bread:unwrapped"}, "bread:sliced");
  unit("unwrap", {"bread:wrapped"}, "bread:unwrapped");
  unit("take", {"bread:in bag"}, "bread:wrapped");
  return text;
}

Fixture toast_fixture() {
  Fixture f(toast_text());
  f.kitchen = {{"burner", {"off"}, {}, {}}, {"bread", {"in bag"}, {}, {}}};
  return f;
}

const AssignmentObject toast_goal{"toast", {"golden"}, {}, {}};

TEST(FindTaskTree, IterativeDeepeningGoesOnWhileAPassWasCutOffHoweverManyObjectsItExpanded) {
  const Fixture f = toast_fixture();
  const Problem problem = f.problem();
  const auto result = find_task_tree(problem, f.object(toast_goal), Method::ids);
  ASSERT_EQ(result.outcome, SearchResult::Outcome::found);
  EXPECT_EQ(result.depth, 5u);
  EXPECT_EQ(motions(problem, result.units),
            (std::vector<std::string>{"turn on", "light", "heat", "take", "unwrap", "slice", "spread", "toast"}));
  EXPECT_TRUE(check_tree(problem, f.object(toast_goal), result.units).executable);
  Options grounded;
  grounded.grounded = true;
  EXPECT_EQ(find_task_tree(problem, f.object(toast_goal), Method::ids, grounded).units.size(), 8u);
}

TEST(FindTaskTree, IterativeDeepeningStoppedByItsLimitSaysSoNotThatThereIsNoTree) {
  const Fixture f = toast_fixture();
  Options shallow;
  shallow.max_depth = 4;
  const auto result = find_task_tree(f.problem(), f.object(toast_goal), Method::ids, shallow);
  EXPECT_EQ(result.outcome, SearchResult::Outcome::depth_limit);
  EXPECT_EQ(result.depth, 4u);
}

TEST(FindTaskTree, IterativeDeepeningSaysNoTreeOnceAPassMetNoLimit) {
  Fixture f = toast_fixture();
  f.kitchen.pop_back();  // no bread: every way ends at something no unit makes
  const auto result = find_task_tree(f.problem(), f.object(toast_goal), Method::ids);
  EXPECT_EQ(result.outcome, SearchResult::Outcome::no_tree);
  EXPECT_EQ(result.depth, 5u);  // the first limit the whole bread chain fits in
}

// A chain of 200 steps from the kitchen to the goal: iterative deepening needs about 200
// passes, far more than a nanosecond.
TEST(FindTaskTree, TheTimeLimitIsReportedAsSuch) {
  std::string text;
  for (int i = 0; i < 200; ++i) {
    text += "O\tdough\t0\nS\tstep " + std::to_string(i) + "\nM\tknead\t<Assumed>\nO\tdough\t0\nS\tstep " +
            std::to_string(i + 1) + "\n//\n";
  }
  Fixture f(text);
  f.kitchen = {{"dough", {"step 0"}, {}, {}}};
  Options options;
  options.max_depth = 500;
  options.time_limit = 1e-9;
  const auto result = find_task_tree(f.problem(), f.object({"dough", {"step 200"}, {}, {}}), Method::ids, options);
  EXPECT_EQ(result.outcome, SearchResult::Outcome::time_limit);
  // optimal needs one pass to find the whole chain.
  EXPECT_EQ(find_task_tree(f.problem(), f.object({"dough", {"step 200"}, {}, {}}), Method::optimal).units.size(), 200u);
}

// Whisking cream needs whipped cream in the bowl: a unit that lists its own output among its
// inputs. The reference's convention counts an object on the path as done, so ids finds a
// tree that cannot be executed; grounded ids and optimal find none.
constexpr const char* loop =
    "O\tcream\t0\nS\twhipped\nS\tin\t[bowl]\nO\twhisk\t1\nM\twhisk\t<Assumed>\nO\tcream\t0\nS\twhipped\nS\tin\t[bowl]"
    "\n//\n";

TEST(FindTaskTree, ALoopIsFoundByTheReferenceConventionAndRefusedWhenGrounded) {
  Fixture f(loop);
  f.kitchen = {{"whisk", {}, {}, {}}};
  const Problem problem = f.problem();
  const std::size_t goal = f.object({"cream", {"whipped"}, {}, "bowl"});
  const auto ids = find_task_tree(problem, goal, Method::ids);
  ASSERT_EQ(ids.outcome, SearchResult::Outcome::found);
  const auto check = check_tree(problem, goal, ids.units);
  EXPECT_TRUE(check.complete);
  EXPECT_FALSE(check.executable);
  EXPECT_EQ(check.loop, std::vector<std::size_t>{goal});
  Options grounded;
  grounded.grounded = true;
  EXPECT_EQ(find_task_tree(problem, goal, Method::ids, grounded).outcome, SearchResult::Outcome::no_tree);
  EXPECT_EQ(find_task_tree(problem, goal, Method::optimal).outcome, SearchResult::Outcome::no_tree);
}

// Onion chopped in a bowl: the bowl "contains {onion}" is skipped when "onion in [bowl]"
// is an input of the same unit and the bowl is a utensil.
TEST(Problem, TheUtensilRuleSkipsTheUtensilHoldingTheOtherInput) {
  Fixture f(
      "O\tbowl\t0\nS\tcontains\t{onion}\nO\tonion\t1\nS\twhole\nS\tin\t[bowl]\nO\tknife\t1\nM\tchop\t<Assumed>\n"
      "O\tonion\t0\nS\tchopped\nS\tin\t[bowl]\n//\n");
  f.utensils = {"bowl"};
  const Problem problem = f.problem();
  const auto inputs = problem.explored_inputs(0);
  ASSERT_EQ(inputs.size(), 2u);
  EXPECT_EQ(problem.foon().object(inputs[0]).label, "onion");
  EXPECT_EQ(problem.foon().object(inputs[1]).label, "knife");
  f.utensils.clear();
  EXPECT_EQ(f.problem().explored_inputs(0).size(), 3u);
}

TEST(Problem, ABareObjectIsProducedByNothing) {
  const Fixture f(loop);
  const Problem problem = f.problem();
  EXPECT_TRUE(problem.producers(f.object({"whisk", {}, {}, {}})).empty());
  EXPECT_EQ(problem.producers(f.object({"cream", {"whipped"}, {}, "bowl"})).size(), 1u);
}

TEST(CheckTree, OrdersStepsSoThatEachFollowsTheStepsThatMakeItsInputs) {
  const Fixture f = tea_fixture();
  const Problem problem = f.problem();
  const std::size_t goal = f.object(tea_goal);
  const auto check = check_tree(problem, goal, {2, 0});  // pour listed before boil
  EXPECT_TRUE(check.executable);
  EXPECT_EQ(check.execution_order, (std::vector<std::size_t>{0, 2}));
}

// bfs takes rinsing for the washed lettuce, which leans on a loop (the colander filled
// needs the sink running, which needs the colander filled); washing and dressing makes the
// washed lettuce too. The steps that can run make the salad: the three others are not
// needed, and are left out, not a reason to call the tree not executable.
TEST(CheckTree, LeavesOutTheStepsTheGoalDoesNotNeedThatCannotRun) {
  Fixture f(
      "O\tlettuce\t0\nS\twashed\nO\tbowl\t0\nS\twith dressing\nM\ttoss\t<Assumed>\nO\tsalad\t0\nS\ttossed\n//\n"
      "O\tcolander\t0\nS\tfilled\nM\trinse\t<Assumed>\nO\tlettuce\t0\nS\twashed\n//\n"
      "O\tlettuce\t0\nS\twhole\nM\twash and dress\t<Assumed>\nO\tbowl\t0\nS\twith "
      "dressing\nO\tlettuce\t0\nS\twashed\n//\n"
      "O\tsink\t0\nS\trunning\nM\tfill\t<Assumed>\nO\tcolander\t0\nS\tfilled\n//\n"
      "O\tcolander\t0\nS\tfilled\nM\tturn on\t<Assumed>\nO\tsink\t0\nS\trunning\n//\n");
  f.kitchen = {{"lettuce", {"whole"}, {}, {}}};
  const Problem problem = f.problem();
  const std::size_t goal = f.object({"salad", {"tossed"}, {}, {}});
  const auto bfs = find_task_tree(problem, goal, Method::bfs);
  ASSERT_EQ(motions(problem, bfs.units),
            (std::vector<std::string>{"turn on", "fill", "wash and dress", "rinse", "toss"}));
  const TreeCheck check = check_tree(problem, goal, bfs.units);
  EXPECT_TRUE(check.complete);
  EXPECT_TRUE(check.executable);
  EXPECT_EQ(motions(problem, check.execution_order), (std::vector<std::string>{"wash and dress", "toss"}));
  EXPECT_EQ(motions(problem, check.left_out), (std::vector<std::string>{"turn on", "fill", "rinse"}));
  EXPECT_TRUE(check.loop.empty());
  // --prune drops them.
  EXPECT_EQ(motions(problem, find_task_tree(problem, goal, Method::bfs, {.prune = true}).units),
            (std::vector<std::string>{"wash and dress", "toss"}));
  // When the goal needs what only the steps in the loop make, the tree is not executable.
  f.kitchen.push_back({"bowl", {"with dressing"}, {}, {}});
  const Problem bowl_given = f.problem();
  std::vector<std::size_t> needed = bfs.units;
  needed.erase(needed.begin() + 2);  // no washing and dressing
  const TreeCheck without = check_tree(bowl_given, goal, needed);
  EXPECT_TRUE(without.complete);
  EXPECT_FALSE(without.executable);
  EXPECT_TRUE(without.left_out.empty());
  EXPECT_EQ(without.loop.size(), 2u);
}

TEST(Methods, AreFoundByNameAndByThePapersAlias) {
  EXPECT_EQ(parse_method("h1"), Method::success_rate);
  EXPECT_EQ(parse_method("fewest-inputs"), Method::fewest_inputs);
  EXPECT_EQ(parse_method("optimal"), Method::optimal);
  EXPECT_FALSE(parse_method("dfs"));
}

}  // namespace
}  // namespace foon::search
