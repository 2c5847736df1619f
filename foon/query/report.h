#pragma once
/// The answers of foon-retrieve: one per goal and method, checked, and written as the
/// course's task-tree text, JSON, a plan for people, or DOT; and the summary table.

#include <string>
#include <vector>

#include "foon/query/goals.h"
#include "foon/query/substitutes.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"

namespace foon::retrieve {

/// One tree of --assist: the tree and the steps handed to a person that give the robot's
/// part the highest chance of success, with human_steps steps at most.
struct AssistedTree {
  std::size_t human_steps = 0;
  search::SearchResult result;  ///< result.handed: the steps handed over
  search::TreeCheck check;
  double success = 0;  ///< the chance that every step left to the robot succeeds
};

struct Answer {
  const ResolvedGoal* goal = nullptr;
  search::Method method = search::Method::bfs;
  search::SearchResult result;
  search::Cost cost = search::Cost::steps;
  search::TreeCheck check;
  double seconds = 0;
  double time_limit = 0;             ///< the seconds the goal was given (--time-limit; 0: no limit)
  bool substitutes_allowed = false;  ///< --substitute: the outputs say which were made, if any
  /// --substitute found no tree: what it tried (the verdict ends with it).
  std::string substitutes_note;
  /// The FOON with substitutions made, when the tree needed them; else null.
  std::shared_ptr<const SubstitutedWorld> substituted;
  /// --assist: the trees for 0, 1, ... steps handed to a person; the outputs then mark each
  /// step robot or human (by result.handed).
  std::vector<AssistedTree> assisted;
  bool assist_mode = false;

  /// The problem the tree is in: the substituted one, or the original.
  const search::Problem& problem_in(const search::Problem& original) const {
    return substituted ? *substituted->problem : original;
  }
  /// The goal's object node in that problem.
  std::size_t goal_object() const {
    return substituted ? *substituted->goal.object : chosen_object.value_or(*goal->object);
  }
  /// --any: the node of the goal's candidates whose tree this is, when not goal->object.
  std::optional<std::size_t> chosen_object;
  const std::vector<Substitution>& substitutions() const;

  /// A tree whose steps can be done in order from the kitchen.
  bool executable() const;
  /// The time limit stopped the search: no tree within it, or optimal's tree not proved.
  bool cut_short() const;
  /// No executable tree, and none can be: the kitchen cannot make the goal (reachability,
  /// whatever the method), and the answer is not a complete tree that waits on itself
  /// (whose loop is the news). Every method then names the same missing objects.
  bool out_of_reach(const search::Problem& problem) const;
  /// Why there is no executable tree, as objects (the verdict says it in words): what the
  /// kitchen lacks on every way to the goal, when it cannot make it (what_the_kitchen_lacks);
  /// else nothing.
  std::vector<std::size_t> lacking(const search::Problem& problem) const;
  /// The objects that wait on each other: the tree's loop (check.loop), or, when the kitchen
  /// cannot make the goal and lacks nothing on the way, the loop every way leans on
  /// (loop_on_the_way); else nothing.
  std::vector<std::size_t> loop(const search::Problem& problem) const;
  /// One line for people: "executable, 7 steps", "not executable: ... wait on each other".
  std::string verdict(const search::Problem& problem) const;
  /// The verdict without what --substitute tried.
  std::string plain_verdict(const search::Problem& problem) const;
};

enum class Order { reference, execution };

/// What stands between the kitchen and a goal it cannot make, in the same words whichever
/// method searched (not the inputs one method's partial tree happened to need): "the
/// kitchen lacks, and no unit makes, X; Y (2 in all)", the first five named; or, when it
/// lacks nothing, "every way to the goal leans on a loop, as X needs Y needs X".
std::string lacking_text(const search::Problem& problem, std::size_t goal);

/// The units in the course's task-tree layout ("//", then each unit and "//").
std::string write_task_tree(const search::Problem& problem, const std::vector<std::size_t>& units);

/// The course's layout, units in the reference order or in execution order.
std::string course_text(const search::Problem& problem, const Answer& answer, Order order);
std::string plan_text(const search::Problem& problem, const Answer& answer);
/// --format clips: a row for each step (in execution order when there is one) and each of
/// its demonstrations, as CSV (writers.h's write_clips).
std::string clips_text(const search::Problem& problem, const Answer& answer, bool spreadsheet_safe = false);
std::string json_text(const search::Problem& problem, const Answer& answer);
std::string dot_text(const search::Problem& problem, const Answer& answer);

/// The answer for one entry of --assist: its tree in place of the answer's own.
Answer with_assisted_tree(const Answer& answer, const AssistedTree& tree);

/// Per goal, for each number of steps handed over: the chance of success and the steps.
std::string assist_table(const search::Problem& problem, const std::vector<Answer>& answers);

/// Units per goal (rows) and method (columns); "!" marks a tree that is not executable,
/// "~" one executable once the steps it does not need and that cannot run are left out,
/// "*" one made with substitutes, "-" no tree; then a line for each verdict of a tree that
/// is not executable, leaves steps out, or was made with substitutes. With paper, the paper's Table I beside
/// it, "=" on matching cells.
std::string summary_table(const search::Problem& problem, const std::vector<Answer>& answers,
                          const std::vector<search::Method>& methods, const std::vector<ResolvedGoal>& goals,
                          bool paper);

}  // namespace foon::retrieve
