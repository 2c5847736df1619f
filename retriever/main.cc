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

#include "foon/atomic_file.h"
#include "foon/cli.h"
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

constexpr const char* usage_text =
    R"(Usage: foon-retrieve --foon FOON --kitchen KITCHEN (--goals GOALS | --goal LABEL [qualifiers]) [options]

Finds task trees: the functional units that, done in order, make each goal from what the
kitchen holds. Every tree is checked: complete (every input is in the kitchen or made by a
step), and executable (the steps can be put in an order where each follows the steps that
make its inputs).

Inputs:
  --foon FILE          the FOON, in any dialect foon-merge reads
  --kitchen FILE       JSON list of objects {"label", "states", "ingredients", "container"}
  --goals FILE         the goals, in the same shape
  --goal LABEL         a goal by label; qualify it with --state S, --ingredient I (each
                       repeatable) and --container C; may be given more than once
  --motions FILE       success rates, "motion<TAB>rate" lines (success-rate, --cost success);
                       without it every motion's rate is 0
  --utensils FILE      utensil labels, one a line (the utensil rule); without it, none

Searches:
  --method M           one of the methods below (repeatable; default: all of them);
                       --method list prints them
  --max-depth N        ids: the largest depth limit (default 100)
  --time-limit S       seconds each goal may take, per method (default: none); optimal then
                       gives the cheapest tree it found, and says it is not proved
  --grounded           ids: an object already on the path is a dead end, not done, so only
                       executable trees are found
  --cost C             optimal and knuth: steps (default; each step counts 1) or success
                       (the tree most likely to succeed, by the motions' success rates)
  --prune              drop every step the goal does not need from each tree (one whose
                       outputs are unused, or all made by another step); optimal's trees
                       never hold one
  --assist N           with optimal and --cost success (which it implies): for each M
                       from 0 to N, the tree and the M steps to hand to a person that
                       give the robot's remaining steps the highest chance of all
                       succeeding, over every tree; outputs mark each step robot or
                       human, output_OPTIMAL_<goal>_assist<M> files hold M >= 1, and
                       --summary prints the table M -> probability -> steps handed over
  --substitute         when no executable tree makes a goal, swap what the kitchen lacks
                       for what it has: a WordNet synonym, the hypernym, or a sibling
                       ("vegetable oil" or "sesame oil" for "olive oil"), renamed through
                       the whole tree and the goal; the fewest substitutions win (at most
                       two), and every output says which were made

Outputs:
  -o, --output DIR     write output_<METHOD>_<goal>.<ext> files there (else: standard output)
  --format F           text (the course's task-tree files; default), json, plan, dot, html
                       (a page: the tree drawn, the steps in order, what the kitchen gave,
                       the videos each step was seen in), pddl
                       (a domain and a problem for classical planners: _domain.pddl and
                       _problem.pddl files)
  --pddl-form F        pddl: foon (default; one is_available fact per object, the form
                       that replicates retrieval) or ocp (object-centred predicates)
  --pddl-scope S       pddl: tree (default; the task tree's units) or foon (every unit)
  --order O            text: reference (default; as the course prints them) or execution
  --review-pages DIR/  html: where the videos' review pages are (make review's), relative
                       to the page: each step's sources link to their step there
  --render png|svg     with --format dot and -o: also run Graphviz's dot on each file
  --summary            print the table of units per goal and method
  --paper              with --summary: the paper's Table I beside it
  -q, --quiet          no note for the trees that are executable (problems are still told)
  -h, --help           print this help and exit
      --version        print the version and exit

Exit status:
  0  an executable tree for every goal, by every method
  1  some goal has no tree, or only one that is not executable
  2  usage error (also: a goal that matches several object nodes)
  3  bad input data: a file is unreadable or malformed
)";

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

std::optional<Arguments> parse_arguments(int argc, char** argv) {
  Arguments arguments;
  std::vector<std::string> words(argv + 1, argv + argc);
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& word = words[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= words.size()) throw foon::UsageError{"option " + word + " needs a value"};
      return words[++i];
    };
    auto number = [&](double smallest) {
      const std::string text = value();
      char* end = nullptr;
      const double parsed = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || parsed < smallest) {
        std::string message = "option " + word;
        message += " needs a number of at least " + std::to_string(static_cast<int>(smallest));
        message += ", not '" + text + "'";
        throw foon::UsageError{message};
      }
      return parsed;
    };
    auto current_goal = [&]() -> foon::retrieve::GoalRequest& {
      if (arguments.goals.empty()) throw foon::UsageError{word + " qualifies a --goal, which must come first"};
      arguments.goals.back().label_only = false;
      return arguments.goals.back();
    };
    if (word == "-h" || word == "--help") {
      std::cout << usage_text << "\nMethods:\n" << method_list();
      return std::nullopt;
    } else if (word == "--version") {
      std::cout << "foon-retrieve 0.1.0\n";
      return std::nullopt;
    } else if (word == "--foon") {
      arguments.foon_file = value();
    } else if (word == "--kitchen") {
      arguments.kitchen_file = value();
    } else if (word == "--goals") {
      arguments.goals_file = value();
    } else if (word == "--goal") {
      foon::retrieve::GoalRequest goal;
      goal.object.label = foon::to_lower(foon::rtrim(value()));
      goal.label_only = true;
      goal.place = "--goal";
      arguments.goals.push_back(goal);
    } else if (word == "--state") {
      current_goal().object.states.push_back(foon::to_lower(foon::rtrim(value())));
    } else if (word == "--ingredient") {
      current_goal().object.ingredients.push_back(value());
    } else if (word == "--container") {
      current_goal().object.container = value();
    } else if (word == "--motions") {
      arguments.motions_file = value();
    } else if (word == "--utensils") {
      arguments.utensils_file = value();
    } else if (word == "--method") {
      const std::string name = value();
      if (name == "list") {
        std::cout << method_list();
        return std::nullopt;
      }
      const auto method = foon::search::parse_method(name);
      if (!method) {
        std::vector<std::string> names;
        for (const auto& info : foon::search::methods()) names.push_back(info.name);
        const std::string guess = foon::closest_match(name, names);
        throw foon::UsageError{"unknown method '" + name + "'" +
                               (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                               " (--method list names them all)"};
      }
      arguments.methods.push_back(*method);
    } else if (word == "--max-depth") {
      arguments.options.max_depth = static_cast<std::size_t>(number(1));
    } else if (word == "--time-limit") {
      arguments.options.time_limit = number(0);
    } else if (word == "--grounded") {
      arguments.options.grounded = true;
    } else if (word == "--prune") {
      arguments.options.prune = true;
    } else if (word == "--substitute") {
      arguments.substitute = true;
    } else if (word == "--assist") {
      arguments.assist = static_cast<std::size_t>(number(0));
    } else if (word == "--cost") {
      arguments.cost_given = true;
      const std::string cost = value();
      if (cost == "steps") {
        arguments.options.cost = foon::search::Cost::steps;
      } else if (cost == "success") {
        arguments.options.cost = foon::search::Cost::success;
      } else {
        throw foon::UsageError{"unknown cost '" + cost + "'; expected steps or success"};
      }
    } else if (word == "-o" || word == "--output") {
      arguments.output_folder = value();
    } else if (word == "--format") {
      arguments.format = value();
      if (arguments.format != "text" && arguments.format != "json" && arguments.format != "plan" &&
          arguments.format != "dot" && arguments.format != "pddl" && arguments.format != "html") {
        throw foon::UsageError{"unknown format '" + arguments.format +
                               "'; expected text, json, plan, dot, html or pddl"};
      }
    } else if (word == "--pddl-form") {
      const std::string form = value();
      if (form != "foon" && form != "ocp")
        throw foon::UsageError{"unknown PDDL form '" + form + "'; expected foon or ocp"};
      arguments.pddl_form = form == "foon" ? foon::search::PddlForm::foon : foon::search::PddlForm::ocp;
    } else if (word == "--pddl-scope") {
      const std::string scope = value();
      if (scope != "tree" && scope != "foon")
        throw foon::UsageError{"unknown PDDL scope '" + scope + "'; expected tree or foon"};
      arguments.pddl_whole_foon = scope == "foon";
    } else if (word == "--order") {
      const std::string order = value();
      if (order == "reference") {
        arguments.order = foon::retrieve::Order::reference;
      } else if (order == "execution") {
        arguments.order = foon::retrieve::Order::execution;
      } else {
        throw foon::UsageError{"unknown order '" + order + "'; expected reference or execution"};
      }
    } else if (word == "--review-pages") {
      arguments.review_pages = value();
      if (!arguments.review_pages.empty() && arguments.review_pages.back() != '/') arguments.review_pages += '/';
    } else if (word == "--render") {
      arguments.render = value();
      if (arguments.render != "png" && arguments.render != "svg") {
        throw foon::UsageError{"--render takes png or svg, not '" + arguments.render + "'"};
      }
    } else if (word == "--summary") {
      arguments.summary = true;
    } else if (word == "--paper") {
      arguments.paper = true;
    } else if (word == "-q" || word == "--quiet") {
      arguments.quiet = true;
    } else {
      throw foon::UsageError{"unknown option '" + word + "'"};
    }
  }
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
  foon::ReadResult read = foon::read_file(arguments.foon_file, foon::ObjectModel::assignment);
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
