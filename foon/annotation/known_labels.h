#pragma once
/// The labels an annotation is checked against: by default the rest of its corpus (the
/// other annotations of its folder and the folder's labels file), or a vocabulary named by
/// `--vocabulary` (another folder, a FOON in any dialect, a pack, the lab's index files).
/// Every object, state and motion label is kept with its uses and the files that use it, so
/// that a file is checked against the others and not against itself.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "foon/core/model.h"
#include "foon/formats/vocabulary.h"
#include "foon/util/diagnostics.h"

namespace foon::annotate {

struct Annotation;

class KnownLabels {
 public:
  /// where: how a warning says where the labels were used ("elsewhere in the corpus", "in
  /// lab.txt"); counted: false for an index, which knows labels but not their uses.
  KnownLabels() = default;
  explicit KnownLabels(std::string where, bool counted = true) : where_(std::move(where)), counted_(counted) {}

  /// Counts uses of a label (compared as the merge normalises it) by a file (any name: it
  /// is compared as file_key() makes it).
  void add(VocabularyKind kind, const std::string& label, const std::string& file, std::size_t uses = 1);
  /// Every label of a unit's objects (their related objects and ingredients too) and its motion.
  void add_unit(const std::vector<ObjectNode>& inputs, const std::string& motion,
                const std::vector<ObjectNode>& outputs, const std::string& file);
  void add_annotation(const Annotation& annotation, const std::string& file);

  /// Uses of the label by files other than `file_key` (file_key() of the file checked).
  std::size_t uses_besides(VocabularyKind kind, const std::string& label, const std::string& file_key) const;

  /// The labels of a kind used besides `file_key` that `label` could be a slip of the keys
  /// for (one edit, a swap of neighbours counting as one; two from a dozen letters on),
  /// nearest first, then most used: at most `limit`, as (label, uses).
  std::vector<std::pair<std::string, std::size_t>> nearest(VocabularyKind kind, const std::string& label,
                                                           const std::string& file_key, std::size_t limit) const;

  bool empty() const;
  /// Whether any label was used by a file other than `file_key`: else there is nothing to
  /// check that file against (a folder holding it alone).
  bool used_besides(const std::string& file_key) const;
  const std::string& where() const { return where_; }
  bool counted() const { return counted_; }
  /// A file's key: its canonical path when it exists, else the name as given ("<stdin>").
  static std::string file_key(const std::string& file);

 private:
  struct Uses {
    std::string label;  ///< as first written
    std::size_t total = 0;
    std::map<std::string, std::size_t> by_file;
  };
  std::unordered_map<std::string, Uses> labels_[3];         ///< by normalised label, per kind
  std::map<std::string, std::size_t> uses_by_file_;         ///< every use, by file key
  std::unordered_map<std::string, std::string> file_keys_;  ///< file_key() of each file added
  /// The files of each video id, and each annotation's video id, by file key: a copy of an
  /// annotation (another file of its video) does not vouch for its labels either.
  std::map<std::string, std::vector<std::string>> files_of_video_;
  std::map<std::string, std::string> video_of_file_;
  /// The file keys whose uses do not count for `file_key`: its own, and its video's other files.
  std::vector<std::string> same_video(const std::string& file_key) const;
  std::size_t uses_besides(VocabularyKind kind, const std::string& label, const std::vector<std::string>& files) const;
  std::string where_;
  bool counted_ = true;
};

/// The default: every annotation of the folder (*.yaml but labels.yaml) and its labels.yaml
/// (both sides of every rule). An annotation with errors is left out (checked itself, it
/// says them), and so is a draft (draft: true), whose labels no annotator has checked yet.
KnownLabels corpus_labels(const std::string& folder, std::vector<Diagnostic>& diagnostics);

/// --vocabulary PATH: a folder of annotations (as corpus_labels), a folder of the lab's
/// index files, an annotation (.yaml), or a FOON file in any dialect or a pack. A path that does not exist, or
/// holds no label, is an error.
KnownLabels vocabulary_labels(const std::string& path, std::vector<Diagnostic>& diagnostics);

/// The labels foon-annotate (and foon.annotate) check FILE against: `vocabulary`'s when one
/// is named (vocabulary_labels), else the rest of FILE's folder (corpus_labels); none for
/// standard input ("-"), which has no folder.
KnownLabels labels_to_check(const std::string& file, const std::string& vocabulary,
                            std::vector<Diagnostic>& diagnostics);
/// The folder whose other annotations are FILE's corpus ("." for a bare name), or "" for "-".
std::string corpus_folder_of(const std::string& file);

/// The labels of the lab's index files (--index), known without their uses.
KnownLabels index_labels(const Vocabulary& vocabulary);

/// The labels each file of a run is checked against, as foon-annotate chooses them:
/// --vocabulary's when one is named, else the index's (--index), else the rest of the
/// file's folder, read once a folder.
class LabelSources {
 public:
  /// An empty `vocabulary` and a null `index`: each file's folder. A vocabulary that names
  /// nothing to check against is said in `diagnostics`, and failed() is then true.
  LabelSources(const std::string& vocabulary, const Vocabulary* index, std::vector<Diagnostic>& diagnostics);
  /// Each file's folder.
  LabelSources() = default;
  /// No labels to check against: for a run that says only errors (-q), which a label the
  /// corpus does not know never is, so that it does not read the whole folder for nothing.
  static LabelSources none() {
    LabelSources sources;
    sources.given_ = KnownLabels{};
    return sources;
  }

  /// --vocabulary named nothing to check against: a usage error.
  bool failed() const { return failed_; }

  /// The labels to check `file` against; a folder's problems, the first time it is read,
  /// are added to `diagnostics`.
  const KnownLabels& of(const std::string& file, std::vector<Diagnostic>& diagnostics);

 private:
  std::optional<KnownLabels> given_;
  std::map<std::string, KnownLabels> by_folder_;
  KnownLabels none_;
  bool failed_ = false;
};

}  // namespace foon::annotate
