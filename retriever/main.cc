// foon-retrieve: task trees for goals, from a FOON and what the kitchen holds.
//
// The command line is parsed and checked first (nothing is opened), then the inputs are
// read, then every goal is searched with every method asked for; library errors are caught
// once here and turned into one diagnostic and an exit code.

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/command_line.h"
#include "cli/run_tool.h"
#include "foon/atomic_file.h"
#include "foon/formats.h"
#include "foon/kitchen.h"
#include "foon/search/pddl.h"
#include "foon/text_util.h"
#include "foon/wordnet.h"
#include "retriever/answer.h"
#include "retriever/report.h"
#include "retriever/tree_page.h"

namespace {

constexpr const char* tool = "foon-retrieve";

struct Arguments {
  std::string foon_file, kitchen_file, goals_file, motions_file, utensils_file, output_folder;
  std::vector<foon::retrieve::GoalRequest> goals;
  std::vector<foon::search::Method> methods;
  foon::search::Options options;
  std::string format = "text";
  foon::retrieve::Order order = foon::retrieve::Order::reference;
  std::string render;
  std::string review_pages;
  foon::search::PddlForm pddl_form = foon::search::PddlForm::foon;
  bool pddl_whole_foon = false;
  bool substitute = false;
  std::optional<std::size_t> assist;
  bool cost_given = false;
  bool summary = false;
  bool paper = false;
  bool quiet = false;
};

std::string method_list() {
  std::string text;
  for (const auto& info : foon::search::methods()) {
    std::string name = info.name + (info.alias.empty() ? "" : " (" + info.alias + ")");
    text += "  " + name + std::string(name.size() < 22 ? 22 - name.size() : 1, ' ') + info.help + "\n";
  }
  return text;
}

/// The number OPTION was given, which must be at least SMALLEST.
double number(const char* option, const std::string& text, double smallest) {
  char* end = nullptr;
  const double parsed = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || parsed < smallest) {
    throw foon::UsageError{std::string("option ") + option + " needs a number of at least " +
                           std::to_string(static_cast<int>(smallest)) + ", not '" + text + "'"};
  }
  return parsed;
}

foon::cli::Choice method_choice() {
  foon::cli::Choice choice{"method", {}, "--method list names them all"};
  for (const auto& info : foon::search::methods()) {
    choice.values.push_back(info.name);
    if (!info.alias.empty()) choice.values.push_back(info.alias);
  }
  choice.values.emplace_back("list");
  return choice;
}

void add_input_options(foon::cli::CommandLine& command_line, Arguments& arguments) {
  command_line.heading("Inputs");
  command_line.option("--foon", "FILE", "the FOON, in any dialect foon-merge reads", arguments.foon_file);
  command_line.option("--kitchen", "FILE",
                      "JSON list of objects {\"label\", \"states\", \"ingredients\", \"container\"}",
                      arguments.kitchen_file);
  command_line.option("--goals", "FILE", "the goals, in the same shape", arguments.goals_file);
  command_line.option(
      "--goal", "LABEL",
      "a goal by label; qualify it with --state S, --ingredient I (each repeatable) and --container C; may be given "
      "more than once",
      [&](const std::string& label) {
        foon::retrieve::GoalRequest goal;
        goal.object.label = foon::to_lower(foon::rtrim(label));
        goal.label_only = true;
        goal.place = "--goal";
        arguments.goals.push_back(goal);
      },
      foon::cli::Completes::nothing);
  // The qualifiers of the --goal before them.
  const auto current_goal = [&arguments](const char* option) -> foon::retrieve::GoalRequest& {
    if (arguments.goals.empty())
      throw foon::UsageError{std::string(option) + " qualifies a --goal, which must come first"};
    arguments.goals.back().label_only = false;
    return arguments.goals.back();
  };
  command_line.option(
      "--state", "S", "a state of the --goal before it",
      [=](const std::string& state) {
        current_goal("--state").object.states.push_back(foon::to_lower(foon::rtrim(state)));
      },
      foon::cli::Completes::nothing);
  command_line.option(
      "--ingredient", "I", "an ingredient of the --goal before it",
      [=](const std::string& ingredient) { current_goal("--ingredient").object.ingredients.push_back(ingredient); },
      foon::cli::Completes::nothing);
  command_line.option(
      "--container", "C", "the container of the --goal before it",
      [=](const std::string& container) { current_goal("--container").object.container = container; },
      foon::cli::Completes::nothing);
  command_line.option("--motions", "FILE",
                      "success rates, \"motion<TAB>rate\" lines (success-rate, --cost success); without it every "
                      "motion's rate is 0",
                      arguments.motions_file);
  command_line.option("--utensils", "FILE", "utensil labels, one a line (the utensil rule); without it, none",
                      arguments.utensils_file);
}

