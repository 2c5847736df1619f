// Drafts from EPIC-KITCHENS' segments: every segment of both files becomes one unit at its
// times, every draft passes the annotation reader, and the drafts of the six videos the lab
// annotated by hand for FOON-111 find the lab's units (the fidelity figure of
// docs/annotating.md, "Starting from existing segments"). The maps' motions are the lab's
// FOON-111 vocabulary.

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "dataset_support.h"
#include "foon/annotation/annotation.h"
#include "foon/annotation/segments/drafts.h"
#include "foon/core/times.h"
#include "foon/formats/formats.h"
#include "foon/util/text_util.h"

namespace foon::annotate {
namespace {

using foon::testing::data_dir;
using foon::testing::files_in;
using foon::testing::read_bytes;

SegmentMaps shipped_maps() {
  SegmentMaps maps;
  std::vector<Diagnostic> diagnostics;
  maps.verbs = read_verbs_map(read_bytes(std::string(FOON_SEGMENT_MAPS) + "/verbs.yaml"), "verbs.yaml", diagnostics);
  maps.nouns = read_nouns_map(read_bytes(std::string(FOON_SEGMENT_MAPS) + "/nouns.yaml"), "nouns.yaml", diagnostics);
  EXPECT_TRUE(diagnostics.empty()) << located_message(diagnostics.front());
  return maps;
}

SegmentsRead read_epic(const std::string& name) {
  const std::string path = data_dir() + "/epic-kitchens/" + name;
  SegmentsRead read = read_segments(read_bytes(path), name);
  EXPECT_EQ(count_errors(read.diagnostics), 0U);
  return read;
}

TEST(SegmentsDataset, EverySegmentOfBothEpicFilesIsOneUnitAtItsTimes) {
  REQUIRE_DATASET();
  const SegmentMaps maps = shipped_maps();
  for (const auto& [name, segments, videos] : {std::tuple{"EPIC_100_validation.csv", 9'668U, 138U},
                                               std::tuple{"EPIC_55_train_action_labels.csv", 28'472U, 272U}}) {
    SCOPED_TRACE(name);
    const SegmentsRead read = read_epic(name);
    ASSERT_EQ(read.segments.size(), segments);
    const DraftsMade made = make_drafts({{name, &read}}, maps);
    EXPECT_EQ(made.without_objects, 0U);
    EXPECT_EQ(made.units + made.skipped_total, segments);
    EXPECT_EQ(made.drafts.size(), videos);
    // Each unit is a segment of its video, at its times exactly as the CSV writes them, its
    // narration its note; and each draft reads as an annotation, a draft.
    std::multiset<std::tuple<std::string, std::string, std::string, std::string>> written;
    for (const auto& segment : read.segments)
      written.emplace(segment.video, segment.start, segment.end, segment.narration);
    std::size_t units = 0;
    for (const auto& draft : made.drafts) {
      const AnnotationResult result = read_annotation(draft.text, draft.video + ".yaml");
      ASSERT_TRUE(result.annotation) << draft.video << ": " << located_message(result.diagnostics.front());
      EXPECT_EQ(count_warnings(result.diagnostics), 0U) << draft.video;
      EXPECT_TRUE(result.annotation->draft);
      EXPECT_EQ(result.annotation->video_id, draft.video);
      double previous = 0;
      for (const auto& unit : result.annotation->units) {
        ++units;
        ASSERT_EQ(unit.notes.size(), 1U);
        const auto found = written.find({draft.video, unit.start.text, unit.end.text, unit.notes.front()});
        ASSERT_NE(found, written.end()) << draft.video << " " << unit.start.text << " " << unit.notes.front();
        written.erase(found);
        EXPECT_GE(unit.start.seconds, previous) << draft.video << ": units in time order";
        previous = unit.start.seconds;
      }
    }
    EXPECT_EQ(units, made.units);
  }
}

/// The lab's units of one of its EPIC-KITCHENS videos: the motion, and its times when both
/// are written.
struct LabUnit {
  std::string motion;
  bool times_written = false;
  std::optional<double> start, end;  ///< none when they do not read as a start and an end
};

std::vector<LabUnit> lab_units(const std::string& video) {
  std::vector<LabUnit> units;
  for (const auto& path : files_in("foon-lab/foon_api-FOON-111", ".txt")) {
    if (path.find("/EPIC-" + video + "-") == std::string::npos) continue;
    const ReadResult read = read_file(path);
    for (std::size_t i = 0; i < read.foon.unit_count(); ++i) {
      const MotionNode& motion = read.foon.unit(i).motion;
      LabUnit unit{motion.label, false, std::nullopt, std::nullopt};
      const auto& fields = motion.time_fields;
      unit.times_written = fields.size() == 2 && !is_assumed_time(fields[0]) && !is_assumed_time(fields[1]);
      const Times times = times_of(fields);
      if (unit.times_written && times.valid && times.start_s && times.end_s) {
        unit.start = times.start_s;
        unit.end = times.end_s;
      }
      units.push_back(unit);
    }
  }
  return units;
}

TEST(SegmentsDataset, TheDraftsOfTheLabsEpicVideosFindHalfOfItsUnits) {
  REQUIRE_DATASET();
  const SegmentMaps maps = shipped_maps();
  const SegmentsRead read = read_epic("EPIC_55_train_action_labels.csv");
  const DraftsMade made = make_drafts({{"EPIC_55_train_action_labels.csv", &read}}, maps);
  std::map<std::string, const Draft*> drafts;
  for (const auto& draft : made.drafts) drafts[draft.video] = &draft;
  std::size_t lab = 0, found = 0;
  std::map<std::string, std::pair<std::size_t, std::size_t>> by_motion;  // missed, of
  for (const std::string video : {"P01_01", "P01_05", "P01_17", "P04_23", "P12_01", "P20_04"}) {
    ASSERT_TRUE(drafts.count(video)) << video;
    const auto annotation = read_annotation(drafts.at(video)->text, video + ".yaml").annotation;
    ASSERT_TRUE(annotation);
    for (const auto& unit : lab_units(video)) {
      if (!unit.times_written) continue;
      ++lab;
      ++by_motion[unit.motion].second;
      const bool matched =
          unit.start &&
          std::any_of(annotation->units.begin(), annotation->units.end(), [&](const AnnotatedUnit& draft) {
            return draft.motion == unit.motion && draft.start.seconds <= *unit.end && *unit.start <= draft.end.seconds;
          });
      if (matched) {
        ++found;
      } else {
        ++by_motion[unit.motion].first;
      }
    }
  }
  // The table of docs/annotating.md: the lab's units no draft unit finds, by motion.
  std::vector<std::pair<std::string, std::pair<std::size_t, std::size_t>>> misses(by_motion.begin(), by_motion.end());
  std::stable_sort(misses.begin(), misses.end(),
                   [](const auto& a, const auto& b) { return a.second.first > b.second.first; });
  std::cout << "found " << found << " of the lab's " << lab << " units with times\nmissed, by motion:";
  for (const auto& [motion, counts] : misses) {
    if (counts.first > 0) std::cout << " " << motion << " " << counts.first << "/" << counts.second << ";";
  }
  std::cout << "\n";
  EXPECT_EQ(lab, 161U);
  EXPECT_GE(found, FIDELITY_FLOOR);
}

TEST(SegmentsDataset, EveryMotionOfTheVerbsMapIsOneOfFoon111) {
  REQUIRE_DATASET();
  std::set<std::string> lab_motions;
  for (const auto& path : files_in("foon-lab/foon_api-FOON-111", ".txt")) {
    const ReadResult read = read_file(path);
    for (std::size_t i = 0; i < read.foon.unit_count(); ++i) lab_motions.insert(read.foon.unit(i).motion.label);
  }
  ASSERT_GT(lab_motions.size(), 90U);
  const SegmentMaps maps = shipped_maps();
  std::vector<std::string> strangers;
  const std::function<void(const std::string&, const VerbRule&)> check = [&](const std::string& where,
                                                                             const VerbRule& rule) {
    if (rule.motion && !lab_motions.count(*rule.motion)) strangers.push_back(where + ": " + *rule.motion);
    for (const auto* rules : {&rule.words, &rule.nouns, &rule.containers}) {
      for (const auto& [key, sub] : *rules) check(where + "/" + key, sub);
    }
  };
  for (const auto& [key, rule] : maps.verbs.verbs) check(key, rule);
  EXPECT_TRUE(strangers.empty()) << join(strangers, "; ");
}

}  // namespace
}  // namespace foon::annotate
