// Writes a synthetic FOON corpus for scale measurements:
//   foon-synthetic UNITS FOLDER
// FOLDER gets one id-less subgraph file a video (video-N.txt, 20 units each), and, for
// foon-retrieve, kitchen.json (every object that no unit makes) and goals.json (what the
// last unit makes).

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "foon/formats.h"
#include "foon/identity.h"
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
  std::set<std::string> made;                       // keys of objects some unit outputs
  std::map<std::string, foon::ObjectNode> needed;   // inputs, by key
  foon::ObjectNode goal;
  for (const auto& video : foon::bench::synthetic_videos(units)) {
    std::ofstream(folder / video.name, std::ios::binary) << video.text;
    const auto read = foon::read_text(video.text, video.name, foon::ObjectModel::assignment);
    for (const auto& unit : read.foon.units()) {
      for (const auto& object : unit.outputs) made.insert(foon::object_key(object, foon::ObjectModel::assignment));
      for (const auto& object : unit.inputs) needed.emplace(foon::object_key(object, foon::ObjectModel::assignment), object);
      goal = unit.outputs.back();
    }
  }
  nlohmann::json kitchen = nlohmann::json::array();
  for (const auto& [key, object] : needed) {
    if (!made.count(key)) kitchen.push_back(as_json(foon::to_assignment_object(object)));
  }
  std::ofstream(folder / "kitchen.json") << kitchen.dump(1) << "\n";
  std::ofstream(folder / "goals.json") << nlohmann::json::array({as_json(foon::to_assignment_object(goal))}).dump(1) << "\n";
  return 0;
}
