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

/// What the answers make, as it is made: the sinks of what is said and printed, and the files.
struct Emitted {
  const DiagnosticSink& say;
  const TextSink& print;
  TreeOutputs& outputs;
};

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
void add_pddl(const search::Problem& problem, const Answer& answer, const TreeOutputRequest& request, Emitted& out) {
  std::vector<std::size_t> units = answer.check.executable ? answer.check.execution_order : answer.result.units;
  if (request.pddl_whole_foon) {
    units.resize(problem.foon().unit_count());
    for (std::size_t unit = 0; unit < units.size(); ++unit) units[unit] = unit;
  }
  const std::string& goal = answer.goal->name;
  const auto pddl = search::write_pddl(problem, answer.goal_object(), units, request.pddl_form, goal);
  if (request.folder.empty()) {
    out.print("; " + search::method_info(answer.method).name + ": " + goal + ": domain\n");
    out.print(pddl.domain);
    out.print("; problem\n");
    out.print(pddl.problem);
    return;
  }
  const std::string stem = output_stem(request.folder, answer.method, goal);
  out.outputs.files.add(stem + "_domain.pddl", pddl.domain, held_by(goal, answer.method));
  out.outputs.files.add(stem + "_problem.pddl", pddl.problem, held_by(goal, answer.method));
}

/// The answer's tree and, with --assist, one for each number of steps handed over beyond
/// none (JSON holds all in one).
void add_trees(const search::Problem& problem, const Answer& answer, const TreeOutputRequest& request, Emitted& out) {
  const std::string& name = search::method_info(answer.method).name;
  const std::string& goal = answer.goal->name;
  const std::string stem = output_stem(request.folder, answer.method, goal);
  const std::string extension = tree_format_info(request.format).extension;
  const std::string text = render(problem, answer, request);
  if (request.folder.empty()) {
    if (request.format == TreeFormat::text) out.print("# " + name + ": " + goal + "\n");
    out.print(text);
  } else {
    out.outputs.files.add(stem + extension, text, held_by(goal, answer.method));
  }
  if (request.format == TreeFormat::json) return;
  for (std::size_t m = 1; m < answer.assisted.size(); ++m) {
    const std::string tree = render(problem, with_assisted_tree(answer, answer.assisted[m]), request);
    if (request.folder.empty()) {
      std::string heading = "# " + name;
      heading += ": ";
      heading += goal;
      heading += assists(m);
      heading += "\n";
      out.print(heading);
      out.print(tree);
    } else {
      std::string file = stem + "_assist";
      file += std::to_string(m);
      file += extension;
      std::string held = held_by(goal, answer.method);
      held += assists(m);
      out.outputs.files.add(std::move(file), tree, std::move(held));
    }
  }
}

/// --render: each picture one more output of the run, replaced with the others or not at all.
void add_pictures(const std::string& format, NamedOutputs& files) {
  const std::size_t drawings = files.files.size();
  for (std::size_t i = 0; i < drawings; ++i) {
    std::string picture = picture_path(files.files[i].first, format);
    std::string drawn = draw(files.files[i].second, format);
    std::string held = files.holds[i] + " drawn";
    files.add(std::move(picture), std::move(drawn), std::move(held));
  }
}

}  // namespace

TreeOutputs tree_outputs(const search::Problem& problem, const std::vector<Answer>& answers,
                         const std::vector<ResolvedGoal>& goals, const SearchRequest& search,
                         const TreeOutputRequest& request, const DiagnosticSink& say, const TextSink& print) {
  TreeOutputs outputs;
  Emitted out{say, print, outputs};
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
    const std::string said = answer.goal->name + " by " + search::method_info(answer.method).name;
    outputs.all_executable = outputs.all_executable && answer.executable();
    if (summarise_unmade && !made_by_some.count(answer.goal)) {
      if (summarised.insert(answer.goal).second) print(unmade_summary(problem, answer, search.methods.size()));
      say({"", 0, 0, Severity::warning, said + ": " + answer.verdict(tree_problem)});
      continue;
    }
    // A tree the time limit kept from being proved is one -q still tells of.
    const bool told = answer.executable() && !answer.cut_short();
    if (!told || !request.quiet) {
      say({"", 0, 0, told ? Severity::note : Severity::warning, said + ": " + answer.verdict(tree_problem)});
    }
    for (std::size_t m = 1; m < answer.assisted.size() && !request.quiet; ++m) {
      const auto one = with_assisted_tree(answer, answer.assisted[m]);
      say({"", 0, 0, Severity::note, said + assists(m) + ": " + one.verdict(tree_problem)});
    }
    // Every goal asked gets its file, a goal without a tree too: it says why, in the
    // format's own way (render), so that a program reading DIR can tell it from one not asked.
    if (request.format == TreeFormat::pddl) {
      add_pddl(tree_problem, answer, request, out);
    } else {
      add_trees(tree_problem, answer, request, out);
    }
  }
  if (!request.render.empty()) add_pictures(request.render, outputs.files);
  return outputs;
}

std::string summary_text(const search::Problem& problem, const std::vector<Answer>& answers,
                         const std::vector<ResolvedGoal>& goals, const SearchRequest& search,
                         const TreeOutputRequest& request) {
  if (!request.summary) return "";
  std::string text = summary_table(problem, answers, search.methods, goals, request.paper);
  if (search.assist) text += assist_table(problem, answers);
  return text;
}

}  // namespace foon::retrieve
