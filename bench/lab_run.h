#pragma once
/// The lab run: retrieval on the lab's own FOON. The 111 videos of FOON-111 merged as
/// foon-merge merges them; the kitchen is every object that no unit makes; the goals are
/// the videos' final products. The dataset tests check what each method finds there, the
/// benchmarks time it, and docs/retrieval.md reports both.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "foon/core/foon.h"
#include "foon/core/identity.h"

namespace foon::bench {

struct LabRun {
  Foon foon;  ///< the merged FOON, in the assignment model (as foon-retrieve reads it)
  std::vector<AssignmentObject> kitchen;
  /// The distinct final products, objects of foon, in the order of the first video that
  /// ends in each.
  std::vector<std::size_t> goals;
  std::size_t videos = 0;
};

/// The object a video's subgraph ends in: of its last unit's outputs, one that no unit of
/// the video takes in, the one with the most ingredients when several are (the first of
/// those); nullopt when the video uses every output again.
std::optional<std::size_t> final_product(const Foon& video);

/// The lab run of the videos (*.txt) in the folder: merged once, their labels normalised
/// as foon-merge does (without its census of likely duplicates, which only warns).
LabRun lab_run(const std::string& videos_folder);

}  // namespace foon::bench
