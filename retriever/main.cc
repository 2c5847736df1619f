// foon-retrieve: task trees for goals, from a FOON and what the kitchen holds.
//
// The command line is parsed and checked first (nothing is opened), then the inputs are
// read, then every goal is searched with every method asked for, and the answers written;
// the library does each step (foon/query, foon/present), and its errors are caught once
// (run_tool) and turned into one diagnostic and an exit code.

#include <filesystem>
#include <iostream>
#include <optional>
#include <string_view>

#include "cli/run_tool.h"
#include "foon/present/tree_outputs.h"
#include "foon/query/answer.h"
#include "foon/query/retrieval_inputs.h"
#include "foon/util/atomic_file.h"
#include "foon/util/progress.h"
#include "retriever/options.h"

namespace {

using foon::retrieve::Arguments;
using foon::retrieve::tool;

void say(const foon::Diagnostic& d) {
  std::cerr << foon::format_diagnostic(tool, d) << "\n";
}

void print(const std::vector<foon::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) say(d);
}

/// The inputs, or nothing when one is unreadable or malformed (each problem said).
std::optional<foon::retrieve::RetrievalInputs> read_inputs(const Arguments& arguments) {
  std::error_code error;
  const auto size = arguments.files.foon == "-" ? 0 : std::filesystem::file_size(arguments.files.foon, error);
  foon::Progress progress(tool, "bytes", error ? 0 : static_cast<std::size_t>(size));
  std::vector<foon::Diagnostic> diagnostics;
  auto inputs = foon::retrieve::read_retrieval_inputs(arguments.files, arguments.goals, diagnostics, progress.report());
  print(diagnostics);
  if (foon::count_errors(diagnostics) > 0) return std::nullopt;
  return inputs;
}

int run(const Arguments& arguments) {
  const auto read = read_inputs(arguments);
  if (!read) return foon::exit_code::bad_input;
  const foon::retrieve::RetrievalInputs& inputs = *read;
  const bool rates_given = !inputs.motion_rates.empty() || foon::retrieve::has_own_success_rates(inputs.read.foon);
  if (const auto problem = success_rates_problem(arguments.search, rates_given, foon::retrieve::option_spelling)) {
    std::cerr << tool << ": error: " << *problem << "\n";
    return foon::exit_code::usage;
  }
  const foon::search::Problem problem(inputs.read.foon, inputs.kitchen, inputs.utensils, inputs.motion_rates);
  const auto goals = foon::retrieve::resolve_goals(inputs.read.foon, inputs.goals, &problem);
  print(foon::retrieve::goal_diagnostics(goals, arguments.search.substitute, arguments.output.quiet));

  const foon::retrieve::SearchInputs searched{inputs.kitchen, inputs.utensils, inputs.motion_rates};
  const auto answers = foon::retrieve::answer_all(problem, goals, arguments.search, searched, *arguments.threads);
  if (!arguments.output.folder.empty()) foon::make_folders(arguments.output.folder);
  const auto outputs = foon::retrieve::tree_outputs(problem, answers, goals, arguments.search, arguments.output, say,
                                                    [](std::string_view text) { std::cout << text; });
  outputs.files.write();
  std::cout << foon::retrieve::summary_text(problem, answers, goals, arguments.search, arguments.output);
  return outputs.all_executable ? foon::exit_code::success : foon::exit_code::no_result;
}

}  // namespace

int main(int argc, char** argv) {
  return foon::tool_main<Arguments>(tool, argc, argv, foon::retrieve::parse_arguments, run);
}
