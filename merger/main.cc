// foon-merge: merges FOON subgraphs into one universal FOON.
//
// The command line is parsed and checked first (merger/options.h; nothing is opened), then
// the library merges (foon/merge/merge.h) and writes every output (merge_outputs.h); library
// errors are caught once (cli/run_tool.h) and turned into one diagnostic and an exit code.

#include <iostream>

#include "cli/run_tool.h"
#include "foon/meaning/wordnet.h"
#include "foon/merge/merge.h"
#include "foon/merge/merge_outputs.h"
#include "foon/util/diagnostics.h"
#include "foon/util/progress.h"
#include "merger/options.h"

namespace {

using foon::merge::Arguments;
using foon::merge::tool;

int run(const Arguments& arguments) {
  foon::merge::MergeOptions options;
  options.model = arguments.model;
  options.normalise = arguments.normalise;
  options.threads = arguments.threads;
  options.find_likely_duplicates = arguments.likely_duplicates;
  options.drafts = arguments.drafts;
  std::vector<foon::Diagnostic> setup;
  if (!arguments.labels_file.empty()) options.rules = foon::merge::read_label_rules(arguments.labels_file, setup);
  if (!arguments.index_folder.empty()) {
    options.index = foon::Vocabulary::read_folder(arguments.index_folder, setup);
    options.index_folder = arguments.index_folder;
  }
  if (foon::count_errors(setup) > 0) {
    for (const auto& d : setup) std::cerr << foon::format_diagnostic(tool, d) << "\n";
    return foon::exit_code::bad_input;
  }
  const bool writes_pack = std::count(arguments.formats.begin(), arguments.formats.end(), foon::Format::pack) > 0;
  if (!arguments.likely_duplicates && !writes_pack && !arguments.quiet) {
    std::cerr << tool
              << ": note: --no-likely-duplicates: no output is a pack, and only a pack keeps the label counts "
                 "for a merge of it to judge (that merge would count each of its units once)\n";
  }
  // WordNet judges the likely duplicates (and is loaded only then: 6 MB of index).
  const bool wordnet_available = arguments.likely_duplicates && foon::WordNet::instance().available();
  if (arguments.likely_duplicates && !wordnet_available) {
    std::cerr << tool << ": note: " << foon::WordNet::instance().missing_note() << "\n";
  }

  foon::merge::MergeResult merged = [&] {
    foon::Progress progress(tool, "files", arguments.files.size());
    options.progress = progress.report();
    return foon::merge::merge_files(arguments.files, options);
  }();
  merged.diagnostics.insert(merged.diagnostics.begin(), setup.begin(), setup.end());
  for (auto& d : merged.diagnostics) {
    if (arguments.strict && d.severity == foon::Severity::warning) d.severity = foon::Severity::error;
    if (arguments.quiet && d.severity == foon::Severity::note) continue;
    std::cerr << foon::format_diagnostic(tool, d) << "\n";
  }
  merged.stats.warnings = foon::count_warnings(merged.diagnostics);
  merged.stats.errors = foon::count_errors(merged.diagnostics);
  if (arguments.stats) std::cerr << foon::merge::stats_text(merged.stats, arguments.stats_json);
  if (merged.stats.errors > 0) {
    std::cerr << tool << ": error: nothing written: " << merged.stats.errors << " error(s)\n";
    return foon::exit_code::bad_input;
  }

  foon::merge::MergeOutputs asked;
  asked.files = arguments.outputs;
  asked.formats = arguments.formats;
  asked.pack_index = arguments.pack_index;
  asked.index_folder = arguments.write_index_folder;
  asked.vocabulary_schema_file = arguments.vocabulary_schema_file;
  asked.suggestions_file = arguments.suggest_labels_file;
  asked.judged_by_meaning = wordnet_available;
  asked.spreadsheet_safe = arguments.spreadsheet_safe;
  asked.threads = arguments.threads;
  // Every output is replaced together, or none is: an unwritable one among them leaves the
  // others as they were.
  foon::OutputSet outputs;
  foon::merge::add_merge_outputs(merged, options.index, asked, outputs);
  outputs.commit();
  return foon::exit_code::success;
}

}  // namespace

int main(int argc, char** argv) {
  return foon::tool_main<Arguments>(tool, argc, argv, foon::merge::parse_arguments, run);
}
