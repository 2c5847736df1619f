#include "foon/merge/merge_outputs.h"

#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>

#include "foon/formats/writers.h"
#include "foon/merge/suggestions.h"
#include "foon/merge/vocabulary_schema.h"

namespace foon::merge {

void add_merge_outputs(MergeResult& merged, const Vocabulary& index, const MergeOutputs& asked, OutputSet& outputs) {
  const auto writes = [&](Format format) { return std::count(asked.formats.begin(), asked.formats.end(), format) > 0; };
  // Only lab output, JSON (FGA's shape has an id on every node) and the index files need
  // ids; computing them costs a pass over every label. The OutputSet writes later, so the
  // vocabulary is kept with the writers that use it.
  const bool needs_ids = writes(Format::lab) || writes(Format::json) || !asked.index_folder.empty();
  auto vocabulary = std::make_shared<Vocabulary>(needs_ids ? vocabulary_of(merged, index) : Vocabulary{});
  // JSON names a composite motion with its '*', as FGA's does: an id of its own, in the
  // JSON writers' copy (the index files hold the lab's labels).
  auto json_vocabulary = vocabulary;
  if (writes(Format::json)) {
    json_vocabulary = std::make_shared<Vocabulary>(*vocabulary);
    assign_ids(merged.foon, Format::json, *json_vocabulary);
  }
  WriteOptions write_options;
  write_options.threads = asked.threads;
  write_options.spreadsheet_safe = asked.spreadsheet_safe;
  // A pack holds its index, in the model asked for: the FOON is indexed in it first. The
  // other formats write the units as they are, in any model.
  if (writes(Format::pack)) merged.foon.set_model(asked.pack_index.value_or(own_object_model(merged.foon)));
  const Foon& written = merged.foon;
  for (std::size_t i = 0; i < asked.files.size(); ++i) {
    const Format format = asked.formats[i];
    auto ids = format == Format::json ? json_vocabulary : vocabulary;
    WriteOptions options = write_options;
    options.vocabulary = ids.get();
    outputs.add(asked.files[i], [&written, ids, options, format](const OutputSet::Sink& sink) {
      write_foon(written, format, options, sink);
    });
  }
  if (!asked.index_folder.empty()) {
    make_folders(asked.index_folder);
    for (auto& [path, content] : vocabulary->folder_files(asked.index_folder)) outputs.add(path, std::move(content));
  }
  if (!asked.vocabulary_schema_file.empty()) {
    outputs.add(
        asked.vocabulary_schema_file,
        vocabulary_schema(merged.foon, "a FOON of " + std::to_string(merged.foon.unit_count()) + " functional units"));
  }
  if (!asked.suggestions_file.empty()) {
    outputs.add(asked.suggestions_file,
                suggestion_file(merged.likely_duplicates, merged.stats.files_read, asked.judged_by_meaning));
  }
}

std::string stats_text(const MergeStats& stats, bool as_json) {
  if (as_json) {
    const nlohmann::ordered_json counts = {{"files_read", stats.files_read},
                                           {"subgraphs", stats.subgraphs},
                                           {"units_read", stats.units_read},
                                           {"units_written", stats.units_written},
                                           {"duplicates_removed", stats.duplicates_removed},
                                           {"labels_reconciled", stats.labels_reconciled},
                                           {"warnings", stats.warnings},
                                           {"errors", stats.errors}};
    return counts.dump() + "\n";
  }
  return "files read:             " + std::to_string(stats.files_read) + "\n" +
         "subgraphs merged:       " + std::to_string(stats.subgraphs) + "\n" +
         "units read:             " + std::to_string(stats.units_read) + "\n" +
         "distinct units written: " + std::to_string(stats.units_written) + "\n" +
         "duplicates removed:     " + std::to_string(stats.duplicates_removed) + "\n" +
         "labels reconciled:      " + std::to_string(stats.labels_reconciled) + "\n" +
         "warnings:               " + std::to_string(stats.warnings) + "\n" +
         "errors:                 " + std::to_string(stats.errors) + "\n";
}

}  // namespace foon::merge
