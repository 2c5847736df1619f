#pragma once
/// Labels in a functional unit, and the merger's two ways of changing them: normalising
/// their spelling, and a reconciliation file that maps variants to one canonical label
/// (both in foon/formats/label_rules.h, which the annotation checks read too). Every change
/// is logged, so the merger can say exactly what it did.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foon/core/model.h"
#include "foon/formats/label_rules.h"
#include "foon/formats/vocabulary.h"
#include "foon/util/diagnostics.h"

namespace foon::merge {

/// Objects include related objects ("in [bowl]") and ingredients ("{salt}").
using LabelKind = VocabularyKind;

/// Distinct changes, each with its first place and how often it happened.
class ChangeLog {
 public:
  struct Change {
    LabelKind kind;
    std::string from, to, reason;
    std::string file;
    std::size_t line = 0;
    std::size_t count = 0;
  };

  void record(LabelKind kind, const std::string& from, const std::string& to, const std::string& reason,
              const std::string& file, std::size_t line);
  const std::vector<Change>& changes() const { return changes_; }
  std::size_t occurrences() const { return occurrences_; }
  /// One note a distinct change: "object label 'Tongs' normalised to 'tongs' (3 times)".
  std::vector<Diagnostic> notes() const;

 private:
  std::vector<Change> changes_;
  std::map<std::string, std::size_t> index_;
  std::size_t occurrences_ = 0;
};

using foon::LabelRules;
using foon::normalised_label;
using foon::read_label_rules;

}  // namespace foon::merge
