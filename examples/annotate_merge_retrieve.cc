// A program of one's own that does, through the installed library, what the three tools
// do in turn: it reads a video's YAML annotation into its subgraph (as foon-annotate),
// merges it with a FOON (as foon-merge), finds the goal by its label (as foon-retrieve
// --goal), retrieves the fewest steps that make it from the kitchen, and prints the plan.
//
//   annotate_merge_retrieve ANNOTATION.yaml FOON KITCHEN.json GOAL-LABEL
//   annotate_merge_retrieve tea/sweet-tea.yaml tea/foon.txt tea/kitchen-with-honey.json tea
//
// It prints what foon-annotate, foon-merge and then
// `foon-retrieve --foon MERGED --kitchen KITCHEN.json --goal GOAL-LABEL --format plan` print.

#include <foon/annotation/annotation.h>
#include <foon/formats/formats.h>
#include <foon/formats/kitchen.h>
#include <foon/merge/merge.h>
#include <foon/query/answer.h>
#include <foon/query/goals.h>
#include <foon/query/report.h>
#include <foon/util/diagnostics.h>
#include <foon/util/file_bytes.h>

#include <iostream>

namespace {

constexpr const char* program = "annotate_merge_retrieve";

bool said_errors(const std::vector<foon::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << foon::format_diagnostic(program, d) << "\n";
  return foon::count_errors(diagnostics) > 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: " << program << " ANNOTATION.yaml FOON KITCHEN.json GOAL-LABEL\n";
    return 2;
  }
  // The annotation, checked against nothing but itself (no corpus), as its subgraph.
  std::string error;
  const auto text = foon::FileBytes::open(argv[1], error, foon::FileBytes::most_small);
  if (!text) {
    std::cerr << program << ": error: " << argv[1] << ": " << error << "\n";
    return 3;
  }
  const auto annotated = foon::annotate::read_annotation(text->view(), argv[1]);
  if (said_errors(annotated.diagnostics) || !annotated.annotation) return 3;
  const foon::Foon subgraph = foon::annotate::to_subgraph(*annotated.annotation);

  // The FOON, and the merge of both.
  const foon::ReadResult read = foon::read_file(argv[2]);
  if (said_errors(read.diagnostics)) return 3;
  const foon::merge::MergeResult merged =
      foon::merge::merge_foons({&read.foon, &subgraph}, {argv[2], argv[1]}, foon::merge::MergeOptions{});
  if (said_errors(merged.diagnostics)) return 3;

  // The goal by its label, from the kitchen, by the optimal search.
  std::vector<foon::Diagnostic> diagnostics;
  const auto kitchen = foon::read_object_list(argv[3], diagnostics);
  if (said_errors(diagnostics)) return 3;
  const foon::search::Problem problem(merged.foon, kitchen, {}, {});
  foon::retrieve::GoalRequest request;
  request.object.label = argv[4];
  request.label_only = true;
  request.place = "GOAL-LABEL";
  const foon::retrieve::ResolvedGoal goal = foon::retrieve::resolve_goals(merged.foon, {request}, &problem).front();
  if (!goal.note.empty()) std::cerr << program << ": note: " << goal.note << "\n";
  if (!goal.object) {
    std::cerr << program << ": error: " << goal.problem << "\n";
    return 3;
  }
  const std::set<std::string> no_utensils;
  const std::map<std::string, double> no_rates;
  const foon::retrieve::SearchInputs inputs{kitchen, no_utensils, no_rates};
  const foon::retrieve::Answer answer =
      foon::retrieve::answer_goal(problem, goal, {foon::search::Method::optimal, {}, std::nullopt, false, inputs});
  std::cout << foon::retrieve::plan_text(problem, answer);
  return answer.executable() ? 0 : 1;
}
