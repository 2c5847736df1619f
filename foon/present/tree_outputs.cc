#include "foon/present/tree_outputs.h"

#include <set>

#include "foon/present/graphviz.h"
#include "foon/present/tree_page.h"

namespace foon::retrieve {

const std::vector<TreeFormatInfo>& tree_formats() {
  static const std::vector<TreeFormatInfo> table = {
      {TreeFormat::text, "text", ".txt"},         {TreeFormat::json, "json", ".json"},
      {TreeFormat::plan, "plan", ".plan.txt"},    {TreeFormat::dot, "dot", ".dot"},
      {TreeFormat::html, "html", ".html"},        {TreeFormat::pddl, "pddl", ".pddl"},
      {TreeFormat::clips, "clips", ".clips.csv"},
  };
  return table;
}

const TreeFormatInfo& tree_format_info(TreeFormat format) {
  for (const auto& info : tree_formats()) {
    if (info.format == format) return info;
  }
  return tree_formats().front();
}

void check(const TreeOutputRequest& request, const SearchRequest& search) {
  if (!request.render.empty() && (request.format != TreeFormat::dot || request.folder.empty())) {
    throw RequestError("--render needs --format dot and -o DIR");
  }
  if (request.paper && !request.summary) throw RequestError("--paper goes with --summary");
  if (search.assist && request.format != TreeFormat::text && request.format != TreeFormat::plan &&
      request.format != TreeFormat::json) {
    throw RequestError(std::string("--assist writes text, plan or json, not ") + tree_format_info(request.format).name);
  }
}

namespace {

std::string render(const search::Problem& problem, const Answer& answer, const TreeOutputRequest& request) {
  switch (request.format) {
    case TreeFormat::json:
      return json_text(problem, answer);
    case TreeFormat::plan:
      return plan_text(problem, answer);
    case TreeFormat::dot:
      return dot_text(problem, answer);
    case TreeFormat::html:
      return tree_page(problem, answer, request.review_pages);
    case TreeFormat::clips:
      return clips_text(problem, answer, request.spreadsheet_safe);
    case TreeFormat::text:
    case TreeFormat::pddl:  // written on its own (pddl_outputs)
      break;
  }
  return course_text(problem, answer, request.order);
}

std::string assists(std::size_t m) {
  return " with up to " + std::to_string(m) + (m == 1 ? " assist" : " assists");
}

/// On standard output, with several methods, a goal that none can make is a short summary,
/// not a partial tree by each (each method's own verdict is on standard error).
std::string unmade_summary(const search::Problem& problem, const Answer& answer, std::size_t methods) {
  // What stands in the way, when the kitchen cannot make it; else the methods' trees fell
  // short (a limit, a loop), as each verdict says.
  const bool makeable = retrieve::makeable(problem, answer.goal_object());
  return "# " + answer.goal->name + ": no executable tree by any of the " + std::to_string(methods) + " methods; " +
         (makeable ? std::string("the kitchen can make it, but each method's tree falls short (its verdict is on "
                                 "standard error)")
                   : lacking_text(problem, answer.goal_object())) +
         "; --method M prints that method's partial tree\n";
}

/// --format pddl: a domain and a problem for the tree (or, with pddl_whole_foon, every unit).
void add_pddl(const search::Problem& problem, const Answer& answer, const TreeOutputRequest& request,
              TreeOutputs& outputs) {
  std::vector<std::size_t> units = answer.check.executable ? answer.check.execution_order : answer.result.units;
  if (request.pddl_whole_foon) {
    units.resize(problem.foon().unit_count());
    for (std::size_t unit = 0; unit < units.size(); ++unit) units[unit] = unit;
  }
  const std::string& goal = answer.goal->name;
  const auto pddl = search::write_pddl(problem, answer.goal_object(), units, request.pddl_form, goal);
  if (request.folder.empty()) {
    outputs.printed += "; " + search::method_info(answer.method).name + ": " + goal + ": domain\n" + pddl.domain +
                       "; problem\n" + pddl.problem;
    return;
  }
  const std::string stem = output_stem(request.folder, answer.method, goal);
  outputs.files.add(stem + "_domain.pddl", pddl.domain, held_by(goal, answer.method));
  outputs.files.add(stem + "_problem.pddl", pddl.problem, held_by(goal, answer.method));
}

/// The answer's tree and, with --assist, one for each number of steps handed over beyond
/// none (JSON holds all in one).
void add_trees(const search::Problem& problem, const Answer& answer, const TreeOutputRequest& request,
               TreeOutputs& outputs) {
  const std::string& name = search::method_info(answer.method).name;
  const std::string& goal = answer.goal->name;
  const std::string stem = output_stem(request.folder, answer.method, goal);
  const std::string extension = tree_format_info(request.format).extension;
  const std::string text = render(problem, answer, request);
  if (request.folder.empty()) {
    if (request.format == TreeFormat::text) outputs.printed += "# " + name + ": " + goal + "\n";
    outputs.printed += text;
  } else {
    outputs.files.add(stem + extension, text, held_by(goal, answer.method));
  }
  if (request.format == TreeFormat::json) return;
  for (std::size_t m = 1; m < answer.assisted.size(); ++m) {
    const std::string tree = render(problem, with_assisted_tree(answer, answer.assisted[m]), request);
    if (request.folder.empty()) {
      outputs.printed += "# " + name + ": " + goal + assists(m) + "\n" + tree;
    } else {
      outputs.files.add(stem + "_assist" + std::to_string(m) + extension, tree,
                        held_by(goal, answer.method) + assists(m));
    }
  }
}

}  // namespace

TreeOutputs tree_outputs(const search::Problem& problem, const std::vector<Answer>& answers,
                         const std::vector<ResolvedGoal>& goals, const SearchRequest& search,
                         const TreeOutputRequest& request) {
  TreeOutputs outputs;
  outputs.all_executable = answers.size() == goals.size() * search.methods.size();
  std::set<const ResolvedGoal*> made_by_some;
  for (const auto& answer : answers) {
    if (answer.executable()) made_by_some.insert(answer.goal);
  }
  const bool summarise_unmade =
      request.folder.empty() && search.methods.size() > 1 && request.format != TreeFormat::json;
  std::set<const ResolvedGoal*> summarised;
  for (const auto& answer : answers) {
    const search::Problem& tree_problem = answer.problem_in(problem);
    const std::string said = answer.goal->name + " by " + search::method_info(answer.method).name + ": ";
    outputs.all_executable = outputs.all_executable && answer.executable();
    if (summarise_unmade && !made_by_some.count(answer.goal)) {
      if (summarised.insert(answer.goal).second)
        outputs.printed += unmade_summary(problem, answer, search.methods.size());
      outputs.messages.push_back({"", 0, 0, Severity::warning, said + answer.verdict(tree_problem)});
      continue;
    }
    // A tree the time limit kept from being proved is one -q still tells of.
    const bool told = answer.executable() && !answer.cut_short();
    if (!told || !request.quiet) {
      outputs.messages.push_back(
          {"", 0, 0, told ? Severity::note : Severity::warning, said + answer.verdict(tree_problem)});
    }
    for (std::size_t m = 1; m < answer.assisted.size() && !request.quiet; ++m) {
      const auto one = with_assisted_tree(answer, answer.assisted[m]);
      outputs.messages.push_back({"", 0, 0, Severity::note,
                                  answer.goal->name + " by " + search::method_info(answer.method).name + assists(m) +
                                      ": " + one.verdict(tree_problem)});
    }
    // Every goal asked gets its file, a goal without a tree too: it says why, in the
    // format's own way (render), so that a program reading DIR can tell it from one not asked.
    if (request.format == TreeFormat::pddl) {
      add_pddl(tree_problem, answer, request, outputs);
    } else {
      add_trees(tree_problem, answer, request, outputs);
    }
  }
  // --render: each picture one more output of the run, replaced with the others or not at all.
  if (!request.render.empty()) {
    const std::size_t drawings = outputs.files.files.size();
    for (std::size_t i = 0; i < drawings; ++i) {
      std::string picture = picture_path(outputs.files.files[i].first, request.render);
      std::string drawn = draw(outputs.files.files[i].second, request.render);
      std::string held = outputs.files.holds[i] + " drawn";
      outputs.files.add(std::move(picture), std::move(drawn), std::move(held));
    }
  }
  if (request.summary) {
    outputs.printed += summary_table(problem, answers, search.methods, goals, request.paper);
    if (search.assist) outputs.printed += assist_table(problem, answers);
  }
  return outputs;
}

}  // namespace foon::retrieve
