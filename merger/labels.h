#pragma once
/// Labels in a functional unit, and the merger's two ways of changing them: normalising
/// their spelling, and a reconciliation file that maps variants to one canonical label.
/// Every change is logged, so the merger can say exactly what it did.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foon/diagnostics.h"
#include "foon/model.h"
#include "foon/vocabulary.h"

namespace foon::merge {

/// Objects include related objects ("in [bowl]") and ingredients ("{salt}").
using LabelKind = VocabularyKind;

/// One label somewhere in a unit. id points to the node's id for labels written on their
/// own line (objects, states, motions); related objects and ingredients have none (null).
struct LabelUse {
  LabelKind kind;
  std::string& label;
  std::optional<long>* id;
  std::size_t line;
};

/// Calls visit for every label of the unit, in the order they are written.
void for_each_label(FunctionalUnit& unit, const std::function<void(LabelUse)>& visit);

/// Trim, collapse inner blanks, lower-case.
std::string normalised_label(std::string_view label);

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

/// Normalises every label of the unit (and reads a trailing '*' left on a motion label
/// after trimming as the composite flag).
void normalise_unit(FunctionalUnit& unit, const std::string& file, ChangeLog& log);

/// A reconciliation file's maps: variant label → canonical label, per kind.
struct LabelRules {
  std::map<std::string, std::string> objects, states, motions;
  std::string file;  ///< where they were read, for the log

  const std::map<std::string, std::string>& map(LabelKind kind) const;
  bool empty() const { return objects.empty() && states.empty() && motions.empty(); }
};

/// Reads a YAML file with the maps "objects", "states" and "motions". Keys and values are
/// normalised as labels are. Problems are diagnostics with line and column.
LabelRules read_label_rules(const std::string& path, std::vector<Diagnostic>& diagnostics);

/// Replaces every label the rules map (once: the rules are not applied to their results).
/// A renamed label loses its id: the id belonged to the old label.
void apply_rules(FunctionalUnit& unit, const LabelRules& rules, const std::string& file, ChangeLog& log);

}  // namespace foon::merge
