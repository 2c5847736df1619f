#include <gtest/gtest.h>

#include "foon/formats/detail/json_locator.h"
#include "foon/formats/formats.h"
#include "foon/formats/writers.h"
#include "test_support.h"

namespace foon {
namespace {

using testing::messages;

constexpr const char* lab_json = R"json([
    {
        "input_nodes": [
            {"label": "mixer", "states": ["off (ready)"], "ingredients": [], "container": "mixing bowl"},
            {"label": "bowl", "states": [], "ingredients": ["salt", "pepper"], "container": null}
        ],
        "motion_node": "turn on",
        "output_nodes": [
            {"label": "mixer", "states": ["on"], "ingredients": [], "container": "mixing bowl"}
        ]
    }
]
)json";

TEST(ReadJson, ReadsTheLabListShapeInTheAssignmentModel) {
  const ReadResult result = read_json(lab_json, "0001.json");
  EXPECT_TRUE(result.diagnostics.empty());
  EXPECT_EQ(result.format, Format::json_lab);
  ASSERT_EQ(result.foon.unit_count(), 1u);
  const auto& unit = result.foon.unit(0);
  EXPECT_EQ(unit.motion.label, "turn on");
  EXPECT_EQ(unit.inputs[0].states[1], (State{.label = "in", .related_object = "mixing bowl"}));
  EXPECT_EQ(unit.inputs[1].states[0],
            (State{.label = "contains", .ingredients = std::vector<std::string>{"salt", "pepper"}}));
  EXPECT_EQ(unit.inputs[1].line, 5u);
  EXPECT_EQ(write_json_lab(result.foon), write_json_lab(read_json(write_json_lab(result.foon), "again.json").foon));
}

TEST(ReadJson, ThisLibrarysShapeRoundTripsEverything) {
  const std::string text =
      "# Source:\thttp://x\n//\nO12\tonion\t1\t!\nS3\tin\t[bowl]\nS4\tcontains\t{a, b}\n"
      "M7\tpour*\t0:01\t0:05\trobot\t0.5\nO12\tonion\t0\n//\n";
  const ReadResult text_read = read_text(text, "v.txt");
  const std::string json = write_json(text_read.foon);
  const ReadResult json_read = read_json(json, "v.json");
  EXPECT_TRUE(json_read.diagnostics.empty()) << messages(json_read)[0];
  EXPECT_EQ(json_read.format, Format::json);
  ASSERT_EQ(json_read.foon.unit_count(), 1u);
  EXPECT_TRUE(json_read.foon.unit(0).same_content(text_read.foon.unit(0)));
  EXPECT_EQ(json_read.foon.unit(0).sources, text_read.foon.unit(0).sources);
  EXPECT_EQ(write_text(json_read.foon, Format::lab, {}), text);
}

TEST(ReadJson, AcceptsFoonApiStyleStartAndEndTimesAndObjectIngredients) {
  const char* text = R"({"functional_units": [{
    "input_nodes": [{"object_label": "bowl", "object_in_motion": 0,
                     "object_states": [{"state_label": "contains"}], "ingredients": ["salt"]}],
    "motion_node": {"motion_label": "pour", "start_time": "0:01", "end_time": "0:04"},
    "output_nodes": [{"object_label": "bowl"}]}]})";
  const ReadResult result = read_json(text, "api.json");
  EXPECT_TRUE(result.diagnostics.empty());
  const auto& unit = result.foon.unit(0);
  EXPECT_EQ(unit.motion.time_fields, (std::vector<std::string>{"0:01", "0:04"}));
  EXPECT_EQ(unit.inputs[0].states[0].ingredients, std::vector<std::string>{"salt"});
}

// A unit of this library's JSON, with what goes after its "output_nodes".
std::string unit_with(const std::string& rest) {
  return R"({"header_comments": ["# Source:\thttps://example.org/v.mp4"], "functional_units": [{
    "input_nodes": [{"object_label": "onion"}],
    "motion_node": {"motion_label": "chop", "time_fields": ["<0:12,0:41>"]},
    "output_nodes": [{"object_label": "onion", "object_states": [{"state_label": "chopped"}]}])" +
         rest + "}]}";
}

TEST(ReadJson, AFileWithoutDemonstrationsSeesItsUnitsAtTheirOwnTimesInItsOneVideo) {
  const ReadResult result = read_json(unit_with(""), "old.json");
  ASSERT_TRUE(result.diagnostics.empty()) << messages(result)[0];
  EXPECT_EQ(result.foon.unit(0).sources,
            (std::vector<Provenance>{{"old.json", 1, "old", "https://example.org/v.mp4", {"<0:12,0:41>"}}}));
}

