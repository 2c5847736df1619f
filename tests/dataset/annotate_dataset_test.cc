// Importing the lab's subgraphs into annotation YAML and annotating the result gives back
// the same units, times and flags.

#include "dataset_support.h"
#include "foon/annotation/annotation.h"
#include "foon/annotation/importer.h"
#include "foon/formats/formats.h"
#include "foon/formats/writers.h"
#include "foon/util/text_util.h"
#include "tests/support/string_keys.h"

namespace foon::annotate {
namespace {

using foon::testing::files_in;

/// The start and end of a motion, whichever notation it is written in.
std::string normalised_times(const MotionNode& motion) {
  std::vector<std::string> parts;
  if (motion.time_fields.size() == 2) parts = motion.time_fields;
  if (motion.time_fields.size() == 1) {
    std::string inside = motion.time_fields[0];
    if (!inside.empty() && inside.front() == '<') inside.erase(0, 1);
    if (!inside.empty() && inside.back() == '>') inside.pop_back();
    parts = split(inside, inside.find(',') != std::string::npos ? ',' : '-');
  }
  for (auto& part : parts) {
    if (to_lower(part).rfind("assume", 0) == 0) part = "assumed";
  }
  if (parts.size() == 1 && parts[0] == "assumed") parts.push_back("assumed");
  return join(parts, ",");
}

struct RoundTrip {
  std::size_t files = 0, identical_files = 0, units = 0, units_with_kept_times = 0;
  std::vector<std::string> failed;
};

RoundTrip round_trip(const std::string& folder) {
  RoundTrip trip;
  for (const auto& path : files_in(folder, ".txt")) {
    ++trip.files;
    const ReadResult original = read_file(path);
    std::vector<Diagnostic> diagnostics;
    const std::string yaml = to_annotation_yaml(original.foon, video_id_of(path), path, diagnostics);
    const AnnotationResult annotated = read_annotation(yaml, path + ".yaml");
    if (!annotated.annotation) {
      trip.failed.push_back(path.substr(path.find_last_of('/') + 1));
      continue;
    }
    const Foon again = to_subgraph(*annotated.annotation);
    bool same = again.unit_count() == original.foon.unit_count();
    for (std::size_t i = 0; same && i < again.unit_count(); ++i) {
      const auto& a = original.foon.unit(i);
      const auto& b = again.unit(i);
      ++trip.units;
      same = reference::unit_key(a, ObjectModel::level3) == reference::unit_key(b, ObjectModel::level3) &&
             a.motion.composite == b.motion.composite;
      for (std::size_t k = 0; same && k < a.inputs.size(); ++k)
        same = a.inputs[k].in_motion() == b.inputs[k].in_motion();
      for (std::size_t k = 0; same && k < a.outputs.size(); ++k)
        same = a.outputs[k].in_motion() == b.outputs[k].in_motion();
      if (same && normalised_times(a.motion) == normalised_times(b.motion)) ++trip.units_with_kept_times;
    }
    if (same)
      ++trip.identical_files;
    else
      trip.failed.push_back(path.substr(path.find_last_of('/') + 1));
  }
  return trip;
}

// All but one file come back unit for unit. 0018 has a unit with no output, which an
// annotation cannot express. The units whose times do not come back are those whose times
// are no annotation time: several ranges ("<1:54-1:57,1:58-2:01>"), "1:116", "3:0s7", or
// "4:21:50" read as h:mm:ss ending before "4:24"; the importer keeps them in a comment.
TEST(ImportPublicData, TheRevisedSubgraphsComeBackAsTheyWere) {
  REQUIRE_DATASET();
  const RoundTrip trip = round_trip("foon-lab/task-tree-generation/subgraphs/TXT");
  EXPECT_EQ(trip.files, 111u);
  EXPECT_EQ(trip.failed, (std::vector<std::string>{"0018-barbecue-style_country_ribs.txt"}));
  EXPECT_EQ(trip.units, 2466u);
  EXPECT_EQ(trip.units - trip.units_with_kept_times, 47u);
}

TEST(ImportPublicData, TheLabFilesWithIdsComeBackAsTheyWere) {
  REQUIRE_DATASET();
  const RoundTrip trip = round_trip("foon-lab/foon_api-FOON-111");
  EXPECT_EQ(trip.files, 111u);
  EXPECT_EQ(trip.failed, (std::vector<std::string>{"0018-barbecue-style_country_ribs.txt"}));
  EXPECT_EQ(trip.units - trip.units_with_kept_times, 20u);
}

}  // namespace
}  // namespace foon::annotate
