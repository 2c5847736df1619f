#pragma once
/// What a merge writes, as foon-merge writes it: the merged FOON to each output in its
/// format (ids where a format or the index needs them, packs with their index in a model
/// of their own), the vocabulary index files, the editors' vocabulary schema and the
/// suggested reconciliation file, all added to one OutputSet, so that every output is
/// replaced together or none is.

#include <optional>
#include <string>
#include <vector>

#include "foon/formats/formats.h"
#include "foon/formats/vocabulary.h"
#include "foon/merge/merge.h"
#include "foon/util/atomic_file.h"

namespace foon::merge {

struct MergeOutputs {
  std::vector<std::string> files;  ///< the merged FOON's outputs ("-" standard output)
  std::vector<Format> formats;     ///< one a file
  /// The model of a pack's index; none: the merged FOON's own (own_object_model), the one
  /// foon-retrieve searches it in, so that its index is used as it lies.
  std::optional<ObjectModel> pack_index;
  std::string index_folder;            ///< the vocabulary index files, when not empty
  std::string vocabulary_schema_file;  ///< the editors' schema of the labels, when not empty
  std::string suggestions_file;        ///< the draft reconciliation file, when not empty
  bool judged_by_meaning = false;      ///< whether WordNet judged the likely duplicates (said in the suggestions)
  bool spreadsheet_safe = false;       ///< clips: cells a spreadsheet would run as formulas made text
  std::size_t threads = 1;
};

/// Adds every output asked for to `outputs` (commit() writes them). `index` is the index
/// the merge checked ids against: its ids are kept. When a pack is asked for, the merged
/// FOON is indexed in the packs' model first (set_model), before any output is written.
void add_merge_outputs(MergeResult& merged, const Vocabulary& index, const MergeOutputs& asked, OutputSet& outputs);

/// The counts of a merge, as `foon-merge --stats` prints them: a line each, or one JSON object.
std::string stats_text(const MergeStats& stats, bool as_json);

}  // namespace foon::merge
