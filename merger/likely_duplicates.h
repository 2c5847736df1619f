#pragma once
/// Labels that are probably one word spelt two ways ("drinking glas" and "drinking glass",
/// "tongs" and "tong"), found without comparing every pair: labels are indexed by the
/// strings left after deleting one or two letters, and only labels that share one are
/// compared. Linear in the number of distinct labels.

#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "foon/diagnostics.h"
#include "foon/label_table.h"
#include "merger/labels.h"

namespace foon::merge {

class LabelCensus {
 public:
  /// The census counts labels of this table by id; file names are its labels too.
  explicit LabelCensus(const LabelTable& labels) : labels_(labels) {}

  /// Counts one use of a label; the first use is its place.
  void count(LabelKind kind, LabelId label, LabelId file, std::size_t line) {
    auto& uses = by_id_[static_cast<int>(kind)];
    if (uses.size() <= label) uses.resize(label + 1);
    IdUse& use = uses[label];
    if (use.count++ == 0) {
      use.file = file;
      use.line = line;
    }
  }

  struct Pair {
    LabelKind kind;
    std::string rarer, commoner;
    std::size_t rarer_uses = 0, commoner_uses = 0;
    std::string rarer_file, commoner_file;
    std::size_t rarer_line = 0, commoner_line = 0;
  };

  /// Pairs of the same kind that differ by a plural ending or by blanks and hyphens, or by
  /// one edit (two for labels of 10 letters or more) when the rarer is used at most a
  /// quarter as often as the other; in a fixed order: by kind, then by label.
  std::vector<Pair> likely_duplicates() const;

  static Diagnostic warning(const Pair& pair);

 private:
  struct Use {
    std::size_t count = 0;
    std::string file;
    std::size_t line = 0;
  };
  struct IdUse {
    std::size_t count = 0;
    LabelId file = no_label;
    std::size_t line = 0;
  };
  const LabelTable& labels_;
  std::vector<IdUse> by_id_[3];
};

}  // namespace foon::merge
