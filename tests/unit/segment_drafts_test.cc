// Drafts from segments: the maps' choices, the drafts' units and marks, the same drafts
// from each format, and the drafts written all together or none, never over a file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "foon/annotation/annotation.h"
#include "foon/annotation/draft_marks.h"
#include "foon/annotation/segments/draft_run.h"
#include "foon/annotation/segments/drafts.h"
#include "foon/formats/writers.h"
#include "foon/util/atomic_file.h"
#include "foon/util/text_util.h"

namespace foon::annotate {
namespace {

/// Each diagnostic as FILE:LINE:COL: sentence.
std::vector<std::string> messages(const std::vector<Diagnostic>& diagnostics) {
  std::vector<std::string> said;
  for (const auto& d : diagnostics) said.push_back(located_message(d));
  return said;
}

SegmentMaps maps_of(const std::string& verbs, const std::string& nouns) {
  SegmentMaps maps;
  std::vector<Diagnostic> diagnostics;
  maps.verbs = read_verbs_map(verbs, "verbs.yaml", diagnostics);
  maps.nouns = read_nouns_map(nouns, "nouns.yaml", diagnostics);
  EXPECT_TRUE(diagnostics.empty()) << messages(diagnostics)[0];
  return maps;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

SegmentMaps shipped_maps() {
  return maps_of(file_text(std::string(FOON_SEGMENT_MAPS) + "/verbs.yaml"),
                 file_text(std::string(FOON_SEGMENT_MAPS) + "/nouns.yaml"));
}

const char* small_verbs = R"(classes:
  EPIC-KITCHENS-55: [take, put, cut]
skip: [look]
words: {grab: take, slice: cut, put-in: put}
verbs:
  take: pick-and-place
  put:
    motion: pick-and-place
    into: true
    nouns:
      seasoning: {motion: sprinkle}
    containers:
      appliance: {motion: put inside}
  cut:
    motion: cut
    after: [cut]
    tool: knife
    words:
      slice: {motion: slice, after: [sliced]}
)";
const char* small_nouns = R"(classes:
  EPIC-KITCHENS-55: [pan, salt, board:chopping, meat]
parts: [piece]
nouns:
  pan: {label: cooking pan, class: cookware}
  salt: {label: salt, class: seasoning}
  board:chopping: {label: cutting board, class: utensil}
  meat: {label: meat, class: meat}
  oven: {label: oven, class: appliance}
)";

TEST(VerbsMap, FindsAVerbAsTheWordThenItsWordsThenItsClassThenItsHead) {
  const SegmentMaps maps = maps_of(small_verbs, small_nouns);
  EXPECT_EQ(*choose_verb(maps.verbs, "take", "").rule.motion, "pick-and-place");
  EXPECT_EQ(*choose_verb(maps.verbs, "grab", "").rule.motion, "pick-and-place");       // words
  EXPECT_EQ(*choose_verb(maps.verbs, "fetch", "take").rule.motion, "pick-and-place");  // its class
  EXPECT_EQ(*choose_verb(maps.verbs, "take-from", "").rule.motion, "pick-and-place");  // its head
  const VerbChoice slice = choose_verb(maps.verbs, "slice-into", "cut");               // the word's entry within cut
  EXPECT_EQ(*slice.rule.motion, "slice");
  EXPECT_EQ(*slice.rule.after, std::vector<std::string>{"sliced"});
  EXPECT_EQ(*slice.rule.tool, "knife");  // kept from cut
  EXPECT_EQ(choose_verb(maps.verbs, "look-at", "").kind, VerbChoice::Kind::skipped);
  EXPECT_EQ(choose_verb(maps.verbs, "juggle", "").kind, VerbChoice::Kind::unknown);
  const VerbRule put = choose_verb(maps.verbs, "put", "").rule;
  EXPECT_EQ(*apply_classes(put, "seasoning", "").motion, "sprinkle");
  EXPECT_EQ(*apply_classes(put, "meat", "appliance").motion, "put inside");
  EXPECT_EQ(*apply_classes(put, "meat", "cookware").motion, "pick-and-place");
}

TEST(NounsMap, GivesLabelsAsTheyReadAndClassesByTheNounItsClassOrItsHead) {
  const SegmentMaps maps = maps_of(small_verbs, small_nouns);
  const auto noun = [&](const std::string& word, const std::string& class_key = "") {
    const NounChoice choice = choose_noun(maps.nouns, word, class_key);
    return std::tuple{choice.entry.label, choice.entry.kind, choice.known};
  };
  EXPECT_EQ(noun("pan"), std::tuple("cooking pan", "cookware", true));
  EXPECT_EQ(noun("board:cutting", "board:chopping"), std::tuple("cutting board", "utensil", true));
  EXPECT_EQ(noun("cutting board"), std::tuple("cutting board", "utensil", true));  // a narration's, by label
  EXPECT_EQ(noun("piece:meat", "meat"), std::tuple("meat", "meat", true));         // a part
  EXPECT_EQ(noun("pan:frying"), std::tuple("frying pan", "cookware", true));       // its head
  EXPECT_EQ(noun("sea salt"), std::tuple("sea salt", "seasoning", true));          // a narration's head
  EXPECT_EQ(noun("lid:pepper:container"), std::tuple("pepper container lid", "", false));
  EXPECT_EQ(noun_as_it_reads("oil:olive"), "olive oil");
}

TEST(SegmentMaps, ABrokenMapIsAnErrorAtItsLine) {
  std::vector<Diagnostic> diagnostics;
  read_verbs_map("verbs:\n  take: {motion: pick-and-place, intoo: true}\n  put: {into: true}\nskp: []\n", "v.yaml",
                 diagnostics);
  read_nouns_map("nouns: [pan]\n", "n.yaml", diagnostics);
  read_verbs_map("verbs: {a: [\n", "bad.yaml", diagnostics);
  const auto said = messages(diagnostics);
  ASSERT_EQ(said.size(), 5U);
  EXPECT_EQ(said[0], "v.yaml:4:1: unknown key 'skp' in the verbs map; did you mean 'skip'?");
  EXPECT_EQ(said[1], "v.yaml:2:34: unknown key 'intoo' in 'take'; did you mean 'into'?");
  EXPECT_EQ(said[2], "v.yaml: the verb 'put' of the verbs map has no motion");
  EXPECT_EQ(said[3], "n.yaml:1:8: 'nouns' must map each noun to its label and class");
  EXPECT_EQ(said[4].rfind("bad.yaml:2:1: invalid YAML", 0), 0U) << said[4];
}

const std::string epic55_header =
    "uid,participant_id,video_id,narration,start_timestamp,stop_timestamp,start_frame,stop_frame,verb,verb_class,"
    "noun,noun_class,all_nouns,all_noun_classes\n";

DraftsMade drafts_of(const std::string& text, const SegmentMaps& maps) {
  const SegmentsRead read = read_segments(text, "s");
  EXPECT_EQ(count_errors(read.diagnostics), 0U) << messages(read.diagnostics)[0];
  return make_drafts({{"segments.csv", &read}}, maps);
}

TEST(Drafts, OneUnitASegmentInTimeOrderMarkedWithWhatItCannotSay) {
  const SegmentMaps maps = maps_of(small_verbs, small_nouns);
  const DraftsMade made = drafts_of(
      epic55_header +
          "1,P01,P01_01,put salt into pan,00:00:09.00,00:00:10.00,1,2,put,1,salt,1,\"['salt', 'pan']\",\"[1, 0]\"\n"
          "0,P01,P01_01,slice meat,00:00:02.50,00:00:08.00,1,2,slice,2,meat,3,['meat'],[3]\n"
          "2,P01,P01_01,look at pan,00:00:11.00,00:00:12.00,1,2,look,9,pan,0,['pan'],[0]\n"
          "3,P01,P01_01,juggle "
          "<script>alert(1)</script>,00:00:13.00,00:00:14.00,1,2,juggle,9,\"\"\"x\"\"\",0,\"['\"\"x\"\"']\","
          "[9]\n"
          "4,P01,P01_02,put meat,00:00:01.00,00:00:02.00,1,2,put,1,meat,3,['meat'],[3]\n",
      maps);
  ASSERT_EQ(made.drafts.size(), 2U);
  EXPECT_EQ(made.segments, 5U);
  EXPECT_EQ(made.units, 4U);
  EXPECT_EQ(made.skipped_total, 1U);
  EXPECT_EQ(made.skipped.at("look"), 1U);
  const AnnotationResult read = read_annotation(made.drafts[0].text, "P01_01.yaml");
  ASSERT_TRUE(read.annotation) << messages(read.diagnostics)[0];
  EXPECT_TRUE(read.diagnostics.empty()) << messages(read.diagnostics)[0];
  const Annotation& draft = *read.annotation;
  EXPECT_TRUE(draft.draft);
  ASSERT_EQ(draft.units.size(), 3U);
  const AnnotatedUnit& slice = draft.units[0];  // in time order
  EXPECT_EQ(slice.motion, "slice");
  EXPECT_EQ(slice.start.text, "00:00:02.50");
  EXPECT_EQ(slice.notes, std::vector<std::string>{"slice meat"});
  EXPECT_EQ(slice.todo, std::vector<std::string>{"input states"});
  ASSERT_EQ(slice.outputs.size(), 2U);
  EXPECT_EQ(slice.outputs[0].node.label, "meat");
  EXPECT_EQ(slice.outputs[0].node.states.at(0).label, "sliced");
  EXPECT_EQ(slice.outputs[1].node.label, "knife");  // the tool the motion moves
  EXPECT_EQ(slice.outputs[1].node.motion_flag, 1);
  const AnnotatedUnit& sprinkle = draft.units[1];
  EXPECT_EQ(sprinkle.motion, "sprinkle");  // put + a seasoning
  EXPECT_EQ(sprinkle.todo, std::vector<std::string>{"input states"});
  EXPECT_EQ(state_text(sprinkle.outputs[0].node.states.at(0)), "in [cooking pan]");
  EXPECT_EQ(state_text(sprinkle.outputs[1].node.states.at(0)), "contains {salt}");
  const AnnotatedUnit& unknown = draft.units[2];
  EXPECT_EQ(unknown.motion, "juggle");  // kept as written
  EXPECT_EQ(unknown.notes, std::vector<std::string>{"juggle <script>alert(1)</script>"});
  EXPECT_EQ(unknown.inputs.at(0).node.label, "\"x\"");
  EXPECT_EQ(unknown.todo, (std::vector<std::string>{"motion", "objects", "input states", "output states"}));
  ASSERT_EQ(made.unknown_verbs.size(), 1U);
  EXPECT_EQ(made.unknown_verbs[0].word, "juggle");
  const AnnotationResult second = read_annotation(made.drafts[1].text, "P01_02.yaml");
  ASSERT_TRUE(second.annotation);
  EXPECT_EQ(second.annotation->units.at(0).todo,
            (std::vector<std::string>{"input states", "output states", "container"}));
  EXPECT_EQ(draft_summary(draft),
            "a draft of 3 units: 1 needs a motion, 1 their objects, 3 their input states, 1 their output states");
  const auto report = drafts_report(made);
  EXPECT_EQ(report.at(0), "2 drafts of 4 units from 5 segments; 4 units to complete");
}

TEST(Drafts, TheSameSegmentsGiveTheSameDraftsFromEveryFormat) {
  const SegmentMaps maps = shipped_maps();
  const std::string csv =
      epic55_header +
      "0,P01,P01_01,open fridge,00:00:00.14,00:00:03.37,8,202,open,2,fridge,10,['fridge'],[10]\n"
      "1,P01,P01_01,cut cucumber,00:01:02.37,00:01:10.00,8,202,cut,5,cucumber,90,['cucumber'],[90]\n"
      "2,P01,P01_01,pour oil into pan,00:01:11.00,00:01:12.50,8,202,pour,7,oil,24,\"['oil', "
      "'pan']\",\"[24, 1]\"\n"
      "3,P01,P01_01,put down cutting board and knife,00:01:13.00,00:01:14.00,8,202,put-down,1,"
      "board:cutting,19,\"['board:cutting', 'knife']\",\"[19, 5]\"\n";
  const std::string elan_clock =
      "\"#file:///videos/P01_01.MP4 -- offset: 0\"\n"
      "actions\t\t00:00:00.140\t0.14\t00:00:03.370\t3.37\t00:00:03.230\t3.23\topen fridge\n"
      "actions\t\t00:01:02.370\t62.37\t00:01:10.000\t70.0\t00:00:07.630\t7.63\tcut cucumber\n"
      "actions\t\t00:01:11.000\t71.0\t00:01:12.500\t72.5\t00:00:01.500\t1.5\tpour oil into pan\n"
      "actions\t\t00:01:13.000\t73.0\t00:01:14.000\t74.0\t00:00:01.000\t1.0\tput down cutting board and knife\n";
  const std::string elan_milliseconds =
      "140\t3370\topen fridge\n62370\t70000\tcut cucumber\n71000\t72500\tpour oil into pan\n"
      "73000\t74000\tput down cutting board and knife\n";
  const std::string via = R"({"attribute": {"1": {"aname": "narration"}},
    "file": {"1": {"fid": "1", "fname": "P01_01.MP4"}}, "view": {"1": {"fid_list": ["1"]}},
    "metadata": {"a": {"vid": "1", "z": [73, 74], "xy": [], "av": {"1": "put down cutting board and knife"}},
                 "b": {"vid": "1", "z": [0.14, 3.37], "xy": [], "av": {"1": "open fridge"}},
                 "c": {"vid": "1", "z": [62.37, 70], "xy": [], "av": {"1": "cut cucumber"}},
                 "d": {"vid": "1", "z": [71, 72.5], "xy": [], "av": {"1": "pour oil into pan"}}}})";
  SegmentOptions named;
  named.source = "P01_01.MP4";
  // The units as the annotation reader reads them, times as their seconds (the forms differ).
  const auto units_of = [&](const std::string& segments, const SegmentOptions& options) {
    const SegmentsRead read = read_segments(segments, "s", options);
    EXPECT_TRUE(read.diagnostics.empty()) << messages(read.diagnostics)[0];
    const DraftsMade made = make_drafts({{"s", &read}}, maps);
    EXPECT_EQ(made.drafts.size(), 1U);
    EXPECT_TRUE(made.unknown_nouns.empty());
    const auto annotation = read_annotation(made.drafts.at(0).text, "P01_01.yaml").annotation;
    std::vector<std::string> units;
    for (const auto& unit : annotation->units) {
      std::string text = unit.motion + " " + std::to_string(unit.start.seconds) + "-" +
                         std::to_string(unit.end.seconds) + " " + join(unit.notes, ";") + " todo " +
                         join(unit.todo, ",");
      for (const auto* side : {&unit.inputs, &unit.outputs}) {
        text += " |";
        for (const auto& object : *side) {
          text += " " + object.node.label + (object.node.in_motion() ? "*" : "");
          for (const auto& state : object.node.states) text += " (" + state_text(state) + ")";
        }
      }
      units.push_back(text);
    }
    return units;
  };
  const auto from_csv = units_of(csv, {});
  EXPECT_EQ(from_csv,
            (std::vector<std::string>{
                "open 0.140000-3.370000 open fridge todo  | fridge* (closed) | fridge* (opened)",
                "chop 62.370000-70.000000 cut cucumber todo input states | cucumber knife* | cucumber "
                "(chopped) knife*",
                "pour 71.000000-72.500000 pour oil into pan todo input states | oil* cooking pan | oil* (in "
                "[cooking pan]) cooking pan (contains {oil})",
                "pick-and-place 73.000000-74.000000 put down cutting board and knife todo input states,output "
                "states,container | cutting board* knife | cutting board* knife"}));
  EXPECT_EQ(units_of(elan_clock, {}), from_csv);
  EXPECT_EQ(units_of(elan_milliseconds, named), from_csv);
  EXPECT_EQ(units_of(via, {}), from_csv);
}

