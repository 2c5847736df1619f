// The PDDL export, read back by a small PDDL reader (pddl_support.h): one action per step
// with the inputs as preconditions and the outputs as effects, every constant declared, a
// goal, and the steps in execution order reaching it from the kitchen.
#include "foon/search/pddl.h"

#include <gtest/gtest.h>

#include <map>

#include "foon/formats/formats.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"
#include "pddl_support.h"

namespace foon::search {
namespace {

using testing::PddlTask;
using testing::read_pddl;

/// The atoms of every action, the init and the goal name only declared constants, and
/// every name is a PDDL name.
void expect_well_formed(const PddlTask& task) {
  const auto is_name = [](const std::string& name) {
    return !name.empty() && name[0] >= 'a' && name[0] <= 'z' &&
           name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") == std::string::npos;
  };
  for (const auto& constant : task.constants) EXPECT_TRUE(is_name(constant)) << constant;
  const auto check = [&](const std::string& atom) {
    const auto inside = testing::parse_sexp(atom);
    ASSERT_TRUE(inside.is_list());
    for (std::size_t i = 1; i < inside.items.size(); ++i) {
      EXPECT_TRUE(task.constants.count(inside.items[i].atom)) << "undeclared " << inside.items[i].atom;
    }
  };
  for (const auto& action : task.actions) {
    EXPECT_TRUE(is_name(action.name)) << action.name;
    for (const auto* atoms : {&action.pre, &action.add, &action.del}) {
      for (const auto& atom : *atoms) check(atom);
    }
  }
  for (const auto& atom : task.init) check(atom);
  for (const auto& atom : task.goal) check(atom);
  EXPECT_FALSE(task.goal.empty());
}

/// Applies the actions in order from the init: each must be applicable; true when the goal
/// holds at the end.
bool reaches_goal(const PddlTask& task, const std::vector<std::string>& order) {
  std::set<std::string> state(task.init.begin(), task.init.end());
  std::map<std::string, const testing::PddlAction*> by_name;
  for (const auto& action : task.actions) by_name[action.name] = &action;
  for (const auto& name : order) {
    const auto* action = by_name.at(name);
    for (const auto& atom : action->pre) {
      if (!state.count(atom)) return false;
    }
    for (const auto& atom : action->del) state.erase(atom);
    for (const auto& atom : action->add) state.insert(atom);
  }
  return std::all_of(task.goal.begin(), task.goal.end(), [&](const std::string& atom) { return state.count(atom); });
}

// Tea, with labels that no PDDL name may hold as they are.
constexpr const char* hostile_tea =
    "O\twater\t0\nS\tcold\nS\tin\t[\"kettle\" "
    "../x]\nO\tstove\t0\nS\ton\nM\tboil\t<Assumed>\nO\twater\t0\nS\thot\nS\tin\t["
    "\"kettle\" ../x]\n//\n"
    "O\twater\t0\nS\thot\nS\tin\t[\"kettle\" ../x]\nO\t<script>alert(1)</script>\t0\nS\tcontains\t{tea bag}\nM\tpour "
    "(slowly)\t<Assumed>\nO\tt\xC3\xA9\t0\nS\tbrewed\nS\tin\t[<script>alert(1)</script>]\n//\n";

struct Tea {
  Foon foon = read_text(hostile_tea, "t.txt", ObjectModel::assignment).foon;
  std::vector<AssignmentObject> kitchen = {{"water", {"cold"}, {}, "\"kettle\" ../x"},
                                           {"stove", {"on"}, {}, {}},
                                           {"<script>alert(1)</script>", {}, {"tea bag"}, {}}};
  Problem problem{foon, kitchen, {}, {}};
  std::size_t goal = *foon.find_object(AssignmentObject{"t\xC3\xA9", {"brewed"}, {}, "<script>alert(1)</script>"});
};

TEST(Pddl, TheFoonFormHasOneActionPerStepAndItsPlanIsTheTree) {
  const Tea tea;
  const auto tree = find_task_tree(tea.problem, tea.goal, Method::optimal);
  const auto order = check_tree(tea.problem, tea.goal, tree.units).execution_order;
  ASSERT_EQ(order.size(), 2u);
  const Pddl pddl = write_pddl(tea.problem, tea.goal, order, PddlForm::foon, "t\xC3\xA9 \"brewed\"");
  const PddlTask task = read_pddl(pddl.domain, pddl.problem);
  expect_well_formed(task);
  ASSERT_EQ(task.actions.size(), 2u);
  EXPECT_EQ(task.actions[0].name, "functional_unit_" + std::to_string(order[0]));
  // Preconditions: the explored inputs; effects: the outputs; nothing deleted.
  EXPECT_EQ(task.actions[0].pre,
            (std::vector<std::string>{"(is_available water_cold_in_kettle_x_0)", "(is_available stove_on_1)"}));
  EXPECT_EQ(task.actions[0].add, (std::vector<std::string>{"(is_available water_hot_in_kettle_x_2)"}));
  EXPECT_TRUE(task.actions[1].del.empty());
  EXPECT_EQ(task.goal, (std::vector<std::string>{"(is_available t_brewed_in_script_alert_1_script_4)"}));
  EXPECT_TRUE(reaches_goal(task, {task.actions[0].name, task.actions[1].name}));
  EXPECT_FALSE(reaches_goal(task, {task.actions[1].name}));
  EXPECT_NE(pddl.domain.find("(define (domain t_brewed)"), std::string::npos);
  // Comments hold printable ASCII only.
  EXPECT_EQ(pddl.domain.find('\xC3'), std::string::npos);
}

TEST(Pddl, TheOcpFormSaysWhereEachObjectIsAndWhatChanged) {
  const Tea tea;
  const auto order =
      check_tree(tea.problem, tea.goal, find_task_tree(tea.problem, tea.goal, Method::optimal).units).execution_order;
  const Pddl pddl = write_pddl(tea.problem, tea.goal, order, PddlForm::ocp, "tea");
  const PddlTask task = read_pddl(pddl.domain, pddl.problem);
  expect_well_formed(task);
  EXPECT_TRUE(task.constants.count("air") && task.constants.count("table"));
  ASSERT_EQ(task.actions.size(), 2u);
  EXPECT_EQ(task.actions[0].name, "boil_" + std::to_string(order[0]));
  EXPECT_EQ(task.actions[0].pre,
            (std::vector<std::string>{"(in kettle_x water)", "(on table stove)", "(under stove table)"}));
  // The water is still in the kettle; the stove, an input only, keeps its place.
  EXPECT_EQ(task.actions[0].add, (std::vector<std::string>{"(in kettle_x water)"}));
  EXPECT_TRUE(task.actions[0].del.empty());
  EXPECT_EQ(task.goal, (std::vector<std::string>{"(in script_alert_1_script t)"}));
  EXPECT_TRUE(reaches_goal(task, {task.actions[0].name, task.actions[1].name}));
}

// The deletes find an output by its constant, also where the name is not the label's own
// ("7up" starts with a digit: its constant is o_7up).
TEST(Pddl, TheOcpFormDeletesWhereAnOutputWasWhateverItsName) {
  const Foon foon = read_text("O\t7up\t1\nS\tin\t[bottle]\nM\tpour\nO\t7up\t0\nS\tin\t[glass]\n//\n", "p.txt",
                              ObjectModel::assignment)
                        .foon;
  const Problem problem(foon, {{"7up", {}, {}, "bottle"}}, {}, {});
  const std::size_t goal = *foon.find_object(AssignmentObject{"7up", {}, {}, "glass"});
  const Pddl pddl = write_pddl(problem, goal, {0}, PddlForm::ocp, "7up");
  const PddlTask task = read_pddl(pddl.domain, pddl.problem);
  expect_well_formed(task);
  ASSERT_EQ(task.actions.size(), 1u);
  EXPECT_EQ(task.actions[0].del, (std::vector<std::string>{"(in bottle o_7up)"}));
  EXPECT_TRUE(reaches_goal(task, {task.actions[0].name}));
}

// Labels that name the ocp form's own constants (table, air) or PDDL keywords get names
// of their own: a "table" object is not the table objects stand on, and no constant is
// "and", "not", "either" or "object" (nor the domain, named after the goal).
TEST(Pddl, NoLabelNamesAConstantOfTheFormOrAKeyword) {
  const Foon foon =
      read_text(
          "O\ttable\t0\nS\tclean\nO\tair\t0\nS\tin\t[and]\nO\teither\t0\nS\tin\t[not]\nM\tand\t<Assumed>\n"
          "O\tobject\t0\nS\tin\t[table]\n//\n",
          "k.txt", ObjectModel::assignment)
          .foon;
  const Problem problem(foon, {{"table", {"clean"}, {}, {}}, {"air", {}, {}, "and"}, {"either", {}, {}, "not"}}, {},
                        {});
  const std::size_t goal = *foon.find_object(AssignmentObject{"object", {}, {}, "table"});
  const Pddl pddl = write_pddl(problem, goal, {0}, PddlForm::ocp, "and");
  const PddlTask task = read_pddl(pddl.domain, pddl.problem);
  expect_well_formed(task);
  EXPECT_EQ(task.constants,
            (std::set<std::string>{"air", "table", "table_2", "air_2", "and_2", "not_2", "either_2", "object_2"}));
  ASSERT_EQ(task.actions.size(), 1u);
  EXPECT_EQ(task.actions[0].name, "and_0");
  EXPECT_EQ(task.actions[0].pre, (std::vector<std::string>{"(on table table_2)", "(under table_2 table)",
                                                           "(in and_2 air_2)", "(in not_2 either_2)"}));
  EXPECT_EQ(task.goal, (std::vector<std::string>{"(in table_2 object_2)"}));
  EXPECT_NE(pddl.domain.find("(define (domain foon_and)"), std::string::npos) << pddl.domain;
  EXPECT_NE(pddl.problem.find("(define (problem foon_and_problem)"), std::string::npos) << pddl.problem;
  EXPECT_TRUE(reaches_goal(task, {"and_0"}));
}

TEST(Pddl, NamesAreMadeOfLettersDigitsAndUnderscores) {
  EXPECT_EQ(pddl_name("drinking glass"), "drinking_glass");
  EXPECT_EQ(pddl_name("<script>alert(\"x\")</script>"), "script_alert_x_script");
  EXPECT_EQ(pddl_name("../../etc/passwd"), "etc_passwd");
  EXPECT_EQ(pddl_name("Cr\xC3\xA8me Fra\xC3\xAE"
                      "che"),
            "cr_me_fra_che");
}

}  // namespace
}  // namespace foon::search
