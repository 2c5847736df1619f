// foon-merge: merges FOON subgraphs into one universal FOON.
//
// The command line is parsed and checked first (nothing is opened), then the merge runs;
// library errors are caught once here and turned into one diagnostic and an exit code.

#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/command_line.h"
#include "cli/run_tool.h"
#include "foon/formats/writers.h"
#include "foon/meaning/wordnet.h"
#include "foon/merge/merge.h"
#include "foon/merge/suggestions.h"
#include "foon/merge/vocabulary_schema.h"
#include "foon/util/atomic_file.h"
#include "foon/util/cores.h"
#include "foon/util/diagnostics.h"

namespace {

constexpr const char* tool = "foon-merge";

struct Arguments {
  std::vector<std::string> files;
  std::vector<std::string> outputs;
  std::vector<foon::Format> formats;  // one an output
  std::optional<foon::Format> format;
  foon::ObjectModel pack_index = foon::ObjectModel::assignment;
  foon::ObjectModel model = foon::ObjectModel::level3;
  std::string labels_file;
  std::string suggest_labels_file;
  std::string index_folder;
  std::string write_index_folder;
  std::string vocabulary_schema_file;
  bool normalise = true;
  bool likely_duplicates = true;
  bool stats = false;
  bool stats_json = false;
  bool strict = false;
  bool quiet = false;
  bool drafts = false;
  bool spreadsheet_safe = false;  ///< clips: cells a spreadsheet would run as formulas made text
  std::size_t threads = foon::available_cores();
};

/// Every format of the library's table (formats.h).
foon::cli::Choice format_choice() {
  std::vector<std::string> names;
  for (const auto& info : foon::formats()) names.emplace_back(info.name);
  return {"format", names, ""};
}
const foon::cli::Choice model_choice{"object model", {"level1", "level2", "level3", "assignment"}, ""};

/// Returns nullopt when the run is over already (--help, --version).
std::optional<Arguments> parse_arguments(int argc, char** argv) {
  Arguments arguments;
  foon::cli::CommandLine command_line(
      {tool, "Usage: foon-merge [options] FILE... [-o OUTPUT]\n",
       R"(Merges FOON subgraphs into one universal FOON: the union of their functional units,
duplicates removed, labels normalised and reconciled, every change reported.
Each FILE may be in any dialect (lab with ids, id-less, the assignment's, either JSON
shape) or a pack file; "-" reads standard input. Units keep the order of their first
appearance.
)",
       R"(  0  merged and written (warnings allowed)
  2  usage error
  3  bad input: a file is unreadable or malformed (with --strict, any warning);
     nothing is written
  4  an output could not be written; every output is left as it was
 70  internal error: a bug of the tool's own, not of its input (please report it)
)"});
  command_line.operands("FILE", arguments.files);
  command_line.option("-o,--output", "FILE",
                      "write the merged FOON to FILE instead of stdout ('-'); given more than once, the one merge is "
                      "written to each FILE, in the format its name ends in. Every output (-o, --write-index, "
                      "--write-vocabulary-schema, --suggest-labels) is replaced only once all are written, or none "
                      "is; one that is a FIFO or a device is written into, a symbolic link's file replaced",
                      [&](const std::string& file) { arguments.outputs.push_back(file); });
  command_line.option("-f,--format", "FORMAT",
                      "idless (default), lab, assignment, json, json-lab, dot, pack or clips; without it, an OUTPUT "
                      "ending in .json gets json, .dot gets dot, .foonpack gets pack (binary: read in place by every "
                      "tool, with every unit's demonstrations and an index for foon-retrieve), .csv gets clips (CSV: "
                      "a row for each unit and each video it was seen in, with the start and end seconds)",
                      format_choice(), [&](const std::string& name) { arguments.format = foon::parse_format(name); });
  command_line.option("--pack-index", "MODEL",
                      "the object model of a pack's index (default: assignment, the model foon-retrieve searches in)",
                      model_choice,
                      [&](const std::string& name) { arguments.pack_index = *foon::parse_object_model(name); });
  command_line.option("-m,--model", "MODEL",
                      "what makes two units the same: level1 (labels), level2 (+ states), level3 (+ ingredients; the "
                      "default) or assignment",
                      model_choice,
                      [&](const std::string& name) { arguments.model = *foon::parse_object_model(name); });
  command_line.option("--labels", "FILE",
                      "reconciliation file (YAML) with the maps objects, states and motions of variant label to "
                      "canonical label, e.g. \"tongs: tong\"",
                      arguments.labels_file);
  command_line.option("--suggest-labels", "FILE",
                      "write a draft reconciliation file (the --labels format) of the labels judged probably one, by "
                      "meaning (WordNet) and spelling, each group commented with its evidence; without -o, the "
                      "merged FOON itself is then not written (nor with --write-vocabulary-schema)",
                      arguments.suggest_labels_file);
  command_line.option("--index", "DIR",
                      "vocabulary index (FOON-object_index.txt, FOON-state_index.txt, FOON-motion_index.txt) to check "
                      "ids against; lab output takes its ids from it",
                      arguments.index_folder, foon::cli::Completes::folder);
  command_line.option("--write-index", "DIR",
                      "write the merged FOON's vocabulary index files to DIR; a label that had an id keeps it; the "
                      "merged FOON itself is then written only where -o says",
                      arguments.write_index_folder, foon::cli::Completes::folder);
  command_line.option("--write-vocabulary-schema", "FILE",
                      "write the merged FOON's labels as a JSON Schema for editors to complete labels in annotations "
                      "(schemas/vocabulary.schema.json)",
                      arguments.vocabulary_schema_file);
  command_line.flag("--no-normalise,--no-normalize", "keep labels exactly as written (no trimming, no lower-casing)",
                    [&](const std::string&) { arguments.normalise = false; });
  command_line.flag(
      "--stats", "print counts to stderr, as text (the default) or as one JSON object",
      [&](const std::string& form) {
        arguments.stats = true;
        arguments.stats_json = form == "json";
      },
      {"statistics form", {"text", "json"}, ""}, "text");
  command_line.flag("--no-likely-duplicates",
                    "do not judge which labels are probably one: for a batch whose output, a pack, is merged "
                    "again, as the Makefile's are (a pack keeps the counts, and the merge of the batches judges "
                    "every batch's labels at once, as one flat merge would; text and JSON do not keep them)",
                    [&](const std::string&) { arguments.likely_duplicates = false; });
  command_line.flag("--spreadsheet-safe",
                    "clips: write a cell that starts with =, +, -, @, a tab or a carriage return (which a spreadsheet "
                    "would run as a formula) with a ' first; without it, every cell holds the bytes of its labels",
                    arguments.spreadsheet_safe);
  command_line.flag("--strict", "treat every warning as an error", arguments.strict);
  command_line.flag("-q,--quiet", "do not print the notes on changed labels", arguments.quiet);
  command_line.flag("--drafts",
                    "merge subgraphs made from draft annotations too (foon-annotate --drafts; their header says "
                    "'# Draft:'); without it each is an error and nothing is written",
                    arguments.drafts);
  command_line.jobs(
      "threads to use: one merges, the others read the files ahead of it, and all write the text "
      "(default: the cores this process may run on; 1: read and merge in turn); every output is the "
      "same for any N",
      [&](std::size_t threads) { arguments.threads = threads; });
  if (!command_line.parse(argc, argv)) return std::nullopt;
  if (arguments.files.empty()) throw foon::UsageError{"no input FILE given"};
  if (!arguments.likely_duplicates && !arguments.suggest_labels_file.empty()) {
    throw foon::UsageError{
        "--suggest-labels writes the labels judged probably one, which --no-likely-duplicates "
        "does not judge"};
  }
  if (std::count(arguments.files.begin(), arguments.files.end(), "-") > 1) {
    throw foon::UsageError{"standard input ('-') can be read only once"};
  }
  // Standard output is the FOON's when no output is asked for: --write-index,
  // --suggest-labels and --write-vocabulary-schema write only what they name.
  if (arguments.outputs.empty() && arguments.suggest_labels_file.empty() && arguments.vocabulary_schema_file.empty() &&
      arguments.write_index_folder.empty()) {
    arguments.outputs.push_back("-");
  }
  if (arguments.outputs.size() > 1 && arguments.format) {
    throw foon::UsageError{"--format goes with one output; with several, each takes the format its name ends in"};
  }
  if (std::count(arguments.outputs.begin(), arguments.outputs.end(), "-") > 1) {
    throw foon::UsageError{"standard output ('-') can be written only once"};
  }
  for (const auto& output : arguments.outputs) {
    arguments.formats.push_back(arguments.format ? *arguments.format : foon::format_for_path(output));
  }
  return arguments;
}

void print_stats(const foon::merge::MergeStats& stats, bool as_json) {
  if (as_json) {
    nlohmann::ordered_json counts = {{"files_read", stats.files_read},
                                     {"subgraphs", stats.subgraphs},
                                     {"units_read", stats.units_read},
                                     {"units_written", stats.units_written},
                                     {"duplicates_removed", stats.duplicates_removed},
                                     {"labels_reconciled", stats.labels_reconciled},
                                     {"warnings", stats.warnings},
                                     {"errors", stats.errors}};
    std::cerr << counts.dump() << "\n";
    return;
  }
  std::cerr << "files read:             " << stats.files_read << "\n"
            << "subgraphs merged:       " << stats.subgraphs << "\n"
            << "units read:             " << stats.units_read << "\n"
            << "distinct units written: " << stats.units_written << "\n"
            << "duplicates removed:     " << stats.duplicates_removed << "\n"
            << "labels reconciled:      " << stats.labels_reconciled << "\n"
            << "warnings:               " << stats.warnings << "\n"
            << "errors:                 " << stats.errors << "\n";
}

int run(const Arguments& arguments) {
  foon::merge::MergeOptions options;
  options.model = arguments.model;
  options.normalise = arguments.normalise;
  options.drafts = arguments.drafts;
  options.threads = arguments.threads;
  options.find_likely_duplicates = arguments.likely_duplicates;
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

  const auto writes = [&](foon::Format format) {
    return std::count(arguments.formats.begin(), arguments.formats.end(), format) > 0;
  };
  if (!arguments.likely_duplicates && !writes(foon::Format::pack) && !arguments.quiet) {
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
  if (arguments.stats) print_stats(merged.stats, arguments.stats_json);
  if (merged.stats.errors > 0) {
    std::cerr << tool << ": error: nothing written: " << merged.stats.errors << " error(s)\n";
    return foon::exit_code::bad_input;
  }

  // Only lab output, JSON (FGA's shape has an id on every node) and --write-index need ids;
  // computing them costs a pass over every label.
  const bool needs_ids =
      writes(foon::Format::lab) || writes(foon::Format::json) || !arguments.write_index_folder.empty();
  foon::Vocabulary vocabulary = needs_ids ? foon::merge::vocabulary_of(merged, options.index) : foon::Vocabulary{};
  foon::WriteOptions write_options;
  write_options.vocabulary = &vocabulary;
  write_options.threads = arguments.threads;
  write_options.spreadsheet_safe = arguments.spreadsheet_safe;
  // Every output is replaced together, or none is (an unwritable one among them leaves the
  // others as they were); packs last, as their index may be in another model.
  foon::OutputSet outputs;
  for (const bool packs : {false, true}) {
    for (std::size_t i = 0; i < arguments.outputs.size(); ++i) {
      const foon::Format format = arguments.formats[i];
      if ((format == foon::Format::pack) != packs) continue;
      outputs.add(arguments.outputs[i], [&, format, packs](const foon::OutputSet::Sink& sink) {
        if (packs) merged.foon.set_model(arguments.pack_index);
        foon::write_foon(merged.foon, format, write_options, sink);
      });
    }
  }
  if (!arguments.write_index_folder.empty()) {
    foon::make_folders(arguments.write_index_folder);
    for (auto& [path, content] : vocabulary.folder_files(arguments.write_index_folder)) {
      outputs.add(path, std::move(content));
    }
  }
  if (!arguments.vocabulary_schema_file.empty()) {
    outputs.add(arguments.vocabulary_schema_file,
                foon::merge::vocabulary_schema(
                    merged.foon, "a FOON of " + std::to_string(merged.foon.unit_count()) + " functional units"));
  }
  if (!arguments.suggest_labels_file.empty()) {
    outputs.add(arguments.suggest_labels_file,
                foon::merge::suggestion_file(merged.likely_duplicates, merged.stats.files_read, wordnet_available));
  }
  outputs.commit();
  return foon::exit_code::success;
}

}  // namespace

int main(int argc, char** argv) {
  return foon::tool_main<Arguments>(tool, argc, argv, parse_arguments, run);
}
