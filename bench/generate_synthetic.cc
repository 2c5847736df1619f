// Writes a synthetic FOON corpus for scale measurements:
//   foon-synthetic UNITS FOLDER
// FOLDER gets one id-less subgraph file a video (video-N.txt, 20 units each), and, for
// foon-retrieve, goals.json (the last video's deepest product: the object made at the
// end of its longest chain of steps) and kitchen.json: what that video starts from (its
// inputs that no step before them made). The search has the whole FOON to go through; the
// goal can be made from that kitchen whatever loops the other videos close.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "foon/core/identity.h"
#include "foon/formats/formats.h"
#include "synthetic_foon.h"

namespace {

nlohmann::json as_json(const foon::AssignmentObject& object) {
  return {{"label", object.label},
          {"states", object.states},
          {"ingredients", object.ingredients},
          {"container", object.container ? nlohmann::json(*object.container) : nlohmann::json(nullptr)}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: foon-synthetic UNITS FOLDER\n";
    return 2;
  }
  const std::size_t units = std::stoul(argv[1]);
  const std::filesystem::path folder = argv[2];
  std::filesystem::create_directories(folder);
  foon::ObjectKeys keys(foon::ObjectModel::assignment);
  const auto key = [&](const foon::ObjectNode& object) { return keys.key(object); };
  using Key = std::vector<std::uint32_t>;
  std::map<Key, foon::ObjectNode> start;  // the last video's starting inputs
  foon::ObjectNode goal;
  for (const auto& video : foon::bench::synthetic_videos(units)) {
    std::ofstream(folder / video.name, std::ios::binary) << video.text;
    const auto read = foon::read_text(video.text, video.name, foon::ObjectModel::assignment);
    std::map<Key, std::size_t> depth_here;  // objects made in this video: steps to make them
    std::size_t deepest = 0;
    start.clear();
    for (const auto& unit : read.foon.all_units()) {
      std::size_t depth = 1;
      for (const auto& object : unit.inputs) {
        const auto made_before = depth_here.find(key(object));
        if (made_before == depth_here.end()) {
          start.emplace(key(object), object);
        } else {
          depth = std::max(depth, made_before->second + 1);
        }
      }
      for (const auto& object : unit.outputs) depth_here.emplace(key(object), depth);
      if (depth > deepest && !start.count(key(unit.outputs.back()))) {
        deepest = depth;
        goal = unit.outputs.back();
      }
    }
  }
  nlohmann::json kitchen = nlohmann::json::array();
  for (const auto& [object_key, object] : start) kitchen.push_back(as_json(foon::to_assignment_object(object)));
  std::ofstream(folder / "kitchen.json") << kitchen.dump(1) << "\n";
  std::ofstream(folder / "goals.json") << nlohmann::json::array({as_json(foon::to_assignment_object(goal))}).dump(1)
                                       << "\n";
  return 0;
}
