// The tables of --summary: units per goal and method (with the paper's Table I beside
// them), and --assist's chance of success for each number of steps handed over.

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

#include "foon/query/detail/rate_text.h"
#include "foon/query/report.h"
#include "foon/util/text_util.h"

namespace foon::retrieve {

using search::Method;
using Outcome = search::SearchResult::Outcome;

std::string assist_table(const search::Problem& problem, const std::vector<Answer>& answers) {
  std::ostringstream out;
  for (const auto& answer : answers) {
    if (answer.assisted.empty()) continue;
    out << answer.goal->name << ":\n  human steps  success  steps handed to a person\n";
    for (const auto& assisted : answer.assisted) {
      std::vector<std::string> steps;
      const search::Problem& in = answer.problem_in(problem);
      for (const auto unit : assisted.result.handed) {
        steps.push_back(in.foon().unit(unit).motion.label + " (" + rate_text(in.success_rate(unit)) + ")");
      }
      std::ostringstream row;
      row << "  " << std::left << std::setw(13) << assisted.human_steps << std::setw(9)
          << (assisted.result.outcome == Outcome::found ? rate_text(assisted.success) : "-")
          << (steps.empty() ? "none" : join(steps, ", ")) << (assisted.result.proved ? "" : " (not proved)");
      out << row.str() << "\n";
    }
  }
  return out.str();
}

std::string summary_table(const search::Problem& problem, const std::vector<Answer>& answers,
                          const std::vector<Method>& methods, const std::vector<ResolvedGoal>& goals, bool paper) {
  // The paper's Table I: units in the task tree of each goal, by method.
  static const std::map<std::string, std::map<Method, std::size_t>> table_one = {
      {"whipped cream", {{Method::ids, 10}, {Method::success_rate, 10}, {Method::fewest_inputs, 15}}},
      {"greek salad", {{Method::ids, 31}, {Method::success_rate, 32}, {Method::fewest_inputs, 28}}},
      {"macaroni", {{Method::ids, 7}, {Method::success_rate, 7}, {Method::fewest_inputs, 8}}},
      {"sweet potato", {{Method::ids, 3}, {Method::success_rate, 3}, {Method::fewest_inputs, 3}}},
      {"ice", {{Method::ids, 1}, {Method::success_rate, 1}, {Method::fewest_inputs, 1}}},
  };
  std::size_t width = 16;
  for (const auto& goal : goals) width = std::max(width, goal.name.size() + 2);
  std::ostringstream out;
  out << std::left << std::setw(static_cast<int>(width)) << "goal";
  for (const auto method : methods) {
    out << std::setw(15) << search::method_info(method).name;
    if (paper && table_one.begin()->second.count(method)) out << std::setw(8) << "paper";
  }
  out << "\n";
  for (const auto& goal : goals) {
    out << std::setw(static_cast<int>(width)) << goal.name;
    for (const auto method : methods) {
      const auto answer = std::find_if(answers.begin(), answers.end(),
                                       [&](const Answer& a) { return a.goal == &goal && a.method == method; });
      std::string cell = "-";
      std::size_t size = 0;
      const bool found = answer != answers.end() && answer->result.outcome == Outcome::found;
      if (found) {
        size = answer->result.units.size();
        cell = std::to_string(size) + (answer->executable() ? "" : "!") + (answer->check.left_out.empty() ? "" : "~") +
               (answer->substituted ? "*" : "");
      }
      out << std::setw(15) << cell;
      if (paper && table_one.begin()->second.count(method)) {
        const auto row = table_one.find(goal.request.object.label);
        std::string theirs = row == table_one.end() ? "" : std::to_string(row->second.at(method));
        if (found && row != table_one.end() && row->second.at(method) == size) theirs += " =";
        out << std::setw(8) << theirs;
      }
    }
    out << "\n";
  }
  const bool any_substituted =
      std::any_of(answers.begin(), answers.end(), [](const Answer& answer) { return answer.substituted != nullptr; });
  const bool any_left_out =
      std::any_of(answers.begin(), answers.end(), [](const Answer& answer) { return !answer.check.left_out.empty(); });
  out << "(units in each task tree; ! not executable in any order, "
      << (any_left_out ? "~ executable once the steps it does not need and that cannot run are left out (said "
                         "below), "
                       : "")
      << (any_substituted ? "* made with substitutes (said below), " : "") << "- no tree";
  if (paper) out << "; paper: Table I of the paper, = where it matches";
  out << ")\n";
  // Why a goal has no executable tree, or which substitutes its tree needed: a line for
  // each verdict, with the methods that gave it, in the order asked (methods whose
  // verdicts differ are never said as one).
  for (const auto& goal : goals) {
    if (!goal.object) {
      out << goal.name << ": " << goal.problem.substr(0, goal.problem.find('\n')) << "\n";
      continue;
    }
    std::vector<std::pair<std::string, std::vector<std::string>>> verdicts;  // verdict, its methods
    for (const auto& answer : answers) {
      if (answer.goal != &goal || (answer.executable() && !answer.substituted && answer.check.left_out.empty()))
        continue;
      const std::string verdict = answer.verdict(answer.problem_in(problem));
      auto same = std::find_if(verdicts.begin(), verdicts.end(), [&](const auto& v) { return v.first == verdict; });
      if (same == verdicts.end()) same = verdicts.insert(verdicts.end(), {verdict, {}});
      same->second.push_back(search::method_info(answer.method).name);
    }
    for (const auto& [verdict, methods_of_it] : verdicts) {
      out << goal.name << " (" << join(methods_of_it, ", ") << "): " << verdict << "\n";
    }
  }
  return out.str();
}

}  // namespace foon::retrieve
