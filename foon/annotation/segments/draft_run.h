#pragma once
/// One run of foon-annotate --segments (and of Python's foon.segments): the maps read,
/// every segments file read, the drafts made; then, when no file had an error, the
/// drafts written all together or none (write_drafts).

#include <string>
#include <utility>
#include <vector>

#include "foon/annotation/segments/drafts.h"
#include "foon/util/diagnostics.h"

namespace foon::annotate {

struct DraftRequest {
  std::vector<std::string> files;  ///< segments files ("-": standard input)
  std::string verbs, nouns;        ///< the maps' paths
  DraftOptions options;
  SegmentOptions segments;
};

struct DraftRunResult {
  std::vector<Diagnostic> diagnostics;  ///< every problem of the maps and the files
  DraftsMade made;                      ///< empty when there is an error
  bool failed() const { return count_errors(diagnostics) > 0; }
};

DraftRunResult draft_from_segments(const DraftRequest& request);

/// Writes each draft as FOLDER/VIDEO.yaml (the folder made if need be), all of them or
/// none, and never over a file: one that exists is a WriteError that names it.
void write_drafts(const DraftsMade& made, const std::string& folder);

/// The maps shipped with the project: FOLDER/verbs.yaml and FOLDER/nouns.yaml.
std::string shipped_map(const std::string& folder, const char* name);

}  // namespace foon::annotate
