#pragma once
/// What task-tree retrieval searches in, and the conventions every search shares.
///
/// Retrieval works in the assignment's object model, because kitchens and goals are
/// written in it: the FOON given must be read with ObjectModel::assignment. Everything a
/// search asks is answered from contiguous ranges: the FOON's own (a pack file's, mapped),
/// and arrays of its own only for the units and objects the utensil rule changes.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "foon/core/foon.h"
#include "foon/core/identity.h"

namespace foon::search {

class Problem {
 public:
  Problem(const Foon& foon, const std::vector<AssignmentObject>& kitchen, const std::set<std::string>& utensils,
          const std::map<std::string, double>& motion_rates);

  const Foon& foon() const { return foon_; }
  bool in_kitchen(std::size_t object) const { return in_kitchen_[object] != 0; }
  /// No state, no ingredient, no container (like "knife"): a tool, which nothing produces.
  bool bare(std::size_t object) const { return bare_[object] != 0; }

  /// The units that output the object, in FOON order; none for a bare object.
  Ids producers(std::size_t object) const { return bare(object) ? Ids() : foon_.producers(object); }
  /// The unit's inputs but those of the utensil rule: an input whose label is a utensil
  /// and that holds exactly one ingredient X is skipped when another input of the same
  /// unit is X inside that utensil ("bowl contains {onion}" beside "onion in [bowl]").
  Ids explored_inputs(std::size_t unit) const;
  /// The unit's success rate: its own (an M line's rate, FGA's weight_success, an
  /// annotation's success_rate) if it has one, else its motion's (motion.txt), else 0; 1
  /// for a step a person does.
  double success_rate(std::size_t unit) const { return motion_rates_[foon_.unit_record(unit).motion]; }
  /// The unit is marked as a person's step (actor "human"): it needs no robot, nor an assist.
  bool by_human(std::size_t unit) const { return by_human_[foon_.unit_record(unit).motion] != 0; }
  /// All inputs of the unit, before the utensil rule.
  std::size_t input_count(std::size_t unit) const { return foon_.unit_inputs(unit).size(); }
  /// The units that have the object among their explored inputs.
  Ids explored_consumers(std::size_t object) const;
  /// For each unit, whether the kitchen can reach it: every explored input is in the
  /// kitchen or made by a unit it reaches. Worked out once, when first asked.
  const std::vector<char>& reachable_units() const;

 private:
  const Foon& foon_;
  std::vector<char> in_kitchen_, bare_;
  std::vector<double> motion_rates_;  // by motion node
  std::vector<char> by_human_;        // by motion node
  // Where the utensil rule skips an input, a range of its own: for each unit (object), the
  // index of its range in own_ranges_, or none for the FOON's; empty when nothing is
  // skipped. Looked up in the searches' inner loops, hence a vector, not a map.
  std::vector<std::uint32_t> own_input_range_, own_consumer_range_;
  std::vector<std::pair<std::size_t, std::size_t>> own_ranges_;  // begin and end into the lists
  std::vector<std::uint32_t> inputs_list_, consumers_list_;
  mutable std::optional<std::vector<char>> reachable_;
};

}  // namespace foon::search
