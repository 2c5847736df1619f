#pragma once
/// What a retrieval reads, as foon-retrieve reads it: the FOON (in its own object model,
/// own_object_model in formats.h, which retrieval compares objects in), the kitchen, the goals of a goals file beside
/// those asked for by label, the motions' success rates and the utensils. Every problem is a diagnostic.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "foon/formats/formats.h"
#include "foon/query/goals.h"

namespace foon::retrieve {

struct RetrievalFiles {
  std::string foon, kitchen;
  std::string goals;     ///< a goals file, or empty
  std::string motions;   ///< success rates, or empty
  std::string utensils;  ///< utensil labels, or empty
};

struct RetrievalInputs {
  ReadResult read;  ///< read.foon is the FOON searched
  std::vector<AssignmentObject> kitchen;
  std::vector<GoalRequest> goals;  ///< those asked for, then the goals file's
  std::map<std::string, double> motion_rates;
  std::set<std::string> utensils;
};

/// Reads every file (progress: the FOON's bytes read). The goals file's entries are told
/// of at their place (FILE:LINE:COL); a goals file that lists none is an error.
RetrievalInputs read_retrieval_inputs(const RetrievalFiles& files, std::vector<GoalRequest> asked,
                                      std::vector<Diagnostic>& diagnostics, const ProgressReport& progress = {});

}  // namespace foon::retrieve
