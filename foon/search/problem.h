#pragma once
/// What task-tree retrieval searches in, and the conventions every search shares.
///
/// Retrieval works in the assignment's object model, because kitchens and goals are
/// written in it: the FOON given must be read with ObjectModel::assignment.

#include <map>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include "foon/graph.h"
#include "foon/identity.h"

namespace foon::search {

class Problem {
 public:
  Problem(const Foon& foon, const std::vector<AssignmentObject>& kitchen, std::set<std::string> utensils,
          std::map<std::string, double> motion_rates);

  const Foon& foon() const { return foon_; }
  bool in_kitchen(std::size_t object) const { return in_kitchen_[object]; }

  /// The units that output the object, in FOON order. A bare object (no state, no
  /// ingredient, no container, like "knife") is produced by none: it is a tool.
  std::vector<std::size_t> producers(std::size_t object) const;
  /// The unit's inputs but those of the utensil rule: an input whose label is a utensil
  /// and that holds exactly one ingredient X is skipped when another input of the same
  /// unit is X inside that utensil ("bowl contains {onion}" beside "onion in [bowl]").
  const std::vector<std::size_t>& explored_inputs(std::size_t unit) const { return explored_inputs_[unit]; }
  /// The success rate of the unit's motion (motion.txt); 0 for a motion without one.
  double success_rate(std::size_t unit) const;
  /// All inputs of the unit, before the utensil rule.
  std::size_t input_count(std::size_t unit) const { return foon_.unit_inputs(unit).size(); }
  /// The units that have the object among their explored inputs.
  const std::vector<std::size_t>& explored_consumers(std::size_t object) const { return explored_consumers_[object]; }
  /// The objects the unit outputs that something can produce (bare ones left out).
  const std::vector<std::size_t>& products(std::size_t unit) const { return products_[unit]; }

 private:
  const Foon& foon_;
  std::vector<bool> in_kitchen_;
  std::vector<bool> bare_;
  std::vector<std::vector<std::size_t>> explored_inputs_;
  std::vector<std::vector<std::size_t>> explored_consumers_;
  std::vector<std::vector<std::size_t>> products_;
  std::map<std::string, double> motion_rates_;
};

}  // namespace foon::search
