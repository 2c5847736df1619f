#include "foon/search/problem.h"

#include <unordered_map>

#include "foon/text_util.h"

namespace foon::search {

namespace {

/// An object as the assignment's model sees it, in label ids: its lowered label, whether
/// it is bare, the ingredients of its last state with some, and its container.
struct ModelView {
  LabelId label = no_label;
  bool bare = true;
  std::span<const LabelId> ingredients;
  LabelId container = no_label;
};

ModelView model_view(const Foon& foon, std::size_t object) {
  const NodeRecord& node = foon.node(foon.object_node(object));
  ModelView view;
  view.label = foon.lowered(node.label);
  bool plain = false;
  for (const StateRecord& state : foon.states(node)) {
    if (state.ingredient_count != none) {
      view.ingredients = foon.ingredients(state);
    } else if (state.related != no_label) {
      view.container = state.related;
    } else {
      plain = true;
    }
  }
  view.bare = !plain && view.ingredients.empty() && view.container == no_label;
  return view;
}

}  // namespace

Problem::Problem(const Foon& foon, const std::vector<AssignmentObject>& kitchen, const std::set<std::string>& utensils,
                 const std::map<std::string, double>& motion_rates)
    : foon_(foon) {
  const std::size_t objects = foon.object_count();
  const std::size_t units = foon.unit_count();
  in_kitchen_.assign(objects, 0);
  for (const auto& item : kitchen) {
    if (const auto object = foon.find_object(item)) in_kitchen_[*object] = 1;
  }
  std::vector<ModelView> views(objects);
  bare_.resize(objects);
  for (std::size_t i = 0; i < objects; ++i) {
    views[i] = model_view(foon, i);
    bare_[i] = views[i].bare ? 1 : 0;
  }
  // Utensils and rates by label id: a label the FOON lacks is in no unit.
  std::vector<char> utensil(foon.labels().size(), 0);
  for (const auto& label : utensils) {
    if (const auto id = foon.labels().find(label)) utensil[*id] = 1;
  }
  std::unordered_map<LabelId, double> rate_of;
  for (const auto& [motion, rate] : motion_rates) {
    if (const auto id = foon.labels().find(motion)) rate_of[*id] = rate;
  }
  rates_.resize(units);
  explored_begin_.reserve(units + 1);
  explored_begin_.push_back(0);
  for (std::size_t unit = 0; unit < units; ++unit) {
    const auto found = rate_of.find(foon.lowered(foon.motion(unit).label));
    rates_[unit] = found == rate_of.end() ? 0.0 : found->second;
    const auto inputs = foon.unit_inputs(unit);
    for (const auto input : inputs) {
      const ModelView& candidate = views[input];
      bool skipped = false;
      if (candidate.label < utensil.size() && utensil[candidate.label] && candidate.ingredients.size() == 1) {
        for (const auto other : inputs) {
          skipped = skipped || (views[other].label == candidate.ingredients[0] && views[other].container == candidate.label);
        }
      }
      if (!skipped) explored_.push_back(input);
    }
    explored_begin_.push_back(static_cast<std::uint32_t>(explored_.size()));
  }
  // Explored consumers, by counting, in unit order.
  consumer_begin_.assign(objects + 1, 0);
  for (const auto input : explored_) ++consumer_begin_[input + 1];
  for (std::size_t o = 0; o < objects; ++o) consumer_begin_[o + 1] += consumer_begin_[o];
  consumers_.resize(explored_.size());
  std::vector<std::uint32_t> next(consumer_begin_.begin(), consumer_begin_.end() - 1);
  for (std::size_t unit = 0; unit < units; ++unit) {
    for (const auto input : explored_inputs(unit)) consumers_[next[input]++] = static_cast<std::uint32_t>(unit);
  }
  product_begin_.reserve(units + 1);
  product_begin_.push_back(0);
  for (std::size_t unit = 0; unit < units; ++unit) {
    for (const auto output : foon.unit_outputs(unit)) {
      if (!bare_[output]) products_.push_back(output);
    }
    product_begin_.push_back(static_cast<std::uint32_t>(products_.size()));
  }
}

}  // namespace foon::search
