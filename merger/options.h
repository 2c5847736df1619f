#pragma once
/// foon-merge's command line: its option table (cli/command_line.h) and what it asks for.

#include <optional>
#include <string>
#include <vector>

#include "foon/formats/formats.h"
#include "foon/util/cores.h"

namespace foon::merge {

inline constexpr const char* tool = "foon-merge";

struct Arguments {
  std::vector<std::string> files;
  std::vector<std::string> outputs;
  std::vector<Format> formats;  // one an output
  std::optional<Format> format;
  std::optional<ObjectModel> pack_index;  ///< none: the merged FOON's own (own_object_model)
  ObjectModel model = ObjectModel::level3;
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
  bool drafts = false;            ///< --drafts: the subgraphs of drafts are merged too
  bool spreadsheet_safe = false;  ///< clips: cells a spreadsheet would run as formulas made text
  std::size_t threads = available_cores();
};

/// The command line, checked (nothing is opened); nullopt when it was answered already
/// (--help, --version). Throws UsageError.
std::optional<Arguments> parse_arguments(int argc, char** argv);

}  // namespace foon::merge
