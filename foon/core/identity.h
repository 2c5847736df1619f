#pragma once
/// When are two objects, or two functional units, the same?
///
/// One rule, on label ids: object_key and unit_key below give keys (lists of integers)
/// that are equal exactly when the objects, or the units, are the same under the chosen
/// object model. The compact FOON's index, the merger's duplicate check and the checks of
/// an annotation all use them, so that identity is decided in one place.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "foon/core/label_table.h"
#include "foon/core/model.h"
#include "foon/core/records.h"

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

/// An object as the course assignment sees it, and as kitchens and goals say it. Labels
/// and states lower-cased and right-trimmed; ingredients split on ',' and not trimmed; the
/// container is the related object of the last state that has one. Orders are kept as
/// written (keys sort them).
///
/// `relations` are the states with a related object or a list of ingredients that the
/// course's four fields have no place for (covered [aluminium foil], seasoned {salt}): the
/// lab's level 3 compares them, the course's model drops them as it drops such states of
/// a node. Empty in what the course's model makes (to_assignment_object).
struct AssignmentObject {
  std::string label;
  std::vector<std::string> states;
  std::vector<std::string> ingredients;
  std::optional<std::string> container;
  std::vector<State> relations = {};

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
/// The object as a kitchen says it, nothing dropped: to_assignment_object's four fields,
/// and every other state with a related object or a list as a relation, in order.
AssignmentObject to_kitchen_object(const ObjectNode& object);
/// The assignment's objects back as nodes: plain states, then the relations, then
/// "contains {..}", then "in [c]".
ObjectNode from_assignment_object(const AssignmentObject& object);

/// Buffers an object key reuses, so that making a key allocates only while they grow.
struct KeyScratch {
  std::vector<std::uint32_t> parts;
  std::vector<std::size_t> part_begin, order;
};

/// The key of an object node under the model, appended to nothing (key is cleared):
///   level1      its label;
///   level2      its label and its states (label and related object), in any order;
///   level3      level 2 with each state's ingredients, in any order;
///   assignment  the course's: its lowered label, its lowered plain states in any order, the
///               ingredients of its last state with some (any order), the related object of
///               its last state with one.
/// `ingredients` is what the states' ingredient ranges index; `lowered` maps a label id to
/// the id of its lowered spelling (lower-cased, right-trimmed) and must cover every label
/// the node uses under the assignment model (the other models do not read it).
void object_key(ObjectModel model, const NodeRecord& node, std::span<const StateRecord> states,
                const LabelId* ingredients, std::span<const LabelId> lowered, KeyScratch& scratch,
                std::vector<std::uint32_t>& key);

/// The key of a functional unit: its motion's label (lowered, under the assignment model),
/// then the set of its input objects and the set of its output objects, each sorted, each
/// object once (order and repetition do not matter). The composite marker and the times
/// are not part of it.
void unit_key(LabelId motion_label, std::span<const std::uint32_t> input_objects,
              std::span<const std::uint32_t> output_objects, std::vector<std::uint32_t>& key);

/// Keys by the same rule for objects given as strings (an annotation's, a generator's):
/// their labels are interned into a table of this object's own.
class ObjectKeys {
 public:
  explicit ObjectKeys(ObjectModel model) : model_(model) {}
  std::vector<std::uint32_t> key(const ObjectNode& object);
  std::vector<std::uint32_t> key(const AssignmentObject& object) { return key(from_assignment_object(object)); }

 private:
  LabelId intern(std::string_view text);

  ObjectModel model_;
  LabelTable labels_;
  std::vector<LabelId> lowered_;
  KeyScratch scratch_;
};

}  // namespace foon
