// foon-retrieve: task trees for goals, from a FOON and what the kitchen holds.
//
// The command line is parsed and checked first (nothing is opened), then the inputs are
// read, then every goal is searched with every method asked for; library errors are caught
// once here and turned into one diagnostic and an exit code.

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cli/run_tool.h"
#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/meaning/wordnet.h"
#include "foon/present/graphviz.h"
#include "foon/present/tree_page.h"
#include "foon/query/answer.h"
#include "foon/query/report.h"
#include "foon/search/pddl.h"
#include "foon/util/atomic_file.h"
#include "foon/util/parallel.h"
#include "foon/util/text_util.h"
#include "retriever/options.h"

namespace {

constexpr const char* tool = foon::retrieve::tool;
using foon::retrieve::Arguments;

/// A label as part of a file name: '/' (and '%', which escapes it) percent-encoded, so that
/// a goal's label ("salt/pepper", or "../../x" from a hostile goals file) never names a
/// folder and every output stays in the one asked for.
std::string file_name_part(const std::string& label) {
  std::string name;
  for (const char c : label) {
    if (c == '/') {
      name += "%2F";
    } else if (c == '%') {
      name += "%25";
    } else {
      name += c;
    }
  }
  return name;
}

/// Goals are named apart (resolve_goals), but a label may still spell another goal's file:
/// a goal 'x_assist1' beside --assist on 'x'. Such a run writes nothing, rather than one
/// tree over another.
void refuse_clashing_names(const std::vector<std::pair<std::string, std::string>>& files,
                           const std::vector<std::string>& holds) {
  std::map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto [at, added] = first.emplace(files[i].first, i);
    if (added) continue;
    throw foon::WriteError("cannot write " + files[i].first + ": it would hold both " + holds[at->second] + " and " +
                           holds[i] + "; nothing is written (rename one of the goals)");
  }
}

/// What an output holds, as a clash of two names says it: "'ice' by bfs".
std::string held_by(const std::string& goal_label, const std::string& method) {
  std::string held = "'";
  held += goal_label;
  held += "' by ";
  held += method;
  return held;
}

std::string render(const foon::search::Problem& problem, const foon::retrieve::Answer& answer,
                   const Arguments& arguments) {
  using foon::retrieve::TreeFormat;
  switch (arguments.format) {
    case TreeFormat::json:
      return foon::retrieve::json_text(problem, answer);
    case TreeFormat::plan:
      return foon::retrieve::plan_text(problem, answer);
    case TreeFormat::dot:
      return foon::retrieve::dot_text(problem, answer);
    case TreeFormat::html:
      return foon::retrieve::tree_page(problem, answer, arguments.review_pages);
    case TreeFormat::clips:
      return foon::retrieve::clips_text(problem, answer, arguments.spreadsheet_safe);
    case TreeFormat::text:
    case TreeFormat::pddl:  // written on its own (write_pddl)
      break;
  }
  return foon::retrieve::course_text(problem, answer, arguments.order);
}

