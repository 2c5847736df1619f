#include "foon/core/identity.h"

#include <gtest/gtest.h>

namespace foon {
namespace {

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
  EXPECT_EQ(object_key(whole, ObjectModel::level1), object_key(onion_in_bowl(), ObjectModel::level1));
}

TEST(ObjectKey, LevelTwoComparesStatesAsASetWithTheirRelatedObjects) {
  ObjectNode reordered = onion_in_bowl();
  std::swap(reordered.states[0], reordered.states[1]);
  EXPECT_EQ(object_key(reordered, ObjectModel::level2), object_key(onion_in_bowl(), ObjectModel::level2));
  ObjectNode on_board = onion_in_bowl();
  on_board.states[1].related_object = "cutting board";
  EXPECT_NE(object_key(on_board, ObjectModel::level2), object_key(onion_in_bowl(), ObjectModel::level2));
}

TEST(ObjectKey, LevelTwoIgnoresIngredientsAndLevelThreeDoesNot) {
  ObjectNode salad;
  salad.label = "salad";
  salad.states = {State{.label = "contains", .ingredients = std::vector<std::string>{"tomato", "onion"}}};
  ObjectNode other = salad;
  other.states[0].ingredients = std::vector<std::string>{"cucumber"};
  EXPECT_EQ(object_key(salad, ObjectModel::level2), object_key(other, ObjectModel::level2));
  EXPECT_NE(object_key(salad, ObjectModel::level3), object_key(other, ObjectModel::level3));
  ObjectNode reordered = salad;
  reordered.states[0].ingredients = std::vector<std::string>{"onion", "tomato"};
  EXPECT_EQ(object_key(salad, ObjectModel::level3), object_key(reordered, ObjectModel::level3));
}

TEST(ObjectKey, TheMotionFlagIsNotPartOfAnyLevel) {
  ObjectNode still = onion_in_bowl();
  still.motion_flag = 0;
  for (auto model : {ObjectModel::level1, ObjectModel::level2, ObjectModel::level3, ObjectModel::assignment}) {
    EXPECT_EQ(object_key(still, model), object_key(onion_in_bowl(), model)) << object_model_name(model);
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
  EXPECT_EQ(object_key(in_bowl, ObjectModel::assignment), object_key(on_bowl, ObjectModel::assignment));
  EXPECT_NE(object_key(in_bowl, ObjectModel::level3), object_key(on_bowl, ObjectModel::level3));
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
  EXPECT_EQ(unit_key(a, ObjectModel::level3), unit_key(b, ObjectModel::level3));
  FunctionalUnit c = a;
  c.motion.label = "dice";
  EXPECT_NE(unit_key(a, ObjectModel::level3), unit_key(c, ObjectModel::level3));
  FunctionalUnit swapped = a;
  std::swap(swapped.inputs, swapped.outputs);
  EXPECT_NE(unit_key(a, ObjectModel::level3), unit_key(swapped, ObjectModel::level3));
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
