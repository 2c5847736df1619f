#include "merger/options.h"

#include <algorithm>

#include "cli/command_line.h"
#include "cli/run_tool.h"

namespace foon::merge {

namespace {

/// Every format of the library's table (formats.h).
cli::Choice format_choice() {
  std::vector<std::string> names;
  for (const auto& info : formats()) names.emplace_back(info.name);
  return {"format", names, ""};
}
const cli::Choice model_choice{"object model", {"level1", "level2", "level3", "assignment"}, ""};

}  // namespace

std::optional<Arguments> parse_arguments(int argc, char** argv) {
  Arguments arguments;
  cli::CommandLine command_line({tool, "Usage: foon-merge [options] FILE... [-o OUTPUT]\n",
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
                      format_choice(), [&](const std::string& name) { arguments.format = parse_format(name); });
  command_line.option("--pack-index", "MODEL",
                      "the object model of a pack's index (default: the FOON's own, the one foon-retrieve searches it "
                      "in: assignment for the course's text, else level3)",
                      model_choice, [&](const std::string& name) { arguments.pack_index = *parse_object_model(name); });
  command_line.option("-m,--model", "MODEL",
                      "what makes two units the same: level1 (labels), level2 (+ states), level3 (+ ingredients; the "
                      "default) or assignment",
                      model_choice, [&](const std::string& name) { arguments.model = *parse_object_model(name); });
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
                      arguments.index_folder, cli::Completes::folder);
  command_line.option("--write-index", "DIR",
                      "write the merged FOON's vocabulary index files to DIR; a label that had an id keeps it; the "
                      "merged FOON itself is then written only where -o says",
                      arguments.write_index_folder, cli::Completes::folder);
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
  if (arguments.files.empty()) throw UsageError{"no input FILE given"};
  if (!arguments.likely_duplicates && !arguments.suggest_labels_file.empty()) {
    throw UsageError{
        "--suggest-labels writes the labels judged probably one, which --no-likely-duplicates "
        "does not judge"};
  }
  if (std::count(arguments.files.begin(), arguments.files.end(), "-") > 1) {
    throw UsageError{"standard input ('-') can be read only once"};
  }
  // Standard output is the FOON's when no output is asked for: --write-index,
  // --suggest-labels and --write-vocabulary-schema write only what they name.
  if (arguments.outputs.empty() && arguments.suggest_labels_file.empty() && arguments.vocabulary_schema_file.empty() &&
      arguments.write_index_folder.empty()) {
    arguments.outputs.push_back("-");
  }
  if (arguments.outputs.size() > 1 && arguments.format) {
    throw UsageError{"--format goes with one output; with several, each takes the format its name ends in"};
  }
  if (std::count(arguments.outputs.begin(), arguments.outputs.end(), "-") > 1) {
    throw UsageError{"standard output ('-') can be written only once"};
  }
  for (const auto& output : arguments.outputs) {
    arguments.formats.push_back(arguments.format ? *arguments.format : format_for_path(output));
  }
  return arguments;
}

}  // namespace foon::merge