int run(const Arguments& arguments) {
  std::vector<foon::Diagnostic> diagnostics;
  foon::ReadResult read = [&] {
    std::error_code error;
    const auto size = arguments.foon_file == "-" ? 0 : std::filesystem::file_size(arguments.foon_file, error);
    foon::Progress progress(tool, "bytes", error ? 0 : static_cast<std::size_t>(size));
    return foon::read_file(arguments.foon_file, foon::ObjectModel::assignment, progress.report());
  }();
  diagnostics.insert(diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
  const auto kitchen = foon::read_object_list(arguments.kitchen_file, diagnostics);
  std::vector<foon::retrieve::GoalRequest> requests = arguments.goals;
  if (!arguments.goals_file.empty()) {
    const auto errors = foon::count_errors(diagnostics);
    for (auto& listed : foon::read_goal_list(arguments.goals_file, diagnostics)) {
      // What is said of a goal is said at its entry, as of any other input's problem.
      std::string place = arguments.goals_file;
      if (listed.line > 0) place += ":" + std::to_string(listed.line) + ":" + std::to_string(listed.column);
      requests.push_back(
          {std::move(listed.object), false, std::move(place), listed.any, foon::retrieve::Asker::goals_file});
    }
    if (requests.empty() && foon::count_errors(diagnostics) == errors) {  // else it would end saying nothing
      diagnostics.push_back({arguments.goals_file, 0, 0, foon::Severity::error, "the file lists no goal"});
    }
  }
  const auto rates = arguments.motions_file.empty() ? std::map<std::string, double>{}
                                                    : foon::read_motion_rates(arguments.motions_file, diagnostics);
  const auto utensils = arguments.utensils_file.empty() ? std::set<std::string>{}
                                                        : foon::read_utensils(arguments.utensils_file, diagnostics);
  for (const auto& d : diagnostics) std::cerr << foon::format_diagnostic(tool, d) << "\n";
  if (foon::count_errors(diagnostics) > 0) return foon::exit_code::bad_input;

  if (arguments.assist && rates.empty() && !foon::retrieve::has_own_success_rates(read.foon)) {
    std::cerr << tool
              << ": error: --assist weighs each step by its success rate, and none is given: --motions FILE gives "
                 "each motion's (motion<TAB>rate lines), or the FOON's own (an M line's rate, an annotation's "
                 "success_rate); without any, every robot step would count as sure to fail\n";
    return foon::exit_code::usage;
  }
  const foon::search::Problem problem(read.foon, kitchen, utensils, rates);
  const std::vector<foon::retrieve::ResolvedGoal> goals = foon::retrieve::resolve_goals(read.foon, requests, &problem);
  const bool goal_not_found =
      std::any_of(goals.begin(), goals.end(), [](const foon::retrieve::ResolvedGoal& goal) { return !goal.object; });
  if ((arguments.substitute || goal_not_found) && !foon::WordNet::instance().available()) {
    std::cerr << tool << ": note: " << foon::WordNet::instance().missing_note() << "\n";
  }
  for (const auto& goal : goals) {
    // Which node a goal matched, or which label it was found by: a note, as -q silences.
    if (!goal.note.empty() && !arguments.quiet) {
      std::cerr << tool << ": note: " << goal.request.place << ": " << goal.note << "\n";
    }
    if (!goal.object) std::cerr << tool << ": error: " << goal.request.place << ": " << goal.problem << "\n";
  }

  // Every (goal, method) is searched on its own: the problem is shared, never changed, so
  // they run on -j threads, and are reported in the order asked.
  std::vector<std::pair<const foon::retrieve::ResolvedGoal*, foon::search::Method>> asked;
  for (const auto& goal : goals) {
    if (!goal.object) continue;
    for (const auto method : arguments.methods) asked.emplace_back(&goal, method);
  }
  std::vector<std::optional<foon::retrieve::Answer>> found(asked.size());
  const foon::retrieve::SearchInputs inputs{kitchen, utensils, rates};
  foon::parallel_for(asked.size(), *arguments.threads, [&](std::size_t i) {
    const auto& [goal, method] = asked[i];
    const foon::retrieve::AnswerRequest request{method, arguments.options, arguments.assist, arguments.substitute,
                                                inputs};
    found[i] = goal->request.any ? foon::retrieve::answer_any(problem, *goal, request)
                                 : foon::retrieve::answer_goal(problem, *goal, request);
  });
  std::vector<foon::retrieve::Answer> answers;
  answers.reserve(found.size());
  for (auto& answer : found) answers.push_back(std::move(*answer));

  bool all_executable = answers.size() == goals.size() * arguments.methods.size();
  if (!arguments.output_folder.empty()) foon::make_folders(arguments.output_folder);
  std::vector<std::pair<std::string, std::string>> files;  // written together, with one sync
  std::vector<std::string> holds;                          // what each of them holds, for a clash
  // On standard output, with several methods, a goal that none can make is a short
  // summary, not a partial tree by each (each method's own verdict is on standard error).
  std::set<const foon::retrieve::ResolvedGoal*> made_by_some;
  for (const auto& answer : answers) {
    if (answer.executable()) made_by_some.insert(answer.goal);
  }
  const bool summarise_unmade = arguments.output_folder.empty() && arguments.methods.size() > 1 &&
                                arguments.format != foon::retrieve::TreeFormat::json;
  std::set<const foon::retrieve::ResolvedGoal*> summarised;
  for (const auto& answer : answers) {
    const foon::search::Problem& tree_problem = answer.problem_in(problem);
    const std::string& name = foon::search::method_info(answer.method).name;
    const std::string& goal_label = answer.goal->name;
    all_executable = all_executable && answer.executable();
    if (summarise_unmade && !made_by_some.count(answer.goal)) {
      if (summarised.insert(answer.goal).second) {
        // What stands in the way, when the kitchen cannot make it; else the methods' trees
        // fell short (a limit, a loop), as each verdict says.
        const bool makeable = foon::retrieve::makeable(problem, answer.goal_object());
        std::cout << "# " << goal_label << ": no executable tree by any of the " << arguments.methods.size()
                  << " methods; "
                  << (makeable ? std::string("the kitchen can make it, but each method's tree falls short (its "
                                             "verdict is on standard error)")
                               : foon::retrieve::lacking_text(problem, answer.goal_object()))
                  << "; --method M prints that method's partial tree\n";
      }
      std::cerr << tool << ": warning: " << goal_label << " by " << name << ": " << answer.verdict(tree_problem)
                << "\n";
      continue;
    }
    // A tree the time limit kept from being proved is one -q still tells of.
    const bool told = answer.executable() && !answer.cut_short();
    if (!told || !arguments.quiet) {
      std::cerr << tool << ": " << (told ? "note" : "warning") << ": " << goal_label << " by " << name << ": "
                << answer.verdict(tree_problem) << "\n";
    }
    for (std::size_t m = 1; m < answer.assisted.size() && !arguments.quiet; ++m) {
      const auto one = foon::retrieve::with_assisted_tree(answer, answer.assisted[m]);
      std::cerr << tool << ": note: " << goal_label << " by " << name << " with up to " << m << " assist"
                << (m == 1 ? "" : "s") << ": " << one.verdict(tree_problem) << "\n";
    }
    // Every goal asked gets its file, a goal without a tree too: it says why, in the
    // format's own way (render), so that a program reading DIR can tell it from one not asked.
    std::string upper = name;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const std::string stem = arguments.output_folder + "/output_" + upper + "_" + file_name_part(goal_label);
    if (arguments.format == foon::retrieve::TreeFormat::pddl) {
      std::vector<std::size_t> units = answer.check.executable ? answer.check.execution_order : answer.result.units;
      if (arguments.pddl_whole_foon) {
        units.resize(tree_problem.foon().unit_count());
        for (std::size_t unit = 0; unit < units.size(); ++unit) units[unit] = unit;
      }
      const auto pddl =
          foon::search::write_pddl(tree_problem, answer.goal_object(), units, arguments.pddl_form, goal_label);
      if (arguments.output_folder.empty()) {
        std::cout << "; " << name << ": " << goal_label << ": domain\n" << pddl.domain << "; problem\n" << pddl.problem;
      } else {
        files.emplace_back(stem + "_domain.pddl", pddl.domain);
        files.emplace_back(stem + "_problem.pddl", pddl.problem);
        holds.insert(holds.end(), 2, held_by(goal_label, name));
      }
      continue;
    }
    const std::string text = render(tree_problem, answer, arguments);
    const std::string extension = foon::retrieve::tree_format_info(arguments.format).extension;
    if (arguments.output_folder.empty()) {
      if (arguments.format == foon::retrieve::TreeFormat::text) std::cout << "# " << name << ": " << goal_label << "\n";
      std::cout << text;
    } else {
      files.emplace_back(stem + extension, text);
      holds.push_back(held_by(goal_label, name));
    }
    // --assist: a file (or, on standard output, a tree) for each number of steps handed
    // over beyond none (JSON holds all).
    if (arguments.format == foon::retrieve::TreeFormat::json) continue;
    for (std::size_t m = 1; m < answer.assisted.size(); ++m) {
      const auto one = foon::retrieve::with_assisted_tree(answer, answer.assisted[m]);
      if (arguments.output_folder.empty()) {
        std::cout << "# " << name << ": " << goal_label << " with up to " << m << (m == 1 ? " assist" : " assists")
                  << "\n"
                  << render(tree_problem, one, arguments);
      } else {
        std::string file = stem + "_assist";
        file += std::to_string(m);
        file += extension;
        files.emplace_back(std::move(file), render(tree_problem, one, arguments));
        std::string held = held_by(goal_label, name);
        held += " with up to ";
        held += std::to_string(m);
        held += m == 1 ? " assist" : " assists";
        holds.push_back(std::move(held));
      }
    }
  }
  // --render: each picture one more output of the run, replaced with the others or not at all.
  if (!arguments.render.empty()) {
    const std::size_t drawings = files.size();
    files.reserve(2 * drawings);
    for (std::size_t i = 0; i < drawings; ++i) {
      files.emplace_back(foon::picture_path(files[i].first, arguments.render),
                         foon::draw(files[i].second, arguments.render));
      holds.push_back(holds[i] + " drawn");
    }
  }
  refuse_clashing_names(files, holds);
  foon::write_files_atomically(files);
  if (arguments.summary) {
    std::cout << foon::retrieve::summary_table(problem, answers, arguments.methods, goals, arguments.paper);
    if (arguments.assist) std::cout << foon::retrieve::assist_table(problem, answers);
  }
  return all_executable ? foon::exit_code::success : foon::exit_code::no_result;
}

}  // namespace

int main(int argc, char** argv) {
  return foon::tool_main<Arguments>(tool, argc, argv, foon::retrieve::parse_arguments, run);
}
