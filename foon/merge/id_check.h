#pragma once
/// Ids are advisory, labels are the truth: this checks that the ids written in the inputs
/// agree with each other (one id, one label; one label, one id) and with a vocabulary
/// index when one is given, and reports each disagreement with both places.

#include <map>
#include <string>
#include <vector>

#include "foon/formats/vocabulary.h"
#include "foon/merge/labels.h"
#include "foon/util/diagnostics.h"

namespace foon::merge {

class IdChecker {
 public:
  /// index: the vocabulary the ids should agree with (may be empty); index_folder names it.
  IdChecker(const Vocabulary& index, std::string index_folder)
      : index_(index), index_folder_(std::move(index_folder)) {}

  void check(LabelKind kind, long id, const std::string& label, const std::string& file, std::size_t line);

  /// Every conflict found, once each.
  const std::vector<Diagnostic>& conflicts() const { return conflicts_; }
  /// The ids seen, first label first: what a written index keeps.
  const std::vector<std::pair<long, std::string>>& seen(LabelKind kind) const { return seen_[static_cast<int>(kind)]; }

 private:
  struct Place {
    std::string label_or_id;
    std::string file;
    std::size_t line = 0;
  };

  const Vocabulary& index_;
  std::string index_folder_;
  std::map<long, Place> label_of_id_[3];
  std::map<std::string, std::pair<long, Place>> id_of_label_[3];
  std::map<std::string, bool> reported_;
  std::vector<std::pair<long, std::string>> seen_[3];
  std::vector<Diagnostic> conflicts_;
};

}  // namespace foon::merge
