#include "foon/query/retrieval_inputs.h"

#include "foon/formats/kitchen.h"

namespace foon::retrieve {

RetrievalInputs read_retrieval_inputs(const RetrievalFiles& files, std::vector<GoalRequest> asked,
                                      std::vector<Diagnostic>& diagnostics, const ProgressReport& progress) {
  RetrievalInputs inputs;
  inputs.read = read_file_in_own_model(files.foon, progress);
  diagnostics.insert(diagnostics.end(), inputs.read.diagnostics.begin(), inputs.read.diagnostics.end());
  inputs.kitchen = read_object_list(files.kitchen, diagnostics);
  inputs.goals = std::move(asked);
  if (!files.goals.empty()) {
    const auto errors = count_errors(diagnostics);
    for (auto& listed : read_goal_list(files.goals, diagnostics)) {
      // What is said of a goal is said at its entry, as of any other input's problem.
      std::string place = files.goals;
      if (listed.line > 0) place += ":" + std::to_string(listed.line) + ":" + std::to_string(listed.column);
      inputs.goals.push_back({std::move(listed.object), false, std::move(place), listed.any, Asker::goals_file});
    }
    if (inputs.goals.empty() && count_errors(diagnostics) == errors) {  // else it would end saying nothing
      diagnostics.push_back({files.goals, 0, 0, Severity::error, "the file lists no goal"});
    }
  }
  if (!files.motions.empty()) inputs.motion_rates = read_motion_rates(files.motions, diagnostics);
  if (!files.utensils.empty()) inputs.utensils = read_utensils(files.utensils, diagnostics);
  return inputs;
}

}  // namespace foon::retrieve
