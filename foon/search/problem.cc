#include "foon/search/problem.h"

#include "foon/text_util.h"

namespace foon::search {

Problem::Problem(const Foon& foon, const std::vector<AssignmentObject>& kitchen, std::set<std::string> utensils,
                 std::map<std::string, double> motion_rates)
    : foon_(foon), motion_rates_(std::move(motion_rates)) {
  std::unordered_set<std::string> kitchen_keys;
  for (const auto& item : kitchen) kitchen_keys.insert(object_key(item));
  const std::size_t objects = foon.object_count();
  std::vector<AssignmentObject> model(objects);
  in_kitchen_.resize(objects);
  bare_.resize(objects);
  for (std::size_t i = 0; i < objects; ++i) {
    model[i] = to_assignment_object(foon.object(i));
    in_kitchen_[i] = kitchen_keys.count(object_key(model[i])) > 0;
    bare_[i] = model[i].states.empty() && model[i].ingredients.empty() && !model[i].container;
  }
  explored_inputs_.resize(foon.units().size());
  for (std::size_t unit = 0; unit < foon.units().size(); ++unit) {
    const auto inputs = foon.unit_inputs(unit);
    for (const auto input : inputs) {
      const AssignmentObject& candidate = model[input];
      bool skipped = false;
      if (utensils.count(candidate.label) && candidate.ingredients.size() == 1) {
        for (const auto other : inputs) {
          skipped = skipped || (model[other].label == candidate.ingredients[0] && model[other].container == candidate.label);
        }
      }
      if (!skipped) explored_inputs_[unit].push_back(input);
    }
  }
  explored_consumers_.resize(objects);
  products_.resize(foon.units().size());
  for (std::size_t unit = 0; unit < foon.units().size(); ++unit) {
    for (const auto input : explored_inputs_[unit]) explored_consumers_[input].push_back(unit);
    for (const auto output : foon.unit_outputs(unit)) {
      if (!bare_[output]) products_[unit].push_back(output);
    }
  }
}

std::vector<std::size_t> Problem::producers(std::size_t object) const {
  if (bare_[object]) return {};
  return foon_.producers(object);
}

double Problem::success_rate(std::size_t unit) const {
  const auto it = motion_rates_.find(to_lower(rtrim(foon_.units()[unit].motion.label)));
  return it == motion_rates_.end() ? 0.0 : it->second;
}

}  // namespace foon::search
