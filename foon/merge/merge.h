#pragma once
/// Merging FOON subgraphs into one universal FOON: the union of their functional units,
/// duplicates removed by unit identity, labels normalised and reconciled, everything
/// reported. Hash-based, so linear in the size of the inputs.

#include <map>
#include <string>
#include <vector>

#include "foon/formats/formats.h"
#include "foon/formats/vocabulary.h"
#include "foon/merge/labels.h"
#include "foon/merge/likely_duplicates.h"
#include "foon/util/diagnostics.h"

namespace foon::merge {

struct MergeOptions {
  ObjectModel model = ObjectModel::level3;  ///< unit identity
  bool normalise = true;                    ///< trim, collapse blanks, lower-case
  LabelRules rules;                         ///< the reconciliation file's maps
  Vocabulary index;                         ///< ids to check against (may be empty)
  std::string index_folder;                 ///< where index came from, for messages
  /// Judge the census and warn of labels that are probably one (a batch whose merge is
  /// merged again may leave it to that merge, which judges every batch's labels at once).
  bool find_likely_duplicates = true;
  /// Count the census of labels, kept in the merged FOON (a pack holds it) so that a merge
  /// of it judges what every input of the run used. Judging counts them whatever this says.
  bool count_labels = true;
  /// Judge likely duplicates by meaning (WordNet) when its database is there, else by spelling.
  bool by_meaning = true;
  /// Merge the subgraphs of drafts (foon-annotate --drafts marks them, draft_marker.h); else
  /// each is an error, and its units are left out.
  bool drafts = false;
  /// Told after each file: the files merged so far, and the units read from them.
  ProgressReport progress;
  /// merge_files' threads, the merge's own among them (the others read the files ahead
  /// of it); 1 reads and merges on the caller's thread. The result is the same for any.
  std::size_t threads = 2;
};

/// The counts of a merge. Those marked "run" are of the whole run: an input that a merge
/// made (a pack with its MergeTally, as the Makefile's batches are) counts with everything
/// its merge read, so that the merge of the batches reports what a flat merge would.
struct MergeStats {
  std::size_t files_read = 0;  ///< this merge's inputs
  std::size_t subgraphs = 0;   ///< run: the inputs that were not themselves merges
  std::size_t units_read = 0;  ///< run
  std::size_t units_written = 0;
  std::size_t duplicates_removed = 0;  ///< run
  std::size_t labels_reconciled = 0;   ///< run: label uses changed by normalising or the rules
  std::size_t warnings = 0;
  std::size_t errors = 0;
};

struct MergeResult {
  Foon foon;
  std::vector<Diagnostic> diagnostics;  ///< in the order found: input problems, changes, checks
  MergeStats stats;
  /// The ids the inputs carried, checked: a written index keeps them.
  std::map<LabelKind, std::vector<std::pair<long, std::string>>> ids_seen;
  /// The labels judged probably one, as warned: what --suggest-labels writes.
  std::vector<LabelCensus::Pair> likely_duplicates;
};

/// Merges the files in order ("-" is standard input). Files that cannot be read are
/// reported and their units left out; the caller decides (by the errors) whether to write.
MergeResult merge_files(const std::vector<std::string>& files, const MergeOptions& options);

/// Merges networks already read; names[i] is where foons[i] came from.
MergeResult merge_foons(const std::vector<const Foon*>& foons, const std::vector<std::string>& names,
                        const MergeOptions& options);

/// The vocabulary of a merged FOON: the index's entries, then the ids the inputs carried,
/// then new ids for labels that had none, in order of first appearance.
Vocabulary vocabulary_of(const MergeResult& merged, const Vocabulary& index);

}  // namespace foon::merge
