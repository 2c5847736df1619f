#include "foon/core/identity.h"

#include <algorithm>

#include "foon/util/enum_names.h"
#include "foon/util/text_util.h"

namespace foon {

namespace {

std::string lower_rtrim(std::string_view text) {
  return to_lower(rtrim(text));
}

}  // namespace

constexpr EnumNames<ObjectModel, 4> object_models{{{{ObjectModel::level1, "level1"},
                                                    {ObjectModel::level2, "level2"},
                                                    {ObjectModel::level3, "level3"},
                                                    {ObjectModel::assignment, "assignment"}}},
                                                  "level3"};

std::optional<ObjectModel> parse_object_model(std::string_view name) {
  // A level also by its number alone ("3").
  if (name.size() == 1 && name[0] >= '1' && name[0] <= '3') return object_models.value("level" + std::string(name));
  return object_models.value(name);
}

std::string object_model_name(ObjectModel model) {
  return object_models.name(model);
}

AssignmentExtras assignment_extras(const ObjectNode& object) {
  AssignmentExtras extras;
  for (const auto& state : object.states) {
    if (state.ingredients) {
      extras.ingredients = &*state.ingredients;
    } else if (state.related_object) {
      extras.container = &*state.related_object;
    }
  }
  return extras;
}

AssignmentObject to_assignment_object(const ObjectNode& object) {
  AssignmentObject result;
  result.label = lower_rtrim(object.label);
  for (const auto& state : object.states) {
    if (state.is_plain()) result.states.push_back(lower_rtrim(state.label));
  }
  const AssignmentExtras extras = assignment_extras(object);
  if (extras.ingredients) result.ingredients = *extras.ingredients;
  if (extras.container) result.container = *extras.container;
  return result;
}

AssignmentObject to_kitchen_object(const ObjectNode& object) {
  AssignmentObject result = to_assignment_object(object);
  const AssignmentExtras extras = assignment_extras(object);
  for (const auto& state : object.states) {
    const bool taken = (state.ingredients && &*state.ingredients == extras.ingredients) ||
                       (state.related_object && &*state.related_object == extras.container);
    if (state.is_plain() || taken) continue;
    State relation = state;
    relation.id.reset();
    relation.line = 0;
    relation.label = lower_rtrim(state.label);
    result.relations.push_back(std::move(relation));
  }
  return result;
}

ObjectNode from_assignment_object(const AssignmentObject& object) {
  ObjectNode node;
  node.label = object.label;
  for (const auto& state : object.states) node.states.push_back(State{.label = state});
  node.states.insert(node.states.end(), object.relations.begin(), object.relations.end());
  if (!object.ingredients.empty()) {
    node.states.push_back(State{.label = "contains", .ingredients = object.ingredients});
  }
  if (object.container) {
    node.states.push_back(State{.label = "in", .related_object = *object.container});
  }
  return node;
}

void object_key(ObjectModel model, const NodeRecord& node, std::span<const StateRecord> states,
                const LabelId* ingredients, std::span<const LabelId> lowered, KeyScratch& scratch,
                std::vector<std::uint32_t>& key) {
  key.clear();
  if (model == ObjectModel::assignment) {
    const StateRecord* with_ingredients = nullptr;
    LabelId container = none;
    key.push_back(lowered[node.label]);
    const std::size_t count_at = key.size();
    key.push_back(0);
    for (const auto& state : states) {
      if (state.ingredient_count != none) {
        with_ingredients = &state;
      } else if (state.related != no_label) {
        container = state.related;
      } else {
        key.push_back(lowered[state.label]);
      }
    }
    key[count_at] = static_cast<std::uint32_t>(key.size() - count_at - 1);
    std::sort(key.begin() + static_cast<std::ptrdiff_t>(count_at + 1), key.end());
    const std::size_t ingredients_at = key.size();
    key.push_back(0);
    if (with_ingredients) {
      key.insert(key.end(), ingredients + with_ingredients->ingredients_begin,
                 ingredients + with_ingredients->ingredients_begin + with_ingredients->ingredient_count);
      std::sort(key.begin() + static_cast<std::ptrdiff_t>(ingredients_at + 1), key.end());
      key[ingredients_at] = static_cast<std::uint32_t>(key.size() - ingredients_at - 1);
    }
    key.push_back(container);
    return;
  }
  key.push_back(node.label);
  if (model == ObjectModel::level1) return;
  // Each state a part: label, related object, and at level 3 its sorted ingredients; the
  // parts sorted, so that the order of states does not matter.
  key.push_back(static_cast<std::uint32_t>(states.size()));
  auto& parts = scratch.parts;
  auto& part_begin = scratch.part_begin;
  parts.clear();
  part_begin.clear();
  for (const auto& state : states) {
    part_begin.push_back(parts.size());
    parts.push_back(state.label);
    parts.push_back(state.related);
    const bool with_ingredients = state.ingredient_count != none && model == ObjectModel::level3;
    parts.push_back(with_ingredients ? state.ingredient_count : none);
    if (with_ingredients) {
      const std::size_t from = parts.size();
      parts.insert(parts.end(), ingredients + state.ingredients_begin,
                   ingredients + state.ingredients_begin + state.ingredient_count);
      std::sort(parts.begin() + static_cast<std::ptrdiff_t>(from), parts.end());
    }
  }
  part_begin.push_back(parts.size());
  auto& order = scratch.order;
  order.resize(states.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto part = [&](std::size_t i) {
    return std::span<const std::uint32_t>(parts.data() + part_begin[i], part_begin[i + 1] - part_begin[i]);
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto x = part(a), y = part(b);
    return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end());
  });
  for (const auto i : order) {
    const auto p = part(i);
    key.insert(key.end(), p.begin(), p.end());
  }
}