TEST(DraftMarks, ATodoOutsideADraftIsAnErrorAndADraftConvertsOnlyWhenAsked) {
  const std::string unit =
      "units:\n  - motion: slice\n    todo: [input states, colour]\n    inputs: [{object: a}]\n    outputs: [{object: "
      "a}]\n";
  EXPECT_EQ(messages(read_annotation("video: {id: x}\n" + unit, "x.yaml").diagnostics),
            (std::vector<std::string>{"x.yaml:4:26: 'todo' names 'colour', which is none of motion, objects, input "
                                      "states, output states, container"}));
  const std::string complete =
      "units:\n  - motion: slice\n    todo: [output states]\n    inputs: [{object: a}]\n"
      "    outputs: [{object: a}]\n";
  EXPECT_EQ(messages(read_annotation("video: {id: x}\n" + complete, "x.yaml").diagnostics),
            (std::vector<std::string>{"x.yaml:4:11: this unit is marked to complete (todo: output states) in an "
                                      "annotation that is no draft: complete it and remove 'todo', or mark the video "
                                      "'draft: true'"}));
  const auto draft = read_annotation("video: {id: x, draft: true}\n" + complete, "x.yaml");
  ASSERT_TRUE(draft.annotation);
  EXPECT_TRUE(draft.diagnostics.empty()) << messages(draft.diagnostics)[0];  // no warning each: a summary
  const auto refusal = draft_refusal(*draft.annotation);
  ASSERT_TRUE(refusal);
  EXPECT_EQ(located_message(*refusal),
            "x.yaml:1:23: this annotation is a draft of 1 unit: 1 needs their output states; complete it and remove "
            "'draft: true', or give --drafts to convert it as it is");
  const Foon subgraph = to_subgraph(*draft.annotation);
  EXPECT_EQ(subgraph.header_comments.back(), "# Draft:\t1 of 1 unit to complete (a draft, converted with --drafts)");
  const auto done = read_annotation(
      "video: {id: x, draft: false}\nunits:\n  - motion: slice\n    inputs: [{object: a}]\n    outputs: [{object: "
      "a}]\n",
      "x.yaml");
  ASSERT_TRUE(done.annotation) << messages(done.diagnostics)[0];
  EXPECT_FALSE(draft_refusal(*done.annotation));
}

TEST(WriteNewFiles, WritesEveryFileOrNoneAndNeverReplacesOne) {
  const auto folder = std::filesystem::temp_directory_path() / ("foon-new-files-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::string a = (folder / "a.yaml").string(), b = (folder / "b.yaml").string();
  { std::ofstream(b) << "mine\n"; }
  EXPECT_EQ(write_new_files({{a, "A"}, {b, "B"}}), b);
  EXPECT_FALSE(std::filesystem::exists(a));                                      // none of the run's files
  EXPECT_EQ(file_text(b), "mine\n");                                             // and the one there untouched
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), {}), 1);  // no temporary left
  std::filesystem::remove(b);
  EXPECT_EQ(write_new_files({{a, "A"}, {b, "B"}}), std::nullopt);
  EXPECT_EQ(file_text(a), "A");
  EXPECT_EQ(file_text(b), "B");
  EXPECT_THROW(write_new_files({{(folder / "no" / "c.yaml").string(), "C"}}), WriteError);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace foon::annotate