TEST(ReadJson, DemonstrationsGiveEachSourceItsVideoAndTimes) {
  const ReadResult result = read_json(unit_with(R"(,
    "sources": [{"file": "a.yaml", "line": 5, "video": "a"}, {"file": "b.txt", "line": 9, "video": "b"}],
    "demonstrations": [
      {"video": "https://example.org/a", "video_id": "a", "start": "0:12", "end": null, "at": "a.yaml:5"},
      {"video": "b.txt", "video_id": "b", "start": null, "end": null, "time_fields": ["<1-2,3-4>"], "at": "b.txt:9"}])"),
                                      "new.json");
  ASSERT_TRUE(result.diagnostics.empty()) << messages(result)[0];
  EXPECT_EQ(result.foon.unit(0).sources,
            (std::vector<Provenance>{{"a.yaml", 5, "a", "https://example.org/a", {"0:12", "Assumed"}},
                                     {"b.txt", 9, "b", "", {"<1-2,3-4>"}}}));  // its own file: no video
}

TEST(ReadJson, DemonstrationsWithoutSourcesSayWhereTheyWereWrittenDown) {
  const ReadResult result = read_json(unit_with(R"(,
    "demonstrations": [{"video": "v", "video_id": "x", "start": "1:02:03.5", "end": "1:02:04", "at": "dir:a/x.yaml:12"}])"),
                                      "d.json");
  ASSERT_TRUE(result.diagnostics.empty()) << messages(result)[0];
  EXPECT_EQ(result.foon.unit(0).sources,
            (std::vector<Provenance>{{"dir:a/x.yaml", 12, "x", "v", {"1:02:03.5", "1:02:04"}}}));
}

TEST(ReadJson, DemonstrationsOneASourceAndTimesThatAreTimes) {
  EXPECT_EQ(messages(read_json(unit_with(R"(,
    "sources": [{"file": "a.yaml", "line": 5, "video": "a"}],
    "demonstrations": [])"),
                               "n.json")),
            std::vector<std::string>{"test: error: n.json:6:23: the unit has 1 source and 0 demonstrations: there is "
                                     "one demonstration a source"});
  // None at all: the unit is seen where it stands, as in a file that keeps none.
  const ReadResult none = read_json(unit_with(R"(,
    "demonstrations": [])"),
                                    "e.json");
  EXPECT_EQ(none.foon.unit(0).sources,
            (std::vector<Provenance>{{"e.json", 1, "e", "https://example.org/v.mp4", {"<0:12,0:41>"}}}));
  EXPECT_EQ(messages(read_json(
                unit_with("").replace(unit_with("").find("[\"<0:12,0:41>\"]"), 15, "[\"1\", \"2\", \"3\"]"), "m.json")),
            (std::vector<std::string>{"test: error: m.json:3:60: a motion has at most two time fields (a start and an "
                                      "end)"}));
  EXPECT_EQ(messages(read_json(unit_with(R"(,
    "demonstrations": [{"video": "v", "start": "soon"}])"),
                               "t.json")),
            std::vector<std::string>{"test: error: t.json:5:48: \"soon\" is not a time: write m:ss, mm:ss, h:mm:ss or "
                                     "seconds, or null"});
}

TEST(ReadJson, SyntaxErrorsNameLineAndColumn) {
  EXPECT_EQ(messages(read_json("[\n  {\"a\": 1,,}\n]", "s.json")),
            std::vector<std::string>{"test: error: s.json:2:11: invalid JSON: syntax error while parsing object key - "
                                     "unexpected ','; expected string literal"});
}

TEST(ReadJson, ShapeErrorsNameTheValuesPlace) {
  const char* text = "[\n  {\"input_nodes\": [{\"states\": []}],\n   \"output_nodes\": [],\n   \"motion\": \"x\"}\n]\n";
  EXPECT_EQ(messages(read_json(text, "shape.json")),
            (std::vector<std::string>{
                "test: warning: shape.json:4:14: unknown key \"motion\" is ignored",
                "test: error: shape.json:2:20: missing \"label\"",
                "test: warning: shape.json:3:20: functional unit has no output object",
                "test: error: shape.json:2:3: missing \"motion_node\"",
            }));
}

TEST(ReadJson, ATopLevelOfAnotherShapeIsAnError) {
  EXPECT_EQ(messages(read_json("{\"units\": []}", "o.json")),
            std::vector<std::string>{"test: error: o.json:1:1: expected a list of functional units or an object with "
                                     "\"functional_units\""});
}

TEST(ReadJson, AKeyWrittenTwiceIsAnError) {
  const std::string text =
      "[{\"input_nodes\": [], \"motion_node\": \"a\",\n \"motion_node\": \"b\", \"output_nodes\": []}]";
  const auto found = messages(read_json(text, "d.json"));
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found[0],
            "test: error: d.json:2:17: key \"motion_node\" is written twice in one object (first on line 1); "
            "only one value can be kept");
}

