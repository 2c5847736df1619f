#pragma once
/// A labels file (a reconciliation file, `foon-merge --labels`, videos_annotations/labels.yaml):
/// the YAML maps "objects", "states" and "motions", each from a variant label to the one to
/// use; and the normal spelling of a label that both the merge and the file's keys use.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "foon/formats/vocabulary.h"
#include "foon/util/diagnostics.h"

namespace foon {

/// Trim, collapse inner blanks, lower-case.
std::string normalised_label(std::string_view label);

/// A reconciliation file's maps: variant label → canonical label, per kind.
struct LabelRules {
  std::map<std::string, std::string> objects, states, motions;
  std::string file;  ///< where they were read, for the log

  const std::map<std::string, std::string>& map(VocabularyKind kind) const;
  bool empty() const { return objects.empty() && states.empty() && motions.empty(); }
};

/// Reads a YAML file with the maps "objects", "states" and "motions". Keys and values are
/// normalised as labels are. Problems are diagnostics with line and column.
LabelRules read_label_rules(const std::string& path, std::vector<Diagnostic>& diagnostics);

}  // namespace foon
