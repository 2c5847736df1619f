#include "foon/query/report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "foon/core/demonstration.h"
#include "foon/formats/detail/demonstration_json.h"
#include "foon/formats/writers.h"
#include "foon/query/detail/rate_text.h"
#include "foon/util/enum_names.h"
#include "foon/util/text_util.h"

namespace foon::retrieve {

namespace {

using search::Method;
using Outcome = search::SearchResult::Outcome;

std::vector<std::string> described(const search::Problem& problem, const std::vector<std::size_t>& objects) {
  std::vector<std::string> names;
  names.reserve(objects.size());
  for (const auto object : objects) names.push_back(describe(problem.foon().object(object)));
  return names;
}

/// An object as a kitchen or goals file says it (kitchen.h): the course's four fields, and
/// in level 3 its relations besides, when it has some (the course's FOON has no place for them).
nlohmann::ordered_json object_json(const Foon& foon, const ObjectNode& node) {
  const AssignmentObject object =
      foon.model() == ObjectModel::assignment ? to_assignment_object(node) : to_kitchen_object(node);
  nlohmann::ordered_json json = {
      {"label", object.label},
      {"states", object.states},
      {"ingredients", object.ingredients},
      {"container", object.container ? nlohmann::ordered_json(*object.container) : nlohmann::ordered_json(nullptr)}};
  for (const State& relation : object.relations) {
    json["relations"].push_back(
        {{relation.label, relation.ingredients ? nlohmann::ordered_json(*relation.ingredients)
                                               : nlohmann::ordered_json(*relation.related_object)}});
  }
  return json;
}

constexpr EnumNames<Outcome, 4> outcomes{{{{Outcome::found, "found"},
                                           {Outcome::no_tree, "no tree"},
                                           {Outcome::depth_limit, "depth limit reached"},
                                           {Outcome::time_limit, "time limit reached"}}},
                                         "no tree"};

const char* outcome_name(Outcome outcome) {
  return outcomes.name(outcome);
}

}  // namespace

std::string write_task_tree(const search::Problem& problem, const std::vector<std::size_t>& units) {
  Foon tree(ObjectModel::assignment);
  for (const auto unit : units) tree.add_unit(problem.foon().unit(unit));
  return write_foon(tree, Format::assignment);
}

const std::vector<Substitution>& Answer::substitutions() const {
  static const std::vector<Substitution> none;
  return substituted ? substituted->substitutions : none;
}

namespace {

bool handed(const Answer& answer, std::size_t unit) {
  const auto& steps = answer.result.handed;
  return std::find(steps.begin(), steps.end(), unit) != steps.end();
}

/// Who does the step, and why: "robot (success rate 0.95)", "human (handed over; the
/// robot's success rate 0.35)", "human (a person's step)".
std::string actor_text(const search::Problem& problem, const Answer& answer, std::size_t unit) {
  if (problem.by_human(unit)) return "human (a person's step)";
  if (handed(answer, unit))
    return "human (handed over; the robot's success rate " + rate_text(problem.success_rate(unit)) + ")";
  return "robot (success rate " + rate_text(problem.success_rate(unit)) + ")";
}

}  // namespace

Answer with_assisted_tree(const Answer& answer, const AssistedTree& tree) {
  Answer one = answer;
  one.result = tree.result;
  one.check = tree.check;
  one.assisted.clear();
  return one;
}

namespace {

/// "10 s", "0.5 s".
std::string seconds_text(double seconds) {
  std::ostringstream out;
  out << std::setprecision(6) << seconds << " s";
  return out.str();
}

/// A step as a verdict names it: "wash → cooking pan (empty)".
std::string step_name(const search::Problem& problem, std::size_t unit) {
  const FunctionalUnit step = problem.foon().unit(unit);
  std::vector<std::string> made;
  for (const auto& output : step.outputs) {
    if (!output.states.empty()) made.push_back(describe(output));
  }
  return step.motion.label + " \u2192 " + (made.empty() ? std::string("done") : join(made, ", "));
}

/// After "executable, 15 steps": the steps the tree holds that the goal does not need and
/// that cannot run, which the execution leaves out (TreeCheck::left_out).
std::string left_out_text(const search::Problem& problem, const std::vector<std::size_t>& left_out) {
  constexpr std::size_t named = 5;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < left_out.size() && i < named; ++i) names.push_back(step_name(problem, left_out[i]));
  const std::size_t count = left_out.size();
  return ", once the " + (count == 1 ? std::string("step") : std::to_string(count) + " steps") +
         " it does not need and that cannot run " + (count == 1 ? "is" : "are") + " left out (" + join(names, "; ") +
         (count > named ? "; ..." : "") + ")";
}

/// optimal with Cost::steps: the fewest steps any tree can have, as far as the search
/// proved (costs are whole steps: a bound of 14.2 proves 15; a goal not in the kitchen
/// needs one step at least).
std::size_t at_least_steps(const Answer& answer) {
  if (answer.result.units.empty()) return 0;
  return static_cast<std::size_t>(std::max(1.0, std::ceil(answer.result.lower_bound - 1e-9)));
}

/// What optimal's tree is, after "executable, 17 steps": ", the fewest (proved)"; or, when
/// the time limit stopped the proof, what the search proved of every tree: ", at least 15:
/// the fewest found within the time limit of 10 s (--time-limit), not proved".
std::string optimality_text(const Answer& answer) {
  const bool steps = answer.cost == search::Cost::steps;
  const char* best = steps ? "the fewest" : "the likeliest to succeed";
  if (answer.result.proved) return std::string(", ") + best + " (proved)";
  std::string bound;
  if (steps) {
    bound = ", at least " + std::to_string(at_least_steps(answer));
  }
  std::string text = bound + (steps ? ": " : ", ") + best + " found within the time limit of " +
                     seconds_text(answer.time_limit) + " (--time-limit), not proved";
  if (!steps && answer.result.lower_bound > 0) {
    text += "; none succeeds more often than " + rate_text(std::exp(-answer.result.lower_bound));
  }
  return text;
}

}  // namespace

