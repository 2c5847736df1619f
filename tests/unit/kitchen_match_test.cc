// Kitchens and goals find their objects in the FOON's own model (kitchen_match.h): the
// course's conflates the bread covered with foil on its tray with the bread on its tray;
// the lab's level 3 keeps them apart, and a kitchen that says no relation holds the one
// whose relations are only its container and what it contains.

#include "foon/formats/kitchen_match.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "foon/formats/formats.h"
#include "foon/formats/pack/pack.h"
#include "foon/formats/writers.h"
#include "test_support.h"

namespace foon {
namespace {

// Garlic bread in the lab's text: covered, then baked.
constexpr const char* lab_text =
    "//\n"
    "O48\tBread\t1\nS23\tcontains\t{garlic butter,mozzarella}\nS81\ton\t[baking tray]\n"
    "O7\taluminium foil\t1\n"
    "M30\tcover\t0:10\t0:20\n"
    "O48\tBread\t0\nS23\tcontains\t{garlic butter,mozzarella}\nS26\tcovered\t[aluminium foil]\nS81\ton\t[baking "
    "tray]\n"
    "//\n"
    "O48\tBread\t0\nS23\tcontains\t{garlic butter,mozzarella}\nS26\tcovered\t[aluminium foil]\nS81\ton\t[baking "
    "tray]\n"
    "O306\toven\t0\nS79\ton\n"
    "M12\tbake\t0:30\t0:50\n"
    "O48\tBread\t0\nS20\tbaked\nS23\tcontains\t{garlic butter,mozzarella}\nS26\tcovered\t[aluminium "
    "foil]\nS81\ton\t[baking tray]\n"
    "//\n"
    "O48\tBread\t1\nS23\tcontains\t{garlic butter,mozzarella}\nS81\tin\t[baking tray]\nS9\tseasoned\t{}\n"
    "M40\tpick up\t0:55\t0:56\n"
    "O48\tBread\t1\nS23\tcontains\t{garlic butter,mozzarella}\nS81\ton\t[baking tray]\nS82\twith\t[tongs]\n"
    "//\n";

Foon read_in(ObjectModel model, const std::string& text = lab_text) {
  ReadResult read = read_text(text, "garlic-bread.txt", model);
  EXPECT_TRUE(read.diagnostics.empty()) << testing::messages(read)[0];
  return std::move(read.foon);
}

/// The objects of the FOON that a kitchen of one item holds, described.
std::vector<std::string> held(const Foon& foon, const AssignmentObject& item) {
  const auto marks = kitchen_objects(foon, {item});
  std::vector<std::string> objects;
  for (std::size_t object = 0; object < marks.size(); ++object) {
    EXPECT_EQ(marks[object] != 0, is_object(foon, object, item)) << describe(foon.object(object));
    if (marks[object]) objects.push_back(describe(foon.object(object)));
  }
  return objects;
}

const AssignmentObject bread_on_tray{"bread", {}, {"mozzarella", "garlic butter"}, "baking tray"};
const State covered{.label = "covered", .related_object = "aluminium foil"};

TEST(OwnObjectModel, TheLabsTextIsLevelThreeAndTheCoursesTheCourses) {
  EXPECT_EQ(own_object_model(read_in(ObjectModel::level3)), ObjectModel::level3);
  const char* idless = "O\tbread\t1\nS\tsliced\nM\tbake\t<Assumed>\nO\tbread\t0\nS\tbaked\n//\n";
  EXPECT_EQ(own_object_model(read_in(ObjectModel::assignment, idless)), ObjectModel::level3);
  const char* course = "//\nO\tbread\nS\tsliced\nM\tbake\nO\tbread\nS\tbaked\n//\n";
  EXPECT_EQ(own_object_model(read_in(ObjectModel::level3, course)), ObjectModel::assignment);
}

TEST(OwnObjectModel, AFileIsReadInItsFoonsModelWhateverModelAPacksIndexIsIn) {
  const auto folder = std::filesystem::temp_directory_path() / ("foon-own-model-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const char* course = "//\nO\tbread\nS\tsliced\nM\tbake\nO\tbread\nS\tbaked\n//\n";
  for (const auto& [text, model] : {std::pair<std::string, ObjectModel>{lab_text, ObjectModel::level3},
                                    std::pair<std::string, ObjectModel>{course, ObjectModel::assignment}}) {
    std::ofstream(folder / "foon.txt") << text;
    std::vector<std::string> paths = {(folder / "foon.txt").string()};
    for (const auto index : {ObjectModel::level3, ObjectModel::assignment}) {
      Foon indexed = read_in(index, text);
      std::string bytes;
      write_pack(indexed, [&](std::string_view piece) { bytes += piece; });
      paths.push_back((folder / (object_model_name(index) + ".foonpack")).string());
      std::ofstream(paths.back(), std::ios::binary) << bytes;
    }
    for (const auto& path : paths) {
      const ReadResult read = read_file_in_own_model(path);
      EXPECT_TRUE(read.diagnostics.empty()) << path;
      EXPECT_EQ(read.foon.model(), model) << path;
      EXPECT_EQ(read.foon.object_count(), read_in(model, text).object_count()) << path;
    }
  }
  std::filesystem::remove_all(folder);
}

TEST(KitchenMatch, TheCoursesModelTakesTheCoveredBreadForTheBreadOnItsTray) {
  const Foon foon = read_in(ObjectModel::assignment);
  EXPECT_EQ(held(foon, bread_on_tray),
            (std::vector<std::string>{"Bread (contains garlic butter, mozzarella, on baking tray)"}));
  // The relation counts as the course's model counts such a state: the container is the
  // last related object, so the same object still.
  AssignmentObject said_covered = bread_on_tray;
  said_covered.relations = {covered};
  EXPECT_EQ(held(foon, said_covered), held(foon, bread_on_tray));
}

TEST(KitchenMatch, LevelThreeHoldsOnlyTheBreadWhoseRelationsAreItsTrayAndWhatItContains) {
  const Foon foon = read_in(ObjectModel::level3);
  // On or in the tray (the course's container says no relation word), not covered, not
  // with tongs; the empty 'seasoned {}' says nothing. Labels and words kitchen-spelled.
  EXPECT_EQ(held(foon, bread_on_tray), (std::vector<std::string>{
                                           "Bread (contains garlic butter, mozzarella, on baking tray)",
                                           "Bread (contains garlic butter, mozzarella, in baking tray, seasoned )",
                                       }));
  AssignmentObject said_covered = bread_on_tray;
  said_covered.relations = {covered};
  EXPECT_EQ(
      held(foon, said_covered),
      (std::vector<std::string>{"Bread (contains garlic butter, mozzarella, covered aluminium foil, on baking tray)"}));
  // A relation of its own word instead of the container: only that word.
  AssignmentObject said_in{"bread", {}, {"garlic butter", "mozzarella"}, std::nullopt, {}};
  said_in.relations = {State{.label = "in", .related_object = "baking tray"},
                       State{.label = "seasoned", .ingredients = std::vector<std::string>{}}};
  EXPECT_EQ(held(foon, said_in),
            (std::vector<std::string>{"Bread (contains garlic butter, mozzarella, in baking tray, seasoned )"}));
  // Too little, or something the FOON lacks, is no object.
  EXPECT_TRUE(held(foon, {"bread", {}, {"garlic butter"}, "baking tray"}).empty());
  EXPECT_TRUE(held(foon, {"bread", {}, {"garlic butter", "mozzarella"}, std::nullopt}).empty());
  EXPECT_TRUE(held(foon, {"bread",
                          {},
                          {"garlic butter", "mozzarella"},
                          "baking tray",
                          {State{.label = "covered", .related_object = "cling film"}}})
                  .empty());
}

TEST(KitchenMatch, AGoalOfAFewStatesAndRelationsFindsEveryNodeThatHasThem) {
  const Foon level3 = read_in(ObjectModel::level3);
  const Foon course = read_in(ObjectModel::assignment);
  const auto having = [](const Foon& foon, const AssignmentObject& wanted) {
    std::vector<std::string> objects;
    for (std::size_t object = 0; object < foon.object_count(); ++object) {
      if (has_at_least(foon, object, wanted)) objects.push_back(describe(foon.object(object)));
    }
    return objects;
  };
  const AssignmentObject covered_bread{"bread", {}, {}, std::nullopt, {covered}};
  EXPECT_EQ(having(level3, covered_bread),
            (std::vector<std::string>{
                "Bread (contains garlic butter, mozzarella, covered aluminium foil, on baking tray)",
                "Bread (baked, contains garlic butter, mozzarella, covered aluminium foil, on baking tray)",
            }));
  const AssignmentObject with_mozzarella{"bread", {"baked"}, {"mozzarella"}, "baking tray"};
  EXPECT_EQ(having(level3, with_mozzarella), (std::vector<std::string>{"Bread (baked, contains garlic butter, "
                                                                       "mozzarella, covered aluminium foil, on baking "
                                                                       "tray)"}));
  // The course's model reads the relation as it reads such a state of a node: its object
  // is the container, and no bread is in the foil.
  EXPECT_TRUE(having(course, covered_bread).empty());
  EXPECT_EQ(having(course, with_mozzarella), (std::vector<std::string>{"Bread (baked, contains garlic butter, "
                                                                       "mozzarella, covered aluminium foil, on baking "
                                                                       "tray)"}));
}

}  // namespace
}  // namespace foon
