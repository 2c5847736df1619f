// A program of one's own that links the installed FOON library: it reads a FOON, a kitchen
// and goals, and prints for each goal the shortest task tree that makes it, in an order a
// robot can execute, in the course's task-tree layout.
//
//   retrieve_tree FOON KITCHEN.json GOALS.json
//   retrieve_tree tea/foon.txt tea/kitchen.json tea/goals.json

#include <foon/formats/formats.h>
#include <foon/formats/kitchen.h>
#include <foon/query/report.h>
#include <foon/search/search.h>
#include <foon/search/task_tree.h>
#include <foon/util/diagnostics.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: retrieve_tree FOON KITCHEN.json GOALS.json\n";
    return 2;
  }
  std::vector<foon::Diagnostic> diagnostics;
  foon::ReadResult read = foon::read_file(argv[1], foon::ObjectModel::assignment);
  diagnostics.insert(diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
  const auto kitchen = foon::read_object_list(argv[2], diagnostics);
  const auto goals = foon::read_object_list(argv[3], diagnostics);
  for (const auto& d : diagnostics) std::cerr << foon::format_diagnostic("retrieve_tree", d) << "\n";
  if (foon::count_errors(diagnostics) > 0) return 3;

  const foon::search::Problem problem(read.foon, kitchen, {}, {});
  int status = 0;
  for (const auto& goal_object : goals) {
    std::cout << "# goal: " << goal_object.label << "\n";
    const std::optional<std::size_t> goal = read.foon.find_object(goal_object);
    if (!goal) {
      std::cout << "# not in the FOON\n";
      status = 1;
      continue;
    }
    const auto tree = foon::search::find_task_tree(problem, *goal, foon::search::Method::optimal);
    const auto check = foon::search::check_tree(problem, *goal, tree.units);
    if (tree.outcome != foon::search::SearchResult::Outcome::found || !check.executable) {
      std::cout << "# no executable task tree from this kitchen\n";
      status = 1;
      continue;
    }
    std::cout << "# " << tree.units.size() << " steps, in the order a robot can do them\n"
              << foon::retrieve::write_task_tree(problem, check.execution_order);
  }
  return status;
}