bool Answer::executable() const {
  return result.outcome == Outcome::found && check.executable;
}

bool Answer::cut_short() const {
  return result.outcome == Outcome::time_limit ||
         (method == Method::optimal && result.outcome == Outcome::found && !result.proved);
}

std::string Answer::verdict(const search::Problem& problem) const {
  const std::string plain = plain_verdict(problem);
  return substitutes_note.empty() ? plain : plain + "; " + substitutes_note;
}

std::string lacking_text(const search::Problem& problem, std::size_t goal) {
  auto names = described(problem, what_the_kitchen_lacks(problem, goal));
  if (names.empty()) {
    const auto loop = described(problem, loop_on_the_way(problem, goal));
    if (loop.empty()) return "every way to the goal leans on a loop";  // (makeable: never said)
    if (loop.size() == 1)
      return "every way to the goal leans on a loop, as " + loop.front() + " is needed to make itself";
    return "every way to the goal leans on a loop, as " + join(loop, " needs ") + " needs " + loop.front();
  }
  const std::size_t count = names.size();
  if (names.size() > 5) names.resize(5);
  return "the kitchen lacks, and no unit makes, " + join(names, "; ") + (count > 5 ? "; ..." : "") + " (" +
         std::to_string(count) + " in all)";
}

std::vector<std::size_t> Answer::lacking(const search::Problem& problem) const {
  return out_of_reach(problem) ? what_the_kitchen_lacks(problem, goal_object()) : std::vector<std::size_t>{};
}

std::vector<std::size_t> Answer::loop(const search::Problem& problem) const {
  if (!check.loop.empty()) return check.loop;
  if (!out_of_reach(problem) || !what_the_kitchen_lacks(problem, goal_object()).empty()) return {};
  return loop_on_the_way(problem, goal_object());
}

bool Answer::out_of_reach(const search::Problem& problem) const {
  const bool waits_on_itself = result.outcome == Outcome::found && check.complete && !check.executable;
  return !executable() && !waits_on_itself && !makeable(problem, goal_object());
}

std::string Answer::plain_verdict(const search::Problem& problem) const {
  const std::size_t steps = result.units.size();
  const std::string partial = "tree of " + std::to_string(steps) + (steps == 1 ? " step, " : " steps, ");
  if (out_of_reach(problem)) {
    return (result.outcome == Outcome::found ? partial + "not complete: " : std::string("no tree: ")) +
           lacking_text(problem, goal_object());
  }
  if (result.outcome == Outcome::depth_limit)
    return "no tree within the depth limit of " + std::to_string(result.depth) +
           " (--max-depth); a deeper one may find one";
  if (result.outcome == Outcome::time_limit) {
    return "no tree within the time limit of " + seconds_text(time_limit) + " (--time-limit)" +
           (method == Method::ids && result.depth > 0
                ? "; none within the depth limit of " + std::to_string(result.depth)
                : std::string());
  }
  if (result.outcome == Outcome::no_tree) return "no tree: " + lacking_text(problem, goal_object());
  if (!check.complete) return partial + "not complete: nothing makes " + join(described(problem, check.missing), "; ");
  if (!check.executable) {
    const std::string start = partial + "not executable: ";
    const auto loop = described(problem, check.loop);
    if (loop.size() == 1)
      return start + loop.front() + " is needed by the only step in the tree that makes it (a loop)";
    return start + join(loop, " needs ") + " needs " + loop.front() + " (a loop)";
  }
  if (steps == 0) return "the goal is in the kitchen already";
  const std::size_t done = steps - check.left_out.size();
  std::string verdict = "executable, " + std::to_string(done) + (done == 1 ? " step" : " steps");
  if (!check.left_out.empty()) verdict += left_out_text(problem, check.left_out);
  if (method == Method::optimal) verdict += optimality_text(*this);
  std::vector<std::string> made;
  for (const auto& substitution : substitutions()) made.push_back(substitution_text(substitution));
  if (!made.empty()) verdict += ", with " + join(made, " and ");
  if (assist_mode) {
    const std::size_t people = result.handed.size();
    verdict += ", " + std::to_string(people) + (people == 1 ? " step" : " steps") +
               " handed to a person: the robot's steps all succeed with probability " +
               rate_text(search::robot_success(problem, result));
  }
  return verdict;
}

