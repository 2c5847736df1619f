// foon-lab-model-run: how many task trees found in the course's object model skip a step
// that the lab's level 3 needs, on a merged FOON of the lab's videos, by every method.
//
//   foon-lab-model-run [-o DIR] MERGED VIDEO...
//
// MERGED is foon-merge's FOON of the VIDEO files. The kitchen is every object that no unit
// makes; the goals are each video's last unit's output that no unit of MERGED takes in
// (the one with the most ingredients, if several). Each goal is searched twice: in the
// course's model, and each executable tree checked again in level 3 (an input the level-3
// kitchen lacks and no step of the tree makes, or a goal not made, is a skipped step);
// then in level 3, where retrieval now searches the lab's files. -o DIR writes the level-3
// kitchen and goals there as kitchen.json and goals.json, relations and all, for
// foon-retrieve.

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/formats/writers.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"

namespace {

std::size_t ingredient_count(const foon::ObjectNode& node) {
  std::size_t count = 0;
  for (const auto& state : node.states) count += state.ingredients ? state.ingredients->size() : 0;
  return count;
}

/// Each video's final product, as its node in the video's own file.
std::vector<foon::ObjectNode> goals_of(const foon::Foon& merged, const std::vector<std::string>& videos) {
  std::vector<foon::ObjectNode> goals;
  for (const auto& path : videos) {
    const foon::ReadResult video = foon::read_file(path, foon::ObjectModel::level3);
    if (video.foon.unit_count() == 0) continue;
    const foon::FunctionalUnit last = video.foon.unit(video.foon.unit_count() - 1);
    const foon::ObjectNode* best = nullptr;
    for (const auto& output : last.outputs) {
      const auto object = merged.find_object(output);
      if (!object || !merged.consumers(*object).empty()) continue;
      if (!best || ingredient_count(output) > ingredient_count(*best)) best = &output;
    }
    if (best) goals.push_back(*best);
  }
  return goals;
}

/// The kitchen of every object that no unit makes, as a kitchen file would say it.
std::vector<foon::AssignmentObject> kitchen_of(const foon::Foon& foon) {
  std::vector<foon::AssignmentObject> kitchen;
  for (std::size_t object = 0; object < foon.object_count(); ++object) {
    if (!foon.producers(object).empty()) continue;
    const foon::ObjectNode node = foon.object(object);
    kitchen.push_back(foon::kitchen_spelled(foon.model() == foon::ObjectModel::assignment
                                                ? foon::to_assignment_object(node)
                                                : foon::to_kitchen_object(node)));
  }
  return kitchen;
}

/// A kitchen's or a goal's object as a kitchen file writes it (formats.md).
nlohmann::ordered_json object_json(const foon::AssignmentObject& object) {
  nlohmann::ordered_json states = object.states;
  for (const auto& relation : object.relations) {
    states.push_back({{relation.label, relation.ingredients ? nlohmann::ordered_json(*relation.ingredients)
                                                            : nlohmann::ordered_json(*relation.related_object)}});
  }
  return {{"label", object.label},
          {"states", states},
          {"ingredients", object.ingredients},
          {"container", object.container ? nlohmann::ordered_json(*object.container) : nlohmann::ordered_json()}};
}

void write_list(const std::string& path, const std::vector<foon::AssignmentObject>& objects) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& object : objects) list.push_back(object_json(object));
  std::ofstream(path) << list.dump(1) << "\n";
}

struct Tally {
  std::size_t goals = 0, course_trees = 0, skipping = 0, lab_trees = 0, course_steps = 0, lab_steps = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::string folder;
  if (argc > 2 && std::string(argv[1]) == "-o") {
    folder = argv[2];
    argv += 2;
    argc -= 2;
  }
  if (argc < 3) {
    std::fprintf(stderr, "usage: foon-lab-model-run [-o DIR] MERGED VIDEO...\n");
    return 2;
  }
  const foon::ReadResult course = foon::read_file(argv[1], foon::ObjectModel::assignment);
  const foon::ReadResult lab = foon::read_file(argv[1], foon::ObjectModel::level3);
  if (foon::count_errors(course.diagnostics) > 0) {
    std::fprintf(stderr, "foon-lab-model-run: %s cannot be read\n", argv[1]);
    return 3;
  }
  const std::vector<foon::ObjectNode> goals = goals_of(lab.foon, std::vector<std::string>(argv + 2, argv + argc));
  const std::vector<foon::AssignmentObject> course_kitchen = kitchen_of(course.foon);
  const std::vector<foon::AssignmentObject> lab_kitchen = kitchen_of(lab.foon);
  if (!folder.empty()) {
    write_list(folder + "/kitchen.json", lab_kitchen);
    std::vector<foon::AssignmentObject> goal_objects;
    for (const auto& goal : goals) goal_objects.push_back(foon::kitchen_spelled(foon::to_kitchen_object(goal)));
    write_list(folder + "/goals.json", goal_objects);
  }
  const foon::search::Problem course_problem(course.foon, course_kitchen, {}, {});
  const foon::search::Problem lab_problem(lab.foon, lab_kitchen, {}, {});
  std::printf(
      "%zu objects, %zu in the kitchen (course's model); %zu objects, %zu in the kitchen (level 3); %zu goals\n",
      course.foon.object_count(), course_kitchen.size(), lab.foon.object_count(), lab_kitchen.size(), goals.size());
  std::printf("%-14s %6s %14s %9s %14s %12s %10s\n", "method", "goals", "course trees", "skipping", "level-3 trees",
              "course steps", "l3 steps");
  foon::search::Options options;
  options.time_limit = 10;
  for (const auto& info : foon::search::methods()) {
    Tally tally;
    for (const auto& goal : goals) {
      const auto course_goal = course.foon.find_object(goal);
      const auto lab_goal = lab.foon.find_object(goal);
      if (!course_goal || !lab_goal) continue;
      ++tally.goals;
      const auto before = foon::search::find_task_tree(course_problem, *course_goal, info.method, options);
      const auto before_check = foon::search::check_tree(course_problem, *course_goal, before.units);
      if (before.outcome == foon::search::SearchResult::Outcome::found && before_check.executable) {
        ++tally.course_trees;
        tally.course_steps += before.units.size();
        // The same units (both FOONs are one store), checked where the lab's model tells objects apart.
        const auto again = foon::search::check_tree(lab_problem, *lab_goal, before.units);
        if (!again.executable) {
          ++tally.skipping;
          std::string lacking;
          for (const auto object : again.missing) lacking += " [" + foon::describe(lab.foon.object(object)) + "]";
          std::fprintf(stderr, "%s: %s skips:%s\n", info.name.c_str(), foon::describe(goal).c_str(),
                       lacking.empty() ? " (its goal is not made)" : lacking.c_str());
        }
      }
      const auto after = foon::search::find_task_tree(lab_problem, *lab_goal, info.method, options);
      const auto after_check = foon::search::check_tree(lab_problem, *lab_goal, after.units);
      if (after.outcome == foon::search::SearchResult::Outcome::found && after_check.executable) {
        ++tally.lab_trees;
        tally.lab_steps += after.units.size();
      }
    }
    std::printf("%-14s %6zu %14zu %9zu %14zu %12zu %10zu\n", info.name.c_str(), tally.goals, tally.course_trees,
                tally.skipping, tally.lab_trees, tally.course_steps, tally.lab_steps);
    std::fflush(stdout);
  }
  return 0;
}
