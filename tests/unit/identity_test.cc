#include "foon/core/identity.h"

#include <gtest/gtest.h>

#include "foon/core/foon.h"
#include "tests/support/string_keys.h"

namespace foon {
namespace {

/// Whether the library's rule (identity.h) makes the objects one; the string keys of the
/// reference, written from the models' definitions, must say the same.
bool same_object(const ObjectNode& a, const ObjectNode& b, ObjectModel model) {
  ObjectKeys keys(model);
  const bool same = keys.key(a) == keys.key(b);
  EXPECT_EQ(same, reference::object_key(a, model) == reference::object_key(b, model)) << "the reference disagrees";
  return same;
}

/// The same for units, by the keys of a FOON's index holding both.
bool same_unit(const FunctionalUnit& a, const FunctionalUnit& b, ObjectModel model) {
  Foon foon(model);
  foon.add_unit(a);
  foon.add_unit(b);
  foon.build_index();
  std::vector<std::uint32_t> keys[2];
  for (std::size_t unit = 0; unit < 2; ++unit) {
    const LabelId motion = foon.motion(unit).label;
    unit_key(model == ObjectModel::assignment ? foon.lowered(motion) : motion, foon.unit_inputs(unit),
             foon.unit_outputs(unit), keys[unit]);
  }
  const bool same = keys[0] == keys[1];
  EXPECT_EQ(same, reference::unit_key(a, model) == reference::unit_key(b, model)) << "the reference disagrees";
  return same;
}

ObjectNode onion_in_bowl() {
  ObjectNode onion;
  onion.label = "onion";
  onion.motion_flag = 1;
  onion.states = {State{.label = "chopped"}, State{.label = "in", .related_object = "bowl"}};
  return onion;
}

TEST(ObjectKey, LevelOneIsTheLabelAlone) {
  ObjectNode whole = onion_in_bowl();
  whole.states = {State{.label = "whole"}};
  EXPECT_TRUE(same_object(whole, onion_in_bowl(), ObjectModel::level1));
}

TEST(ObjectKey, LevelTwoComparesStatesAsASetWithTheirRelatedObjects) {
  ObjectNode reordered = onion_in_bowl();
  std::swap(reordered.states[0], reordered.states[1]);
  EXPECT_TRUE(same_object(reordered, onion_in_bowl(), ObjectModel::level2));
  ObjectNode on_board = onion_in_bowl();
  on_board.states[1].related_object = "cutting board";
  EXPECT_FALSE(same_object(on_board, onion_in_bowl(), ObjectModel::level2));
}

TEST(ObjectKey, LevelTwoIgnoresIngredientsAndLevelThreeDoesNot) {
  ObjectNode salad;
  salad.label = "salad";
  salad.states = {State{.label = "contains", .ingredients = std::vector<std::string>{"tomato", "onion"}}};
  ObjectNode other = salad;
  other.states[0].ingredients = std::vector<std::string>{"cucumber"};
  EXPECT_TRUE(same_object(salad, other, ObjectModel::level2));
  EXPECT_FALSE(same_object(salad, other, ObjectModel::level3));
  ObjectNode reordered = salad;
  reordered.states[0].ingredients = std::vector<std::string>{"onion", "tomato"};
  EXPECT_TRUE(same_object(salad, reordered, ObjectModel::level3));
}

TEST(ObjectKey, TheMotionFlagIsNotPartOfAnyLevel) {
  ObjectNode still = onion_in_bowl();
  still.motion_flag = 0;
  for (auto model : {ObjectModel::level1, ObjectModel::level2, ObjectModel::level3, ObjectModel::assignment}) {
    EXPECT_TRUE(same_object(still, onion_in_bowl(), model)) << object_model_name(model);
  }
}

TEST(AssignmentObject, SplitsStatesIntoPlainIngredientsAndContainer) {
  ObjectNode node;
  node.label = "Salad ";
  node.states = {State{.label = "Mixed"},
                 State{.label = "contains", .ingredients = std::vector<std::string>{"a", " b"}},
                 State{.label = "on", .related_object = "plate"}};
  const AssignmentObject object = to_assignment_object(node);
  EXPECT_EQ(object.label, "salad");
  EXPECT_EQ(object.states, std::vector<std::string>{"mixed"});
  EXPECT_EQ(object.ingredients, (std::vector<std::string>{"a", " b"}));  // not trimmed
  EXPECT_EQ(object.container, "plate");
}

TEST(AssignmentObject, TheRelationOfTheContainerDoesNotMatter) {
  ObjectNode in_bowl = onion_in_bowl();
  ObjectNode on_bowl = onion_in_bowl();
  on_bowl.states[1].label = "on";
  EXPECT_TRUE(same_object(in_bowl, on_bowl, ObjectModel::assignment));
  EXPECT_FALSE(same_object(in_bowl, on_bowl, ObjectModel::level3));
}

TEST(AssignmentObject, FromAssignmentObjectWritesPlainStatesThenContainsThenIn) {
  const ObjectNode node = from_assignment_object({"salad", {"mixed"}, {"tomato"}, "bowl"});
  ASSERT_EQ(node.states.size(), 3u);
  EXPECT_EQ(node.states[0], State{.label = "mixed"});
  EXPECT_EQ(node.states[1], (State{.label = "contains", .ingredients = std::vector<std::string>{"tomato"}}));
  EXPECT_EQ(node.states[2], (State{.label = "in", .related_object = "bowl"}));
}

TEST(UnitKey, InputOrderAndRepetitionDoNotMatter) {
  ObjectNode knife;
  knife.label = "knife";
  FunctionalUnit a;
  a.inputs = {onion_in_bowl(), knife};
  a.motion.label = "slice";
  a.outputs = {knife};
  FunctionalUnit b = a;
  b.inputs = {knife, onion_in_bowl(), knife};
  b.motion.time_fields = {"0:12", "0:41"};
  b.motion.composite = true;
  EXPECT_TRUE(same_unit(a, b, ObjectModel::level3));
  FunctionalUnit c = a;
  c.motion.label = "dice";
  EXPECT_FALSE(same_unit(a, c, ObjectModel::level3));
  FunctionalUnit swapped = a;
  std::swap(swapped.inputs, swapped.outputs);
  EXPECT_FALSE(same_unit(a, swapped, ObjectModel::level3));
}

TEST(ObjectModelNames, ParseTheirOwnNames) {
  for (auto model : {ObjectModel::level1, ObjectModel::level2, ObjectModel::level3, ObjectModel::assignment}) {
    EXPECT_EQ(parse_object_model(object_model_name(model)), model);
  }
  EXPECT_EQ(parse_object_model("2"), ObjectModel::level2);
  EXPECT_FALSE(parse_object_model("level4"));
}

}  // namespace
}  // namespace foon
