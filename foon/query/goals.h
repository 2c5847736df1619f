#pragma once
/// Which object nodes the goals are, and why a goal has no tree.

#include <optional>
#include <string>
#include <vector>

#include "foon/formats/writers.h"
#include "foon/search/problem.h"

namespace foon::retrieve {

/// Who asked for a goal, so that a note says how to ask otherwise in their own words (a
/// caller that is neither the command line nor a goals file says so).
enum class Asker { command_line, goals_file, python };

/// A goal as asked for: from a goals file, or from --goal with --state, --ingredient, --container.
struct GoalRequest {
  AssignmentObject object;
  bool label_only = false;  ///< --goal without --state/--ingredient/--container
  std::string place;        ///< "goal_nodes.json", "--goal", or "goal" (Python), for messages
  bool any = false;         ///< --any: whichever matching node has the best tree
  Asker asker = Asker::command_line;
};

struct ResolvedGoal {
  GoalRequest request;
  std::optional<std::size_t> object;  ///< the object node taken, when some node matches
  std::string problem;                ///< why there is none: no node matches
  /// What outputs call it: the label, or the label and states when two goals share a label.
  std::string name;
  /// When the label was not in the FOON and another label of the same meaning was used
  /// instead: "the goal 'omelet' is not in the FOON; 'omelette', its synonym, is used".
  std::string note;
  /// The object nodes that match the goal (its label, and at least the states, ingredients
  /// and container asked for): object is the one chosen (see resolve_goal).
  std::vector<std::size_t> candidates = {};
};

/// The goal's object node: the one equal to the goal (at level 3, each one: kitchen_match.h),
/// else every node of its label that has at least the states, relations, ingredients and
/// container asked for (a partial match). Of
/// several, the one marked as the goal ('!', `goal: true`) wins, else one the kitchen can
/// make and does not hold already (when problem is given), else the first in the FOON; a note says which was taken
/// and lists the others as a short table. A label not in the FOON is looked up by meaning
/// first (a WordNet base form or synonym, foon/meaning/label_meaning.h: "omelet" finds
/// "omelette"), and only then reported with the nearest labels.
ResolvedGoal resolve_goal(const Foon& foon, const GoalRequest& request, const search::Problem* problem = nullptr);
/// Resolves every goal and names each (see ResolvedGoal::name).
std::vector<ResolvedGoal> resolve_goals(const Foon& foon, const std::vector<GoalRequest>& requests,
                                        const search::Problem* problem = nullptr);

/// What is said of the goals before they are searched: when WordNet is missing and
/// substitutes or a goal not found would use it, a note that says so; then, goal by goal,
/// the node it matched or the label it was found by (a note, none when quiet) and, for a
/// goal no node matches, why (an error). Each at the goal's place.
std::vector<Diagnostic> goal_diagnostics(const std::vector<ResolvedGoal>& goals, bool substitute, bool quiet);

/// How an object is described to people: "sweet potato (sliced, in cutting board)".
using foon::describe;
std::string describe(const AssignmentObject& object);

/// Whether the kitchen holds the object or can make it (a unit that outputs it is
/// reachable from the kitchen): the same answer whichever method searches.
bool makeable(const search::Problem& problem, std::size_t object);

/// Why no tree makes the goal: the objects on the way that the kitchen lacks and no unit
/// makes. Empty when every object on the way can be had (the search was cut short, or only
/// loops lead there).
std::vector<std::size_t> what_the_kitchen_lacks(const search::Problem& problem, std::size_t goal);

/// A loop that a goal the kitchen cannot make leans on: from the goal, each object's first
/// producer's first input that the kitchen cannot make, until one comes again: the objects
/// of that cycle, each needing the next, and the last the first. Empty when the walk ends
/// at something no unit makes instead (what_the_kitchen_lacks names it), or when the
/// kitchen can make the goal.
std::vector<std::size_t> loop_on_the_way(const search::Problem& problem, std::size_t goal);

}  // namespace foon::retrieve
