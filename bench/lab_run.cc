#include "lab_run.h"

#include <algorithm>
#include <filesystem>

#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/merge/merge.h"

namespace foon::bench {

namespace {

Foon merged_as_the_tool_merges(const std::vector<std::string>& files) {
  merge::MergeOptions options;
  options.find_likely_duplicates = false;
  options.count_labels = false;
  Foon merged = merge::merge_files(files, options).foon;
  // As foon-retrieve reads it: in the FOON's own model (the lab's files: level 3).
  merged.set_model(own_object_model(merged));
  merged.build_index();
  return merged;
}

}  // namespace

std::optional<std::size_t> final_product(const Foon& video) {
  if (video.unit_count() == 0) return std::nullopt;
  std::optional<std::size_t> product;
  std::size_t most_ingredients = 0;
  for (const auto object : video.unit_outputs(video.unit_count() - 1)) {
    if (!video.consumers(object).empty()) continue;
    const std::size_t ingredients = to_assignment_object(video.object(object)).ingredients.size();
    if (!product || ingredients > most_ingredients) {
      product = object;
      most_ingredients = ingredients;
    }
  }
  return product;
}

LabRun lab_run(const std::string& videos_folder) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(videos_folder)) {
    if (entry.is_regular_file() && entry.path().extension() == ".txt") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  LabRun run;
  run.videos = files.size();
  run.foon = merged_as_the_tool_merges(files);
  for (std::size_t object = 0; object < run.foon.object_count(); ++object) {
    if (!run.foon.producers(object).empty()) continue;
    // As a kitchen file would say it, relations and all (formats.md).
    const ObjectNode node = run.foon.object(object);
    run.kitchen.push_back(kitchen_spelled(run.foon.model() == ObjectModel::assignment ? to_assignment_object(node)
                                                                                      : to_kitchen_object(node)));
  }
  for (const auto& file : files) {
    // Merged alone, a video's labels are normalised as in the merge of all of them.
    const Foon video = merged_as_the_tool_merges({file});
    const auto product = final_product(video);
    if (!product) continue;
    const auto goal = run.foon.find_object(video.object(*product));
    if (goal && std::find(run.goals.begin(), run.goals.end(), *goal) == run.goals.end()) run.goals.push_back(*goal);
  }
  return run;
}

}  // namespace foon::bench
