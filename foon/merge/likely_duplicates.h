#pragma once
/// Labels that are probably one label written two ways ("drinking glas" and "drinking
/// glass", "tongs" and "tong", "cilantro" and "coriander"), found without comparing every
/// pair: labels are indexed by the strings left after deleting one or two letters, by
/// their base forms and by their kitchen sense, and only labels that share a key are
/// judged. Linear in the number of distinct labels.

#include <algorithm>
#include <cstdint>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "foon/core/foon.h"
#include "foon/core/label_table.h"
#include "foon/merge/label_judgement.h"
#include "foon/merge/labels.h"
#include "foon/util/diagnostics.h"

namespace foon::merge {

class LabelCensus {
 public:
  /// The census counts labels of this table by id; file names are its labels too.
  explicit LabelCensus(const LabelTable& labels) : labels_(labels) {}

  /// Counts one use of a label; the first use is its place. names_node: an object node's
  /// own label, whose files are kept (two labels of nodes in one file name two things).
  void count(LabelKind kind, LabelId label, LabelId file, std::size_t line, bool names_node) {
    auto& uses = by_id_[static_cast<int>(kind)];
    if (uses.size() <= label) uses.resize(label + 1);
    IdUse& use = uses[label];
    if (use.count++ == 0) {
      use.file = file;
      use.line = line;
    }
    if (names_node && (use.node_files.empty() || use.node_files.back() != file)) use.node_files.push_back(file);
  }
  /// A state said of an object (by their labels), as count_states_of takes it.
  static std::uint64_t state_of(LabelId state, LabelId object) {
    return static_cast<std::uint64_t>(state) << 32 | object;
  }
  /// Counts that each state is said of its object: the pairs of one input, which may
  /// repeat (the vector is emptied). Each is kept once an input, and the whole list is put in order and made
  /// distinct whenever it has doubled: a pair costs a sort's share, not a hash set's
  /// look-up a use.
  void count_states_of(std::vector<std::uint64_t>& pairs) {
    sort_distinct(pairs);
    state_objects_.insert(state_objects_.end(), pairs.begin(), pairs.end());
    pairs.clear();
    if (state_objects_.size() > 2 * distinct_state_objects_ + 1024) {
      sort_distinct(state_objects_);
      distinct_state_objects_ = state_objects_.size();
    }
  }

  /// What has been counted, to be kept with the merged FOON (a pack holds it): its labels
  /// are this census's table's.
  LabelCensusCounts counts() const;
  /// Adds what a merge of an input counted (the input's label_census) instead of counting
  /// the input's units again, which hold each unit once, not every use that was read.
  /// merged_label_of(kind, id) and merged_file_of(id) give the input's labels as this census's.
  template <class LabelOf, class FileOf>
  void add(const LabelCensusCounts& counted, LabelOf merged_label_of, FileOf merged_file_of) {
    const LabelId* node_file = counted.node_files.data();
    for (const LabelCount& count : counted.counts) {
      const LabelKind kind = count.kind;
      auto& uses = by_id_[static_cast<int>(kind)];
      const LabelId merged = merged_label_of(kind, count.label);
      if (uses.size() <= merged) uses.resize(merged + 1);
      IdUse& use = uses[merged];
      if (use.count == 0) {
        use.file = merged_file_of(count.file);
        use.line = count.line;
      }
      // Saturated: a pack's counts are bounded (pack.h), a sum of forged ones need not be.
      use.count = count.uses > max_uses - use.count ? max_uses : use.count + count.uses;
      for (std::uint32_t i = 0; i < count.node_file_count; ++i) {
        const LabelId seen = merged_file_of(*node_file++);
        if (use.node_files.empty() || use.node_files.back() != seen) use.node_files.push_back(seen);
      }
    }
    std::vector<std::uint64_t> pairs;
    pairs.reserve(counted.states_of.size());
    for (const std::uint64_t pair : counted.states_of) {
      pairs.push_back(state_of(merged_label_of(LabelKind::state, static_cast<LabelId>(pair >> 32)),
                               merged_label_of(LabelKind::object, static_cast<LabelId>(pair & 0xffffffffU))));
    }
    count_states_of(pairs);
  }

  /// Two labels judged one: the variant (the misspelt or the rarer) and the canonical label.
  struct Pair {
    LabelKind kind;
    std::string variant, canonical;
    std::size_t variant_uses = 0, canonical_uses = 0;
    std::string variant_file, canonical_file;
    std::size_t variant_line = 0, canonical_line = 0;
    SameBecause reason = SameBecause::spacing;
    std::string evidence;
  };

  /// Pairs of the same kind that foon/merge/label_judgement.h judges one label, by meaning
  /// (WordNet) or by spelling alone; in a fixed order: by kind, then by label.
  std::vector<Pair> likely_duplicates(bool by_meaning) const;

  static Diagnostic warning(const Pair& pair);

 private:
  /// A count never passes this, so that the judgement's arithmetic on counts never wraps.
  static constexpr std::size_t max_uses = std::size_t{1} << 56;

  struct Use {
    std::size_t count = 0;
    std::string file;
    std::size_t line = 0;
    const std::vector<LabelId>* node_files = nullptr;
    const std::vector<std::string>* said_of = nullptr;  ///< for a state: its objects
  };
  struct IdUse {
    std::size_t count = 0;
    LabelId file = no_label;
    std::size_t line = 0;
    std::vector<LabelId> node_files;  ///< the files where it names a node, each once (files come in turn)
  };
  /// The objects each state is said of, as names sorted, built for the judgement.
  std::unordered_map<LabelId, std::vector<std::string>> objects_of_states() const;

  const LabelTable& labels_;
  std::vector<IdUse> by_id_[3];
  static void sort_distinct(std::vector<std::uint64_t>& values) {
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
  }

  std::vector<std::uint64_t> state_objects_;  ///< state << 32 | object (state_of), a pair maybe more than once
  std::size_t distinct_state_objects_ = 0;    ///< the size of state_objects_ when it was last made distinct
};

}  // namespace foon::merge
