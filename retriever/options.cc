#include "retriever/options.h"

#include <algorithm>
#include <cstdlib>

#include "cli/command_line.h"
#include "cli/run_tool.h"
#include "foon/formats/kitchen.h"
#include "foon/formats/label_rule.h"
#include "foon/util/cores.h"
#include "foon/util/text_util.h"

namespace foon::retrieve {

namespace {

std::vector<std::string> tree_format_names() {
  std::vector<std::string> names;
  for (const auto& info : tree_formats()) names.emplace_back(info.name);
  return names;
}

std::string method_list() {
  std::string text;
  for (const auto& info : foon::search::methods()) {
    std::string name = info.name + (info.alias.empty() ? "" : " (" + info.alias + ")");
    text += "  " + name + std::string(name.size() < 22 ? 22 - name.size() : 1, ' ') + info.help + "\n";
  }
  return text;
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

/// A goal's label, state, ingredient or container that no FOON can hold (not UTF-8, a
/// control character: the label rule's) is a usage error, never echoed back as it came.
void refuse_unfit(const char* option, const std::string& value) {
  if (const auto fault = foon::field_fault(value)) throw foon::UsageError{std::string(option) + ": the text " + *fault};
}

void add_input_options(foon::cli::CommandLine& command_line, Arguments& arguments) {
  command_line.heading("Inputs");
  command_line.option("--foon", "FILE", "the FOON, in any dialect foon-merge reads", arguments.files.foon);
  command_line.option("--kitchen", "FILE",
                      "JSON list of objects {\"label\", \"states\", \"ingredients\", \"container\"}; a state may be "
                      "a relation, {\"covered\": \"aluminium foil\"} (docs/formats.md)",
                      arguments.files.kitchen);
  command_line.option("--goals", "FILE", "the goals, in the same shape; an entry may add \"any\": true (as --any)",
                      arguments.files.goals);
  command_line.option(
      "--goal", "LABEL",
      "a goal by label; qualify it with --state S, --ingredient I (each repeatable) and --container C; may be given "
      "more than once",
      [&](const std::string& label) {
        refuse_unfit("--goal", label);
        foon::retrieve::GoalRequest goal;
        goal.object.label = foon::kitchen_spelling(label);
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
        refuse_unfit("--state", state);
        current_goal("--state").object.states.push_back(foon::kitchen_spelling(state));
      },
      foon::cli::Completes::nothing);
  command_line.option(
      "--ingredient", "I", "an ingredient of the --goal before it",
      [=](const std::string& ingredient) {
        refuse_unfit("--ingredient", ingredient);
        current_goal("--ingredient").object.ingredients.push_back(ingredient);
      },
      foon::cli::Completes::nothing);
  command_line.option(
      "--container", "C", "the container of the --goal before it",
      [=](const std::string& container) {
        refuse_unfit("--container", container);
        current_goal("--container").object.container = container;
      },
      foon::cli::Completes::nothing);
  command_line.flag("--any",
                    "with the --goal before it: of the object nodes that match it, whichever has the best tree by each "
                    "method (executable, then the fewest steps); without it, the one marked as the goal, else one the "
                    "kitchen can make, else the first",
                    [&](const std::string&) {
                      if (arguments.goals.empty())
                        throw foon::UsageError{"--any qualifies a --goal, which must come first"};
                      arguments.goals.back().any = true;
                    });
  command_line.option("--motions", "FILE",
                      "success rates, \"motion<TAB>rate\" lines (success-rate, --cost success); without it every "
                      "motion's rate is 0",
                      arguments.files.motions);
  command_line.option("--utensils", "FILE", "utensil labels, one a line (the utensil rule); without it, none",
                      arguments.files.utensils);
}

void add_search_options(foon::cli::CommandLine& command_line, Arguments& arguments) {
  command_line.heading("Searches");
  command_line.option("--method", "M",
                      "one of the methods below (repeatable; default: all of them); --method list prints them",
                      method_choice(), [&](const std::string& name) {
                        if (name == "list") foon::cli::CommandLine::answer(method_list());
                        arguments.search.methods.push_back(*foon::search::parse_method(name));
                      });
  command_line.option(
      "--max-depth", "N", "ids: the largest depth limit (default 100)",
      [&](const std::string& text) {
        arguments.search.options.max_depth = foon::cli::whole_number("--max-depth", text, 1, most_depth);
      },
      foon::cli::Completes::nothing);
  command_line.option(
      "--time-limit", "S",
      "seconds each goal may take, per method, for every search it needs (with --assist and --substitute too; "
      "default 10; 0: no limit); optimal then gives the cheapest tree it found, not proved, with the fewest steps "
      "any tree can have as far as it proved (\"17 steps, at least 15\"); ids says the depth it searched in full",
      [&](const std::string& text) {
        arguments.search.options.time_limit = foon::cli::seconds("--time-limit", text, most_seconds);
      },
      foon::cli::Completes::nothing);
  command_line.flag("--grounded",
                    "ids: an object already on the path is a dead end, not done, so only executable trees are found",
                    arguments.search.options.grounded);
  command_line.option("--cost", "C",
                      "optimal and knuth: steps (default; each step counts 1) or success (the tree most likely to "
                      "succeed, by the motions' success rates)",
                      {"cost", {"steps", "success"}, ""}, [&](const std::string& cost) {
                        arguments.search.cost_given = true;
                        arguments.search.options.cost =
                            cost == "steps" ? foon::search::Cost::steps : foon::search::Cost::success;
                      });
  command_line.flag("--prune",
                    "drop every step the goal does not need from each tree (one whose outputs are unused, or all made "
                    "by another step); optimal's trees never hold one",
                    arguments.search.options.prune);
  command_line.option(
      "--assist", "N",
      "with optimal and --cost success (which it implies): for each M from 0 to N, the tree and the M steps to hand "
      "to a person that give the robot's remaining steps the highest chance of all succeeding, over every tree; "
      "outputs mark each step robot or human, output_OPTIMAL_<goal>_assist<M> files hold M >= 1, and --summary "
      "prints the table M -> probability -> steps handed over; past the tree's number of steps (all handed over) "
      "N adds nothing",
      [&](const std::string& text) {
        arguments.search.assist = foon::cli::whole_number("--assist", text, 0, most_assists);
      },
      foon::cli::Completes::nothing);
  command_line.flag("--substitute",
                    "when no executable tree makes a goal, swap what the kitchen lacks for what it has: a WordNet "
                    "synonym, the hypernym, or a sibling (\"vegetable oil\" or \"sesame oil\" for \"olive oil\"), "
                    "renamed through the whole tree and the goal; the fewest substitutions win (at most two), and "
                    "every output says which were made",
                    arguments.search.substitute);
}

void add_output_options(foon::cli::CommandLine& command_line, Arguments& arguments) {
  command_line.heading("Outputs");
  command_line.option("-o,--output", "DIR",
                      "write output_<METHOD>_<goal>.<ext> files there (else, and with '-': standard output), all "
                      "replaced together once every one is written; a file there that is a FIFO or a device is "
                      "written into, a symbolic link's file replaced",
                      arguments.output.folder, foon::cli::Completes::folder);
  command_line.option(
      "-f,--format", "F",
      "text (the course's task-tree files; default), json, plan, dot, html (a page: the tree drawn, the steps in "
      "order, what the kitchen gave, the videos each step was seen in), pddl (a domain and a problem for classical "
      "planners: _domain.pddl and _problem.pddl files), clips (CSV: a row for each step and each video it was seen "
      "in, in execution order, with the start and end seconds)",
      {"format", tree_format_names(), ""}, [&](const std::string& name) {
        for (const auto& info : tree_formats()) {
          if (name == info.name) arguments.output.format = info.format;
        }
      });
  command_line.option("--pddl-form", "F",
                      "pddl: foon (default; one is_available fact per object, the form that replicates retrieval) "
                      "or ocp (object-centred predicates)",
                      {"PDDL form", {"foon", "ocp"}, ""}, [&](const std::string& form) {
                        arguments.output.pddl_form =
                            form == "foon" ? foon::search::PddlForm::foon : foon::search::PddlForm::ocp;
                      });
  command_line.option("--pddl-scope", "S", "pddl: tree (default; the task tree's units) or foon (every unit)",
                      {"PDDL scope", {"tree", "foon"}, ""},
                      [&](const std::string& scope) { arguments.output.pddl_whole_foon = scope == "foon"; });
  command_line.option("--order", "O", "text: reference (default; as the course prints them) or execution",
                      {"order", {"reference", "execution"}, ""}, [&](const std::string& order) {
                        arguments.output.order =
                            order == "reference" ? foon::retrieve::Order::reference : foon::retrieve::Order::execution;
                      });
  command_line.option(
      "--review-pages", "DIR/",
      "html: where the videos' review pages are (make review's), relative to the page: each step's sources link to "
      "their step there",
      [&](const std::string& folder) {
        arguments.output.review_pages = folder;
        if (!folder.empty() && folder.back() != '/') arguments.output.review_pages += '/';
      },
      foon::cli::Completes::folder);
  command_line.option("--render", "png|svg", "with --format dot and -o: also run Graphviz's dot on each file",
                      {"picture format", {"png", "svg"}, ""},
                      [&](const std::string& name) { arguments.output.render = name; });
  command_line.flag("--spreadsheet-safe",
                    "clips: write a cell that starts with =, +, -, @, a tab or a carriage return (which a spreadsheet "
                    "would run as a formula) with a ' first; without it, every cell holds the bytes of its labels",
                    arguments.output.spreadsheet_safe);
  command_line.flag("--summary", "print the table of units per goal and method", arguments.output.summary);
  command_line.flag("--paper", "with --summary: the paper's Table I beside it", arguments.output.paper);
  command_line.flag("-q,--quiet",
                    "no notes: none for the trees that are executable, nor for the object node a goal matched or "
                    "the label it was found by (warnings and errors are still told)",
                    arguments.output.quiet);
  command_line.jobs(
      "search up to N goals and methods at once, on N threads (default: the cores this process may run on; with "
      "--substitute, 1, since each substitution tried copies the FOON); the output is the same for any N, unless "
      "the time limit (--time-limit) cuts a search short (and but for the seconds that --format json reports)",
      [&](std::size_t threads) { arguments.threads = threads; });
}

}  // namespace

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
  1  some goal has no tree (or no object node matches it), or only one that is not executable
  2  usage error
  3  bad input data: a file is unreadable or malformed
  4  an output could not be written (or two would have one name); the outputs are
     left as they were
 70  internal error: a bug of the tool's own, not of its input (please report it)
)"});
  add_input_options(command_line, arguments);
  add_search_options(command_line, arguments);
  add_output_options(command_line, arguments);
  command_line.help_appendix([] { return "Methods:\n" + method_list(); });
  if (!command_line.parse(argc, argv)) return std::nullopt;
  if (arguments.output.folder == "-") arguments.output.folder.clear();  // standard output, as without -o
  if (arguments.files.foon.empty()) throw foon::UsageError{"--foon FILE is required"};
  if (arguments.files.kitchen.empty()) throw foon::UsageError{"--kitchen FILE is required"};
  if (arguments.files.goals.empty() == arguments.goals.empty())
    throw foon::UsageError{"give either --goals FILE or --goal LABEL"};
  const std::vector<std::string> inputs = {arguments.files.foon, arguments.files.kitchen, arguments.files.goals,
                                           arguments.files.motions, arguments.files.utensils};
  if (std::count(inputs.begin(), inputs.end(), "-") > 1) {
    throw foon::UsageError{"standard input ('-') can be read only once"};
  }
  // Each substitution tried makes a FOON of its own: on N threads, N of them at once.
  if (!arguments.threads) arguments.threads = arguments.search.substitute ? 1 : foon::available_cores();
  arguments.search = checked(std::move(arguments.search), option_spelling);
  check(arguments.output, arguments.search);
  return arguments;
}

}  // namespace foon::retrieve
