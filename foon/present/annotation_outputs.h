#pragma once
/// What foon-annotate makes of annotations: each file read and checked against the labels
/// it is known by, then converted to its subgraph (with its picture, --render) or drawn as
/// its review page (with an index page for a folder of them), one bad file not stopping
/// the others. Every output is added to one OutputSet, so that they are replaced together
/// or not at all.

#include <functional>
#include <string>
#include <vector>

#include "foon/annotation/known_labels.h"
#include "foon/formats/formats.h"
#include "foon/formats/vocabulary.h"
#include "foon/util/atomic_file.h"
#include "foon/util/diagnostics.h"

namespace foon::annotate {

struct AnnotateRequest {
  std::vector<std::string> files;  ///< annotations ("-": standard input)
  std::string output = "-";        ///< the one output, without a folder ("-": standard output)
  std::string folder;              ///< -d: each video's output named by its id there
  Format format = Format::idless;  ///< the subgraphs' format
  bool html = false;               ///< review pages instead of subgraphs
  bool check_only = false;         ///< only the diagnostics (and a draft's summary)
  bool drafts = false;             ///< drafts are converted as they are
  bool quiet = false;              ///< errors only
  std::string render;              ///< png or svg: each subgraph's picture beside it
};

struct AnnotateRun {
  OutputSet outputs;         ///< commit() writes them, each folder made first (make_folders)
  bool any_invalid = false;  ///< some file was unreadable, had errors, or was refused
  bool clashed = false;      ///< two files of one video id in a folder: write nothing
};

/// Reads and converts every file of the request, saying each diagnostic (errors only when
/// quiet) as its file is read. labels: what each file's labels are checked against.
/// vocabulary: the ids of the labels, new ones added for the lab's format.
AnnotateRun annotate_files(const AnnotateRequest& request, LabelSources& labels, Vocabulary& vocabulary,
                           const DiagnosticSink& say);

/// A note for each id `now` gives that `known` lacks ("new object id 12 for 'ladle'"), so
/// that the index can be updated.
std::vector<Diagnostic> new_id_notes(const Vocabulary& known, const Vocabulary& now);

}  // namespace foon::annotate