void add_search_options(foon::cli::CommandLine& command_line, Arguments& arguments) {
  command_line.heading("Searches");
  command_line.option("--method", "M",
                      "one of the methods below (repeatable; default: all of them); --method list prints them",
                      method_choice(), [&](const std::string& name) {
                        if (name == "list") foon::cli::CommandLine::answer(method_list());
                        arguments.methods.push_back(*foon::search::parse_method(name));
                      });
  command_line.option(
      "--max-depth", "N", "ids: the largest depth limit (default 100)",
      [&](const std::string& text) {
        arguments.options.max_depth = static_cast<std::size_t>(number("--max-depth", text, 1));
      },
      foon::cli::Completes::nothing);
  command_line.option(
      "--time-limit", "S",
      "seconds each goal may take, per method (default: none); optimal then gives the cheapest tree it found, and says "
      "it is not proved",
      [&](const std::string& text) { arguments.options.time_limit = number("--time-limit", text, 0); },
      foon::cli::Completes::nothing);
  command_line.flag("--grounded",
                    "ids: an object already on the path is a dead end, not done, so only executable trees are found",
                    arguments.options.grounded);
  command_line.option("--cost", "C",
                      "optimal and knuth: steps (default; each step counts 1) or success (the tree most likely to "
                      "succeed, by the motions' success rates)",
                      {"cost", {"steps", "success"}, ""}, [&](const std::string& cost) {
                        arguments.cost_given = true;
                        arguments.options.cost =
                            cost == "steps" ? foon::search::Cost::steps : foon::search::Cost::success;
                      });
  command_line.flag("--prune",
                    "drop every step the goal does not need from each tree (one whose outputs are unused, or all made "
                    "by another step); optimal's trees never hold one",
                    arguments.options.prune);
  command_line.option(
      "--assist", "N",
      "with optimal and --cost success (which it implies): for each M from 0 to N, the tree and the M steps to hand "
      "to a person that give the robot's remaining steps the highest chance of all succeeding, over every tree; "
      "outputs mark each step robot or human, output_OPTIMAL_<goal>_assist<M> files hold M >= 1, and --summary "
      "prints the table M -> probability -> steps handed over",
      [&](const std::string& text) { arguments.assist = static_cast<std::size_t>(number("--assist", text, 0)); },
      foon::cli::Completes::nothing);
  command_line.flag("--substitute",
                    "when no executable tree makes a goal, swap what the kitchen lacks for what it has: a WordNet "
                    "synonym, the hypernym, or a sibling (\"vegetable oil\" or \"sesame oil\" for \"olive oil\"), "
                    "renamed through the whole tree and the goal; the fewest substitutions win (at most two), and "
                    "every output says which were made",
                    arguments.substitute);
}

void add_output_options(foon::cli::CommandLine& command_line, Arguments& arguments) {
  command_line.heading("Outputs");
  command_line.option("-o,--output", "DIR", "write output_<METHOD>_<goal>.<ext> files there (else: standard output)",
                      arguments.output_folder, foon::cli::Completes::folder);
  command_line.option(
      "-f,--format", "F",
      "text (the course's task-tree files; default), json, plan, dot, html (a page: the tree drawn, the steps in "
      "order, what the kitchen gave, the videos each step was seen in), pddl (a domain and a problem for classical "
      "planners: _domain.pddl and _problem.pddl files)",
      {"format", {"text", "json", "plan", "dot", "html", "pddl"}, ""},
      [&](const std::string& format) { arguments.format = format; });
  command_line.option("--pddl-form", "F",
                      "pddl: foon (default; one is_available fact per object, the form that replicates retrieval) "
                      "or ocp (object-centred predicates)",
                      {"PDDL form", {"foon", "ocp"}, ""}, [&](const std::string& form) {
                        arguments.pddl_form =
                            form == "foon" ? foon::search::PddlForm::foon : foon::search::PddlForm::ocp;
                      });
  command_line.option("--pddl-scope", "S", "pddl: tree (default; the task tree's units) or foon (every unit)",
                      {"PDDL scope", {"tree", "foon"}, ""},
                      [&](const std::string& scope) { arguments.pddl_whole_foon = scope == "foon"; });
  command_line.option("--order", "O", "text: reference (default; as the course prints them) or execution",
                      {"order", {"reference", "execution"}, ""}, [&](const std::string& order) {
                        arguments.order =
                            order == "reference" ? foon::retrieve::Order::reference : foon::retrieve::Order::execution;
                      });
  command_line.option(
      "--review-pages", "DIR/",
      "html: where the videos' review pages are (make review's), relative to the page: each step's sources link to "
      "their step there",
      [&](const std::string& folder) {
        arguments.review_pages = folder;
        if (!folder.empty() && folder.back() != '/') arguments.review_pages += '/';
      },
      foon::cli::Completes::folder);
  command_line.option("--render", "png|svg", "with --format dot and -o: also run Graphviz's dot on each file",
                      {"picture format", {"png", "svg"}, ""},
                      [&](const std::string& name) { arguments.render = name; });
  command_line.flag("--summary", "print the table of units per goal and method", arguments.summary);
  command_line.flag("--paper", "with --summary: the paper's Table I beside it", arguments.paper);
  command_line.flag("-q,--quiet", "no note for the trees that are executable (problems are still told)",
                    arguments.quiet);
}

