// The lab's own formats both ways: FGA's JSON reads as FGA's text of the same FOON, and
// this toolchain's JSON has FGA's shape and reads back as what was written.

#include <nlohmann/json.hpp>

#include "dataset_support.h"
#include "foon/formats/formats.h"
#include "foon/formats/vocabulary.h"
#include "foon/formats/writers.h"
#include "foon/merge/merge.h"
#include "foon/util/text_util.h"

namespace foon {
namespace {

using testing::data_dir;
using testing::files_in;
using testing::read_bytes;

std::string fga(const std::string& name) {
  return data_dir() + "/foon-lab/fga-json/" + name;
}

/// An object as FGA's text writer keeps it: ingredients only on a "contains" state, which
/// it always writes with its list ("contains\t{}") and without a related object.
ObjectNode as_fga_text_keeps_it(ObjectNode node, std::size_t& dropped, std::size_t& dropped_related) {
  for (auto& state : node.states) {
    if (state.label == "contains") {
      if (!state.ingredients) state.ingredients.emplace();
      dropped_related += state.related_object.has_value();
      state.related_object.reset();
    } else if (state.ingredients) {
      dropped += state.ingredients->size();
      state.ingredients.reset();
    }
  }
  return node;
}

TEST(LabFormats, FgasJsonReadsAsFgasTextOfTheSameFoon) {
  REQUIRE_DATASET();
  const ReadResult json = read_file(fga("universal-FOON-111.json"));
  const ReadResult text = read_file(fga("universal-FOON-111.txt"));
  // Its only warnings: the 5 empty ingredients that the lab's trailing commas left
  // ("{...,whipped cream,}"), which are not kept, as in FOON text.
  ASSERT_EQ(json.diagnostics.size(), 5u);
  for (const auto& diagnostic : json.diagnostics) EXPECT_EQ(diagnostic.message, "empty ingredient is not kept");
  ASSERT_EQ(json.foon.unit_count(), 2211u);
  ASSERT_EQ(text.foon.unit_count(), 2211u);
  std::size_t dropped = 0, dropped_related = 0;
  for (std::size_t i = 0; i < json.foon.unit_count(); ++i) {
    FunctionalUnit from_json = json.foon.unit(i);
    const FunctionalUnit from_text = text.foon.unit(i);
    for (auto* side : {&from_json.inputs, &from_json.outputs}) {
      for (auto& node : *side) node = as_fga_text_keeps_it(node, dropped, dropped_related);
    }
    EXPECT_EQ(from_json.inputs, from_text.inputs) << "unit " << i;
    EXPECT_EQ(from_json.outputs, from_text.outputs) << "unit " << i;
    EXPECT_EQ(from_json.motion.label, from_text.motion.label) << "unit " << i;
    EXPECT_EQ(from_json.motion.composite, from_text.motion.composite) << "unit " << i;
    EXPECT_EQ(from_json.motion.id, from_text.motion.id) << "unit " << i;
  }
  // What FGA's text writer drops ("S107 seasoned {salt,black pepper}" is written
  // "S107 seasoned"), and its JSON keeps.
  EXPECT_EQ(dropped, 465u);
  EXPECT_EQ(dropped_related, 16u);  // "contains [parchment paper]", ...
  // FGA's list of videos becomes the "# Source:" comments.
  EXPECT_EQ(json.foon.header_comments.size(), 58u);
}

/// Checks one node against FGA's shape (fga-json/SOURCE.md): the keys FGA writes, with
/// its value types.
void expect_fga_object(const nlohmann::json& node) {
  ASSERT_TRUE(node.is_object());
  EXPECT_TRUE(node["object_id"].is_number_integer());
  EXPECT_TRUE(node["object_label"].is_string());
  EXPECT_TRUE(node["ingredients"].is_array());
  EXPECT_TRUE(node["object_in_motion"] == "0" || node["object_in_motion"] == "1");
  EXPECT_EQ(node["has_portions"], "False");
  ASSERT_TRUE(node["object_states"].is_array());
  for (const auto& state : node["object_states"]) {
    EXPECT_TRUE(state["state_id"].is_number_integer());
    EXPECT_TRUE(state["state_label"].is_string());
    if (state.contains("relative_object")) {
      EXPECT_TRUE(state["relative_object"].is_string());
    }
  }
}

TEST(LabFormats, OurJsonHasFgasShapeAndReadsBackAsTheLabMerge) {
  REQUIRE_DATASET();
  std::vector<std::string> files = files_in("foon-lab/foon_api-FOON-111", ".txt");
  const merge::MergeResult merged = merge::merge_files(files, {});
  const std::string written = write_foon(merged.foon, Format::json);
  const auto document = nlohmann::json::parse(written);
  ASSERT_TRUE(document["functional_units"].is_array());
  EXPECT_TRUE(document["source"].is_array());
  for (const auto& unit : document["functional_units"]) {
    for (const char* side : {"input_nodes", "output_nodes"}) {
      for (const auto& node : unit[side]) expect_fga_object(node);
    }
    const auto& motion = unit["motion_node"];
    EXPECT_TRUE(motion["motion_id"].is_number_integer());
    EXPECT_TRUE(motion["motion_label"].is_string());
    EXPECT_TRUE(motion["start_time"].is_string());
    EXPECT_TRUE(motion["end_time"].is_string());
  }
  const ReadResult again = read_json(written, "universal.json");
  for (const auto& diagnostic : again.diagnostics) {  // 0018's unit without an output, as in the text
    EXPECT_EQ(diagnostic.message, "functional unit has no output object");
  }
  ASSERT_EQ(again.foon.unit_count(), merged.foon.unit_count());
  EXPECT_EQ(write_foon(again.foon, Format::lab), write_foon(merged.foon, Format::lab));
  for (std::size_t i = 0; i < merged.foon.unit_count(); ++i) {
    ASSERT_TRUE(again.foon.unit(i).same_content(merged.foon.unit(i))) << "unit " << i;
    ASSERT_EQ(again.foon.unit(i).sources.size(), merged.foon.unit(i).sources.size());
  }
}

}  // namespace
}  // namespace foon

namespace foon {
namespace {

// The index files (--write-index) of the lab's 111 files hold no empty label: "S on []"
// (0005) and the trailing commas of 0071 and 0083 are not kept.
TEST(LabFormats, TheIndexOfTheLabFilesHoldsNoEmptyLabel) {
  REQUIRE_DATASET();
  const merge::MergeResult merged = merge::merge_files(files_in("foon-lab/foon_api-FOON-111", ".txt"), {});
  Vocabulary vocabulary = merge::vocabulary_of(merged, {});
  WriteOptions options;
  options.vocabulary = &vocabulary;
  (void)write_foon(merged.foon, Format::lab, options);
  std::size_t entries = 0;
  for (const auto kind : {VocabularyKind::object, VocabularyKind::state, VocabularyKind::motion}) {
    for (const auto& entry : vocabulary.entries(kind)) {
      EXPECT_FALSE(trim(entry.label).empty()) << vocabulary_kind_name(kind) << " " << entry.id;
      ++entries;
    }
  }
  EXPECT_GT(entries, 700u);
}

}  // namespace
}  // namespace foon