namespace {

/// "tea (brewed, in cup) by bfs: no tree: ...": what the plan, and a file without a tree,
/// begin with.
std::string headline(const search::Problem& problem, const Answer& answer) {
  std::string line = describe(problem.foon().object(answer.goal_object())) + " by " +
                     search::method_info(answer.method).name + ": " + answer.verdict(problem);
  std::replace_if(
      line.begin(), line.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');  // one comment line
  return line;
}

}  // namespace

std::string course_text(const search::Problem& problem, const Answer& answer, Order order) {
  // No tree: the verdict, as a comment (which the FOON readers skip). A tree keeps the
  // course's layout, byte for byte (its reference output has no verdict).
  if (answer.result.outcome != Outcome::found) return "# " + headline(problem, answer) + "\n";
  const bool by_execution = order == Order::execution && answer.check.executable;
  std::string lines;
  for (const auto& substitution : answer.substitutions()) {
    lines += "# substitute: " + substitution_text(substitution) + "\n";
  }
  const auto& units = by_execution ? answer.check.execution_order : answer.result.units;
  if (!answer.assist_mode) return lines + write_task_tree(problem, units);
  // Each step preceded by who does it, as a comment the FOON readers keep.
  Foon tree(ObjectModel::assignment);
  for (const auto unit : units) {
    FunctionalUnit step = problem.foon().unit(unit);
    step.comments_before.push_back("# " + actor_text(problem, answer, unit));
    tree.add_unit(step);
  }
  tree.build_index();
  return lines + write_foon(tree, Format::assignment);
}

namespace {

/// How many of a step's demonstrations a plan lists before it counts the rest.
constexpr std::size_t demonstrations_listed = 3;

/// "   seen in: VIDEO 0:12–0:41 (file:line)" a demonstration, the first few, then a count;
/// nothing for a unit whose FOON knows neither its videos nor their times (a FOON text
/// with no "# Source:" line and no times, as the course's).
void write_seen_in(std::ostream& out, const FunctionalUnit& unit) {
  std::vector<Demonstration> seen;
  for (auto& demonstration : demonstrations_of(unit)) {
    if (demonstration.video_known || demonstration.start || demonstration.end) seen.push_back(std::move(demonstration));
  }
  for (std::size_t i = 0; i < seen.size() && i < demonstrations_listed; ++i) {
    const std::string span = time_span_text(seen[i]);
    out << "   seen in: " << seen[i].video << (span == "?" ? "" : " " + span) << " (" << seen[i].at() << ")\n";
  }
  if (seen.size() > demonstrations_listed) {
    const std::size_t more = seen.size() - demonstrations_listed;
    out << "   and " << more << " more (--format json or clips lists every one)\n";
  }
}

}  // namespace

std::string clips_text(const search::Problem& problem, const Answer& answer, bool spreadsheet_safe) {
  return write_clips(problem.foon(), answer.check.executable ? answer.check.execution_order : answer.result.units,
                     "step", spreadsheet_safe);
}

std::string plan_text(const search::Problem& problem, const Answer& answer) {
  std::ostringstream out;
  out << "# " << headline(problem, answer) << "\n";
  for (const auto& substitution : answer.substitutions())
    out << "# substitute: " << substitution_text(substitution) << "\n";
  const auto& steps = answer.check.executable ? answer.check.execution_order : answer.result.units;
  std::size_t number = 0;
  for (const auto unit_index : steps) {
    const FunctionalUnit unit = problem.foon().unit(unit_index);
    std::vector<std::string> things, tools, made;
    for (const auto& input : unit.inputs) (input.states.empty() ? tools : things).push_back(describe(input));
    for (const auto& output : unit.outputs) {
      if (!output.states.empty()) made.push_back(describe(output));
    }
    out << ++number << ". ";
    if (answer.assist_mode)
      out << "[" << (problem.by_human(unit_index) || handed(answer, unit_index) ? "human" : "robot") << "] ";
    out << unit.motion.label << ": " << join(things, ", ");
    if (!tools.empty()) out << (things.empty() ? "" : " ") << "with " << join(tools, ", ");
    out << " \u2192 " << (made.empty() ? std::string("done") : join(made, ", ")) << "\n";
    write_seen_in(out, unit);
  }
  return out.str();
}

namespace {

nlohmann::ordered_json units_json(const search::Problem& problem, const Answer& answer) {
  nlohmann::ordered_json units = nlohmann::ordered_json::array();
  for (const auto unit_index : answer.result.units) {
    const FunctionalUnit unit = problem.foon().unit(unit_index);
    nlohmann::ordered_json entry;
    entry["input_nodes"] = nlohmann::ordered_json::array();
    for (const auto& input : unit.inputs) entry["input_nodes"].push_back(object_json(problem.foon(), input));
    entry["motion_node"] = unit.motion.label;
    entry["output_nodes"] = nlohmann::ordered_json::array();
    for (const auto& output : unit.outputs) entry["output_nodes"].push_back(object_json(problem.foon(), output));
    if (answer.assist_mode) {
      entry["actor"] = problem.by_human(unit_index) || handed(answer, unit_index) ? "human" : "robot";
      entry["success_rate"] = problem.success_rate(unit_index);
    }
    entry["demonstrations"] = detail::demonstrations_json(unit);
    units.push_back(std::move(entry));
  }
  return units;
}

}  // namespace

std::string json_text(const search::Problem& problem, const Answer& answer) {
  nlohmann::ordered_json tree;
  tree["goal"] = object_json(problem.foon(), problem.foon().object(answer.goal_object()));
  tree["method"] = search::method_info(answer.method).name;
  tree["outcome"] = outcome_name(answer.result.outcome);
  tree["complete"] = answer.check.complete;
  tree["executable"] = answer.executable();
  tree["verdict"] = answer.verdict(problem);
  if (answer.method == Method::optimal) {
    tree["proved"] = answer.result.proved;
    if (answer.result.outcome == Outcome::found) {  // what the search proved of every tree
      if (answer.cost == search::Cost::steps) {
        tree["at_least_steps"] = at_least_steps(answer);
      } else {
        tree["at_most_success"] = std::exp(-answer.result.lower_bound);
      }
    }
  }
  if (answer.substitutes_allowed) {
    tree["substitutions"] = nlohmann::ordered_json::array();
    for (const auto& s : answer.substitutions()) {
      tree["substitutions"].push_back(
          {{"needed", s.needed}, {"used", s.used}, {"relation", relation_name(s.relation)}});
    }
  }
  tree["units"] = units_json(problem, answer);
  if (!answer.assisted.empty()) {
    tree["assist"] = nlohmann::ordered_json::array();
    for (const auto& assisted : answer.assisted) {
      const Answer one = with_assisted_tree(answer, assisted);
      tree["assist"].push_back({{"human_steps", assisted.human_steps},
                                {"success", assisted.success},
                                {"proved", assisted.result.proved},
                                {"units", units_json(problem, one)}});
    }
  }
  std::vector<std::size_t> order;
  for (const auto unit : answer.check.execution_order) {
    order.push_back(static_cast<std::size_t>(std::find(answer.result.units.begin(), answer.result.units.end(), unit) -
                                             answer.result.units.begin()));
  }
  tree["execution_order"] = order;
  std::vector<std::size_t> left_out;  // indices into units too
  for (const auto unit : answer.check.left_out) {
    left_out.push_back(static_cast<std::size_t>(
        std::find(answer.result.units.begin(), answer.result.units.end(), unit) - answer.result.units.begin()));
  }
  tree["left_out"] = left_out;
  tree["loop"] = described(problem, answer.loop(problem));
  tree["missing"] = described(problem, answer.check.missing);
  tree["lacking"] = described(problem, answer.lacking(problem));
  tree["statistics"] = {
      {"expanded", answer.result.expanded}, {"depth", answer.result.depth}, {"seconds", answer.seconds}};
  return tree.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

std::string dot_text(const search::Problem& problem, const Answer& answer) {
  Foon tree(problem.foon().model());  // its objects those the search told apart
  for (const auto unit : answer.result.units) tree.add_unit(problem.foon().unit(unit));
  tree.build_index();
  // No tree: an empty graph, and why, as a comment (one line: a label cannot break it).
  if (answer.result.outcome != Outcome::found) return "// " + headline(problem, answer) + "\n" + write_dot(tree);
  return write_dot(tree);
}

}  // namespace foon::retrieve