std::optional<Arguments> parse_arguments(int argc, char** argv) {
  Arguments arguments;
  foon::cli::CommandLine command_line(
      {tool,
       "Usage: foon-retrieve --foon FOON --kitchen KITCHEN (--goals GOALS | --goal LABEL [qualifiers]) [options]\n",
       R"(Finds task trees: the functional units that, done in order, make each goal from what the
kitchen holds. Every tree is checked: complete (every input is in the kitchen or made by a
step), and executable (the steps can be put in an order where each follows the steps that
make its inputs).
)",
       R"(  0  an executable tree for every goal, by every method
  1  some goal has no tree, or only one that is not executable
  2  usage error (also: a goal that matches several object nodes)
  3  bad input data: a file is unreadable or malformed
)"});
  add_input_options(command_line, arguments);
  add_search_options(command_line, arguments);
  add_output_options(command_line, arguments);
  command_line.help_appendix([] { return "Methods:\n" + method_list(); });
  if (!command_line.parse(argc, argv)) return std::nullopt;
  if (arguments.foon_file.empty()) throw foon::UsageError{"--foon FILE is required"};
  if (arguments.kitchen_file.empty()) throw foon::UsageError{"--kitchen FILE is required"};
  if (arguments.goals_file.empty() == arguments.goals.empty())
    throw foon::UsageError{"give either --goals FILE or --goal LABEL"};
  if (!arguments.render.empty() && (arguments.format != "dot" || arguments.output_folder.empty())) {
    throw foon::UsageError{"--render needs --format dot and -o DIR"};
  }
  if (arguments.paper && !arguments.summary) throw foon::UsageError{"--paper goes with --summary"};
  if (arguments.assist) {
    const bool only_optimal = std::all_of(arguments.methods.begin(), arguments.methods.end(),
                                          [](foon::search::Method m) { return m == foon::search::Method::optimal; });
    if (!only_optimal) throw foon::UsageError{"--assist goes with --method optimal only"};
    if (arguments.cost_given && arguments.options.cost != foon::search::Cost::success) {
      throw foon::UsageError{"--assist goes with --cost success (the chance that the robot's steps succeed)"};
    }
    if (arguments.format == "pddl" || arguments.format == "dot" || arguments.format == "html") {
      throw foon::UsageError{"--assist writes text, plan or json, not " + arguments.format};
    }
    arguments.methods = {foon::search::Method::optimal};
    arguments.options.cost = foon::search::Cost::success;
  }
  if (arguments.methods.empty()) {
    for (const auto& info : foon::search::methods()) arguments.methods.push_back(info.method);
  }
  return arguments;
}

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

std::string extension(const std::string& format) {
  if (format == "json") return ".json";
  if (format == "plan") return ".plan.txt";
  if (format == "dot") return ".dot";
  if (format == "html") return ".html";
  return ".txt";
}