TEST(ReadJson, ALabelWithAControlCharacterOrATabIsAnError) {
  EXPECT_EQ(
      messages(read_json("[{\"input_nodes\": [], \"motion_node\": \"a\\u0000b\", \"output_nodes\": []}]", "c.json")),
      (std::vector<std::string>{"test: warning: c.json:1:18: functional unit has no input object",
                                "test: warning: c.json:1:65: functional unit has no output object",
                                "test: error: c.json:1:37: the string holds the control character U+0000 (NUL) at "
                                "character 2, which no label may hold"}));
  const auto tab =
      messages(read_json("[{\"input_nodes\": [], \"motion_node\": \"a\\tb\", \"output_nodes\": []}]", "t.json"));
  EXPECT_EQ(tab.back(), "test: error: t.json:1:37: the string holds a tab (FOON text cannot hold it)");
}

TEST(ReadJson, StopsReportingAfterTwentyErrors) {
  std::string text = "[1";
  for (int i = 0; i < 49; ++i) text += ",1";
  text += "]";
  const auto found = messages(read_json(text, "n.json"));
  ASSERT_EQ(found.size(), 21u);
  EXPECT_EQ(found[20], "test: error: n.json:1:42: too many errors: the rest are not reported");
}

TEST(JsonLocator, FindsValuesByPointerInLargeDocuments) {
  std::string text = "{\"a\": [";
  for (int i = 0; i < 1000; ++i) text += std::string(i ? "," : "") + "\n {\"b\": " + std::to_string(i) + "}";
  text += "]}";
  const JsonLocator locator(text);
  EXPECT_EQ(locator.find("/a/999/b").line, 1001u);
  EXPECT_EQ(locator.find("/a/999/b").column, 8u);
  EXPECT_EQ(locator.find("/a/0").line, 2u);
  EXPECT_EQ(locator.find("/nowhere").line, 1u);
}

}  // namespace
}  // namespace foon

namespace foon {
namespace {

// FGA's JSON as FOON_graph_analyser writes it: strings for the flags, ingredients per
// object, times as start and end, the videos in "source". It reads without a word.
TEST(ReadJson, FgasShapeReadsWithoutAWarning) {
  const std::string fga = R"({"functional_units": [{"input_nodes": [
      {"object_id": 12, "object_label": "baking tray", "object_states": [{"state_id": 16, "state_label": "clean"}],
       "ingredients": [], "object_in_motion": "0", "has_portions": "False"}],
    "motion_node": {"motion_id": 82, "motion_label": "spread*", "start_time": "0:25", "end_time": "0:27"},
    "output_nodes": [
      {"object_id": 12, "object_label": "baking tray", "object_states": [{"state_id": 57, "state_label": "greased"}],
       "ingredients": ["butter"], "object_in_motion": "1", "has_portions": "False"}]}],
   "source": ["https://example.org/muffins"]})";
  const ReadResult result = read_json(fga, "fga.json");
  EXPECT_TRUE(result.diagnostics.empty()) << result.diagnostics.front().message;
  EXPECT_EQ(write_foon(result.foon, Format::lab),
            "# Source:\thttps://example.org/muffins\n//\nO12\tbaking tray\t0\nS16\tclean\nM82\tspread*\t0:25\t0:27\n"
            "O12\tbaking tray\t1\nS57\tgreased\t{butter}\n//\n");
}

// Our JSON has FGA's shape, and what FGA's lacks is in keys of its own: it reads back as
// it was, ids and motion flags that the input did not have included.
TEST(WriteJson, HasFgasShapeAndReadsBackWithNothingMadeUp) {
  const std::string text =
      "# Source:\thttps://example.org/a\n//\nO\tonion\nS\tchopped\nS\tin\t[bowl]\n"
      "M\tpour*\nO\tbowl\nS\tcontains\t{onion}\n//\n";
  const ReadResult read = read_text(text, "a.txt");
  const std::string json = write_json(read.foon);
  EXPECT_NE(json.find(R"("object_in_motion": "0")"), std::string::npos);
  EXPECT_NE(json.find(R"("motion_label": "pour*")"), std::string::npos);
  EXPECT_NE(json.find(R"("source": [)"), std::string::npos);
  const ReadResult again = read_json(json, "a.json");
  EXPECT_TRUE(again.diagnostics.empty());
  EXPECT_EQ(write_foon(again.foon, Format::idless), text);
  EXPECT_FALSE(again.foon.unit(0).inputs[0].id);
  EXPECT_FALSE(again.foon.unit(0).inputs[0].motion_flag);
}

}  // namespace
}  // namespace foon
