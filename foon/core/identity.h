#pragma once
/// When are two objects, or two functional units, the same?
///
/// Keys are strings built so that equal keys mean equal objects under the chosen model;
/// they hash with std::hash and make the graph's index and the merger's duplicate check
/// a hash lookup instead of a pairwise comparison.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/core/model.h"

namespace foon {

/// The object models of the FOON tools.
enum class ObjectModel {
  level1,      ///< the label
  level2,      ///< label + states with their related objects (ingredients ignored)
  level3,      ///< level 2 + ingredients
  assignment,  ///< the course assignment's: label, sorted states, sorted ingredients, container
};

/// "level1", "level2", "level3", "assignment"; also accepts "1", "2", "3".
std::optional<ObjectModel> parse_object_model(std::string_view name);
std::string object_model_name(ObjectModel model);

/// An object as the course assignment sees it. Labels and states lower-cased and
/// right-trimmed; ingredients split on ',' and not trimmed; the container is the related
/// object of the last state that has one. Orders are kept as written (keys sort them).
struct AssignmentObject {
  std::string label;
  std::vector<std::string> states;
  std::vector<std::string> ingredients;
  std::optional<std::string> container;

  friend bool operator==(const AssignmentObject&, const AssignmentObject&) = default;
};

/// The assignment model's one rule for an object's states, kept in one place: the
/// ingredients are those of the last state that lists some, the container is the related
/// object of the last state that has one; every other state is plain (State::is_plain).
struct AssignmentExtras {
  const std::vector<std::string>* ingredients = nullptr;
  const std::string* container = nullptr;
};
AssignmentExtras assignment_extras(const ObjectNode& object);

AssignmentObject to_assignment_object(const ObjectNode& object);
/// The assignment's objects back as nodes: plain states, then "contains {..}", then "in [c]".
ObjectNode from_assignment_object(const AssignmentObject& object);

std::string object_key(const ObjectNode& object, ObjectModel model);
std::string object_key(const AssignmentObject& object);
/// object_key appended to out: with a reused buffer, a key costs no allocation.
void append_object_key(const ObjectNode& object, ObjectModel model, std::string& out);

/// Same motion label, same set of input keys, same set of output keys (order and
/// repetition ignored). The composite marker and the times are not part of it.
std::string unit_key(const FunctionalUnit& unit, ObjectModel model);
void append_unit_key(const FunctionalUnit& unit, ObjectModel model, std::string& out);

}  // namespace foon