std::string render(const foon::search::Problem& problem, const foon::retrieve::Answer& answer,
                   const Arguments& arguments) {
  if (arguments.format == "json") return foon::retrieve::json_text(problem, answer);
  if (arguments.format == "plan") return foon::retrieve::plan_text(problem, answer);
  if (arguments.format == "dot") return foon::retrieve::dot_text(problem, answer);
  if (arguments.format == "html") return foon::retrieve::tree_page(problem, answer, arguments.review_pages);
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
    for (const auto& object : foon::read_object_list(arguments.goals_file, diagnostics)) {
      requests.push_back({object, false, arguments.goals_file});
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

  const foon::search::Problem problem(read.foon, kitchen, utensils, rates);
  const std::vector<foon::retrieve::ResolvedGoal> goals = foon::retrieve::resolve_goals(read.foon, requests);
  const bool goal_not_found =
      std::any_of(goals.begin(), goals.end(), [](const foon::retrieve::ResolvedGoal& goal) { return !goal.object; });
  if ((arguments.substitute || goal_not_found) && !foon::WordNet::instance().available()) {
    std::cerr << tool << ": note: " << foon::WordNet::instance().missing_note() << "\n";
  }
  bool ambiguous = false;
  for (const auto& goal : goals) {
    if (!goal.note.empty()) std::cerr << tool << ": note: " << goal.request.place << ": " << goal.note << "\n";
    if (!goal.object) {
      std::cerr << tool << ": error: " << goal.request.place << ": " << goal.problem << "\n";
      ambiguous = ambiguous || goal.problem.find("not in the FOON") == std::string::npos;
    }
  }
  if (ambiguous) return foon::exit_code::usage;

  std::vector<foon::retrieve::Answer> answers;
  const foon::retrieve::SearchInputs inputs{kitchen, utensils, rates};
  for (const auto& goal : goals) {
    if (!goal.object) continue;
    for (const auto method : arguments.methods) {
      answers.push_back(foon::retrieve::answer_goal(
          problem, goal, {method, arguments.options, arguments.assist, arguments.substitute, inputs}));
    }
  }

  bool all_executable = answers.size() == goals.size() * arguments.methods.size();
  if (!arguments.output_folder.empty()) foon::make_folders(arguments.output_folder);
  std::vector<std::pair<std::string, std::string>> files;  // written together, with one sync
  for (const auto& answer : answers) {
    const foon::search::Problem& tree_problem = answer.problem_in(problem);
    const std::string& name = foon::search::method_info(answer.method).name;
    const std::string& goal_label = answer.goal->name;
    all_executable = all_executable && answer.executable();
    if (!answer.executable() || !arguments.quiet) {
      std::cerr << tool << ": " << (answer.executable() ? "note" : "warning") << ": " << goal_label << " by " << name
                << ": " << answer.verdict(tree_problem) << "\n";
    }
    for (std::size_t m = 1; m < answer.assisted.size() && !arguments.quiet; ++m) {
      const auto one = foon::retrieve::with_assisted_tree(answer, answer.assisted[m]);
      std::cerr << tool << ": note: " << goal_label << " by " << name << " with up to " << m << " assist"
                << (m == 1 ? "" : "s") << ": " << one.verdict(tree_problem) << "\n";
    }
    // No tree, nothing to write (the verdict above says why); an empty tree is written.
    if (answer.result.outcome != foon::search::SearchResult::Outcome::found) continue;
    std::string upper = name;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const std::string stem = arguments.output_folder + "/output_" + upper + "_" + file_name_part(goal_label);
    if (arguments.format == "pddl") {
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
      }
      continue;
    }
    const std::string text = render(tree_problem, answer, arguments);
    if (arguments.output_folder.empty()) {
      if (arguments.format == "text") std::cout << "# " << name << ": " << goal_label << "\n";
      std::cout << text;
      continue;
    }
    files.emplace_back(stem + extension(arguments.format), text);
    // --assist: a file for each number of steps handed over beyond none (JSON holds all).
    if (arguments.format == "json") continue;
    for (std::size_t m = 1; m < answer.assisted.size(); ++m) {
      const auto one = foon::retrieve::with_assisted_tree(answer, answer.assisted[m]);
      files.emplace_back(stem + "_assist" + std::to_string(m) + extension(arguments.format),
                         render(tree_problem, one, arguments));
    }
  }
  foon::write_files_atomically(files);
  if (!arguments.render.empty()) {
    for (const auto& [path, text] : files) foon::render_with_graphviz(path, arguments.render);
  }
  if (arguments.summary) {
    std::cout << foon::retrieve::summary_table(answers, arguments.methods, goals, arguments.paper);
    if (arguments.assist) std::cout << foon::retrieve::assist_table(problem, answers);
  }
  return all_executable ? foon::exit_code::success : foon::exit_code::no_result;
}

}  // namespace

int main(int argc, char** argv) {
  return foon::tool_main<Arguments>(tool, argc, argv, parse_arguments, run);
}
