#pragma once
/// What task-tree retrieval searches in, and the conventions every search shares.
///
/// Retrieval works in the assignment's object model, because kitchens and goals are
/// written in it: the FOON given must be read with ObjectModel::assignment. Everything a
/// search asks is answered from flat arrays built once here: producers, explored inputs
/// and consumers as contiguous ranges.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "foon/graph.h"
#include "foon/identity.h"

namespace foon::search {

class Problem {
 public:
  Problem(const Foon& foon, const std::vector<AssignmentObject>& kitchen, const std::set<std::string>& utensils,
          const std::map<std::string, double>& motion_rates);

  const Foon& foon() const { return foon_; }
  bool in_kitchen(std::size_t object) const { return in_kitchen_[object] != 0; }

  /// The units that output the object, in FOON order. A bare object (no state, no
  /// ingredient, no container, like "knife") is produced by none: it is a tool.
  Ids producers(std::size_t object) const { return bare_[object] ? Ids() : foon_.producers(object); }
  /// The unit's inputs but those of the utensil rule: an input whose label is a utensil
  /// and that holds exactly one ingredient X is skipped when another input of the same
  /// unit is X inside that utensil ("bowl contains {onion}" beside "onion in [bowl]").
  Ids explored_inputs(std::size_t unit) const { return range(explored_begin_, explored_, unit); }
  /// The success rate of the unit's motion (motion.txt); 0 for a motion without one.
  double success_rate(std::size_t unit) const { return rates_[unit]; }
  /// All inputs of the unit, before the utensil rule.
  std::size_t input_count(std::size_t unit) const { return foon_.unit_inputs(unit).size(); }
  /// The units that have the object among their explored inputs.
  Ids explored_consumers(std::size_t object) const { return range(consumer_begin_, consumers_, object); }
  /// The objects the unit outputs that something can produce (bare ones left out).
  Ids products(std::size_t unit) const { return range(product_begin_, products_, unit); }

 private:
  static Ids range(const std::vector<std::uint32_t>& begin, const std::vector<std::uint32_t>& items, std::size_t i) {
    return {items.data() + begin[i], begin[i + 1] - begin[i]};
  }

  const Foon& foon_;
  std::vector<char> in_kitchen_, bare_;
  std::vector<double> rates_;
  std::vector<std::uint32_t> explored_begin_, explored_;
  std::vector<std::uint32_t> consumer_begin_, consumers_;
  std::vector<std::uint32_t> product_begin_, products_;
};

}  // namespace foon::search
