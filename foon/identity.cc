#include "foon/identity.h"

#include <algorithm>

#include "foon/text_util.h"

namespace foon {

namespace {

// Separators that never occur in FOON text: unit, record and group separators.
constexpr char field_separator = '\x1f';
constexpr char item_separator = '\x1e';
constexpr char group_separator = '\x1d';

std::string join_sorted(std::vector<std::string> items) {
  std::sort(items.begin(), items.end());
  std::string joined;
  for (const auto& item : items) {
    joined += item;
    joined += item_separator;
  }
  return joined;
}

std::string state_key(const State& state, bool with_ingredients) {
  std::string key = state.label;
  if (state.related_object) key += field_separator + ("[" + *state.related_object);
  if (state.ingredients && with_ingredients) {
    key += field_separator;
    key += '{';
    key += join_sorted(*state.ingredients);
  }
  return key;
}

std::string lower_rtrim(std::string_view text) {
  return to_lower(rtrim(text));
}

}  // namespace

std::optional<ObjectModel> parse_object_model(std::string_view name) {
  if (name == "level1" || name == "1") return ObjectModel::level1;
  if (name == "level2" || name == "2") return ObjectModel::level2;
  if (name == "level3" || name == "3") return ObjectModel::level3;
  if (name == "assignment") return ObjectModel::assignment;
  return std::nullopt;
}

std::string object_model_name(ObjectModel model) {
  switch (model) {
    case ObjectModel::level1: return "level1";
    case ObjectModel::level2: return "level2";
    case ObjectModel::level3: return "level3";
    case ObjectModel::assignment: return "assignment";
  }
  return "level3";
}

AssignmentObject to_assignment_object(const ObjectNode& object) {
  AssignmentObject result;
  result.label = lower_rtrim(object.label);
  for (const auto& state : object.states) {
    if (state.ingredients) {
      result.ingredients = *state.ingredients;
    } else if (state.related_object) {
      result.container = *state.related_object;
    } else {
      result.states.push_back(lower_rtrim(state.label));
    }
  }
  return result;
}

ObjectNode from_assignment_object(const AssignmentObject& object) {
  ObjectNode node;
  node.label = object.label;
  for (const auto& state : object.states) node.states.push_back(State{.label = state});
  if (!object.ingredients.empty()) {
    node.states.push_back(State{.label = "contains", .ingredients = object.ingredients});
  }
  if (object.container) {
    node.states.push_back(State{.label = "in", .related_object = *object.container});
  }
  return node;
}

std::string object_key(const AssignmentObject& object) {
  std::string key = object.label;
  key += group_separator;
  key += join_sorted(object.states);
  key += group_separator;
  key += join_sorted(object.ingredients);
  key += group_separator;
  if (object.container) key += "[" + *object.container;
  return key;
}

std::string object_key(const ObjectNode& object, ObjectModel model) {
  if (model == ObjectModel::assignment) return object_key(to_assignment_object(object));
  std::string key = object.label;
  if (model == ObjectModel::level1) return key;
  std::vector<std::string> states;
  states.reserve(object.states.size());
  for (const auto& state : object.states) {
    states.push_back(state_key(state, model == ObjectModel::level3));
  }
  key += group_separator;
  key += join_sorted(std::move(states));
  return key;
}

std::string unit_key(const FunctionalUnit& unit, ObjectModel model) {
  auto side_key = [model](const std::vector<ObjectNode>& objects) {
    std::vector<std::string> keys;
    keys.reserve(objects.size());
    for (const auto& object : objects) keys.push_back(object_key(object, model));
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    std::string joined;
    for (const auto& key : keys) {
      joined += key;
      joined += '\n';  // objects never hold a newline
    }
    return joined;
  };
  const std::string motion =
      model == ObjectModel::assignment ? lower_rtrim(unit.motion.label) : unit.motion.label;
  return motion + '\t' + side_key(unit.inputs) + '\t' + side_key(unit.outputs);
}

}  // namespace foon
