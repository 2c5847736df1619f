#include "foon/search/problem.h"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>
#include <unordered_map>

#include "foon/formats/kitchen_match.h"
#include "foon/util/text_util.h"

namespace foon::search {

namespace {

/// What the utensil rule asks of an object, in label ids: its lowered label, the one
/// ingredient of its last state with ingredients (none unless exactly one), and its
/// container (the related object of its last state with one).
struct UtensilView {
  LabelId label = no_label;
  LabelId single_ingredient = no_label;
  LabelId container = no_label;
};

UtensilView utensil_view(const Foon& foon, std::size_t object) {
  const NodeRecord& node = foon.node(foon.object_node(object));
  UtensilView view;
  view.label = foon.lowered(node.label);
  for (const StateRecord& state : foon.states(node)) {
    if (state.ingredient_count != none) {
      view.single_ingredient = state.ingredient_count == 1 ? foon.ingredients(state)[0] : no_label;
    } else if (state.related != no_label) {
      view.container = state.related;
    }
  }
  return view;
}

bool is_bare(const Foon& foon, std::size_t object) {
  const NodeRecord& node = foon.node(foon.object_node(object));
  bool plain = false, ingredients = false, container = false;
  for (const StateRecord& state : foon.states(node)) {
    if (state.ingredient_count != none) {
      ingredients = state.ingredient_count > 0;  // the last such state counts
    } else if (state.related != no_label) {
      container = true;
    } else {
      plain = true;
    }
  }
  return !plain && !ingredients && !container;
}

/// Which units the kitchen can reach: each once every explored input is in the kitchen or
/// made by a unit reached before (Knuth's pass, without costs).
std::vector<char> reachable_units(const Problem& problem) {
  const Foon& foon = problem.foon();
  std::vector<char> reached(foon.object_count(), 0), applicable(foon.unit_count(), 0);
  std::vector<std::uint32_t> pending(foon.unit_count());
  std::vector<std::size_t> queue;
  const auto fire = [&](std::size_t unit) {
    applicable[unit] = 1;
    for (const auto output : problem.outputs(unit)) {
      if (!reached[output] && !problem.bare(output)) {
        reached[output] = 1;
        queue.push_back(output);
      }
    }
  };
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    pending[unit] = static_cast<std::uint32_t>(problem.explored_input_count(unit));
  }
  for (std::size_t object = 0; object < foon.object_count(); ++object) {
    if (problem.in_kitchen(object) && !reached[object]) {
      reached[object] = 1;
      queue.push_back(object);
    }
  }
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    if (pending[unit] == 0) fire(unit);
  }
  while (!queue.empty()) {
    const std::size_t object = queue.back();
    queue.pop_back();
    for (const auto unit : problem.explored_consumers(object)) {
      if (--pending[unit] == 0) fire(unit);
    }
  }
  return applicable;
}

}  // namespace

namespace {

/// A unit's own success rate as written ("0.9"), when it is a number from 0 to 1.
std::optional<double> unit_rate(std::string_view text) {
  if (text.empty()) return std::nullopt;
  const std::string copy(text);
  char* end = nullptr;
  const double rate = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || !(rate >= 0 && rate <= 1)) return std::nullopt;
  return rate;
}

}  // namespace

Problem::Problem(const Foon& foon, const std::vector<AssignmentObject>& kitchen, const std::set<std::string>& utensils,
                 const std::map<std::string, double>& motion_rates)
    : foon_(foon), network_(foon.network()), graph_(network_, UtensilRule{this}) {
  const std::size_t objects = foon.object_count();
  in_kitchen_ = kitchen_objects(foon, kitchen);
  bare_.resize(objects);
  for (std::size_t i = 0; i < objects; ++i) bare_[i] = is_bare(foon, i) ? 1 : 0;

  // Rates by motion node: a FOON has few distinct motions, however many units.
  std::unordered_map<LabelId, double> rate_of;
  for (const auto& [motion, rate] : motion_rates) {
    if (const auto id = foon.labels().find(motion)) rate_of[*id] = rate;
  }
  std::size_t motions = 0;
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit)
    motions = std::max<std::size_t>(motions, foon.unit_record(unit).motion + 1);
  motion_rates_.assign(motions, 0.0);
  by_human_.assign(motions, 0);
  std::vector<char> rated(motions, 0);
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    const std::uint32_t motion = foon.unit_record(unit).motion;
    if (rated[motion]) continue;
    rated[motion] = 1;
    const MotionRecord& record = foon.motion(unit);
    if (record.actor != no_label && foon.text(record.actor) == "human") {
      by_human_[motion] = 1;
      motion_rates_[motion] = 1.0;
      continue;
    }
    if (const auto own = unit_rate(foon.text(record.success_rate))) {
      motion_rates_[motion] = *own;
      continue;
    }
    const auto found = rate_of.find(foon.lowered(record.label));
    if (found != rate_of.end()) motion_rates_[motion] = found->second;
  }

  apply_utensil_rule(utensils);
  explored_input_count_.resize(foon.unit_count());
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    const auto skipped = skip_begin_.empty() ? 0 : skip_begin_[unit + 1] - skip_begin_[unit];
    explored_input_count_[unit] = in_degree(network_.motion_vertex(unit), network_) - skipped;
  }
  reachable_ = foon::search::reachable_units(*this);
}

void Problem::apply_utensil_rule(const std::set<std::string>& utensils) {
  // Only where a unit has an input whose label is a utensil.
  if (utensils.empty()) return;
  const Foon& foon = foon_;
  std::vector<char> utensil(foon.labels().size(), 0);
  for (const auto& label : utensils) {
    if (const auto id = foon.labels().find(label)) utensil[*id] = 1;
  }
  std::unordered_map<std::size_t, UtensilView> views;
  const auto view = [&](std::size_t object) -> const UtensilView& {
    auto found = views.find(object);
    if (found == views.end()) found = views.emplace(object, utensil_view(foon, object)).first;
    return found->second;
  };
  std::vector<std::uint32_t> begin{0};
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    // A motion's in-edges come from its input objects, whose vertices are their indices.
    const auto [first, last] = inv_adjacent_vertices(network_.motion_vertex(unit), network_);
    for (auto at = first; at != last; ++at) {
      const std::uint32_t input = *at;
      const LabelId label = foon.lowered(foon.node(foon.object_node(input)).label);
      if (label >= utensil.size() || !utensil[label]) continue;
      const UtensilView& candidate = view(input);
      if (candidate.single_ingredient == no_label) continue;
      const bool skip = std::any_of(first, last, [&](std::uint32_t other) {
        const UtensilView& o = view(other);
        return o.label == candidate.single_ingredient && o.container == candidate.label;
      });
      if (skip) skipped_objects_.push_back(input);
    }
    begin.push_back(static_cast<std::uint32_t>(skipped_objects_.size()));
  }
  if (!skipped_objects_.empty()) skip_begin_ = std::move(begin);
}

}  // namespace foon::search