void unit_key(LabelId motion_label, std::span<const std::uint32_t> input_objects,
              std::span<const std::uint32_t> output_objects, std::vector<std::uint32_t>& key) {
  key.clear();
  key.push_back(motion_label);
  for (const auto side : {input_objects, output_objects}) {
    const std::size_t from = key.size();
    key.insert(key.end(), side.begin(), side.end());
    std::sort(key.begin() + static_cast<std::ptrdiff_t>(from), key.end());
    key.erase(std::unique(key.begin() + static_cast<std::ptrdiff_t>(from), key.end()), key.end());
    key.push_back(none);
  }
}

LabelId ObjectKeys::intern(std::string_view text) {
  const LabelId id = labels_.intern(text);
  if (lowered_.size() <= id) lowered_.resize(id + 1, none);
  if (lowered_[id] == none && model_ == ObjectModel::assignment) {
    const LabelId lower = labels_.intern(lower_rtrim(text));
    lowered_.resize(std::max<std::size_t>(lowered_.size(), lower + 1), none);
    lowered_[id] = lower;
    lowered_[lower] = lower;
  }
  return id;
}

std::vector<std::uint32_t> ObjectKeys::key(const ObjectNode& object) {
  NodeRecord node;
  node.label = intern(object.label);
  std::vector<StateRecord> states;
  std::vector<LabelId> ingredients;
  for (const State& state : object.states) {
    StateRecord record;
    record.label = intern(state.label);
    if (state.related_object) record.related = intern(*state.related_object);
    if (state.ingredients) {
      record.ingredients_begin = static_cast<std::uint32_t>(ingredients.size());
      record.ingredient_count = static_cast<std::uint32_t>(state.ingredients->size());
      for (const auto& ingredient : *state.ingredients) ingredients.push_back(intern(ingredient));
    }
    states.push_back(record);
  }
  std::vector<std::uint32_t> key;
  object_key(model_, node, states, ingredients.data(), lowered_, scratch_, key);
  return key;
}

}  // namespace foon
