// Reading segments files: EPIC-KITCHENS' CSVs, ELAN's tab-delimited exports, VIA 3
// projects; hostile and broken ones are diagnostics at their line (or JSON path), never a
// crash or a segment made up.

#include <gtest/gtest.h>

#include "foon/annotation/segments/csv_records.h"
#include "foon/annotation/segments/narration.h"
#include "foon/annotation/segments/segment.h"

namespace foon::annotate {
namespace {

/// Each diagnostic as FILE:LINE:COL: sentence.
std::vector<std::string> messages(const std::vector<Diagnostic>& diagnostics) {
  std::vector<std::string> said;
  for (const auto& d : diagnostics) said.push_back(located_message(d));
  return said;
}

const std::string epic55_header =
    "uid,participant_id,video_id,narration,start_timestamp,stop_timestamp,start_frame,stop_frame,verb,verb_class,"
    "noun,noun_class,all_nouns,all_noun_classes\n";
const std::string epic100_header =
    "narration_id,participant_id,video_id,narration_timestamp,start_timestamp,stop_timestamp,start_frame,"
    "stop_frame,narration,verb,verb_class,noun,noun_class,all_nouns,all_noun_classes\n";

TEST(CsvReader, ReadsQuotedFieldsWithCommasQuotesAndLineBreaksAndSaysWhereEachStarts) {
  CsvReader csv("a,\"b, \"\"c\"\"\nd\",e\r\n\nf,g,h", "x.csv");
  auto first = csv.next();
  ASSERT_TRUE(first);
  ASSERT_EQ(first->size(), 3U);
  EXPECT_EQ((*first)[1].text, "b, \"c\"\nd");
  EXPECT_EQ((*first)[2].text, "e");
  EXPECT_EQ((*first)[2].line, 2U);
  EXPECT_EQ((*first)[2].column, 4U);
  auto second = csv.next();
  ASSERT_TRUE(second);
  EXPECT_EQ((*second)[0].line, 4U);  // the blank line is no record
  EXPECT_FALSE(csv.next());
  EXPECT_FALSE(csv.problem());
}

TEST(CsvReader, StopsAtAnUnclosedQuoteAStrayQuoteOrAHugeField) {
  for (const auto& [text, line, column, message] : {
           std::tuple{std::string("a,b\nc,\"never ends\n"), 2U, 3U, "a quoted field that never ends"},
           std::tuple{std::string("a,b\"c\n"), 1U, 4U, "a '\"' inside a field that is not quoted"},
           std::tuple{std::string("a,\"b\"c\n"), 1U, 6U, "text after a quoted field's closing"},
           std::tuple{"a," + std::string(10'000'000, 'x') + "\n", 1U, 3U, "a field of more than 65536 bytes"},
           std::tuple{"a,\"" + std::string(10'000'000, 'x') + "\"\n", 1U, 3U, "a field of more than 65536 bytes"},
       }) {
    CsvReader csv(text, "x.csv");
    while (csv.next()) {
    }
    ASSERT_TRUE(csv.problem()) << message;
    EXPECT_EQ(csv.problem()->line, line) << message;
    EXPECT_EQ(csv.problem()->column, column) << message;
    EXPECT_NE(csv.problem()->message.find(message), std::string::npos) << csv.problem()->message;
  }
}

TEST(EpicCsv, ReadsBothReleasesByTheirColumnsNames) {
  const auto r55 = read_segments(epic55_header +
                                     "0,P01,P01_01,\"pour oil, slowly, into \"\"pan\"\"\",00:01:02.37,00:01:10.00,8,"
                                     "202,pour,7,oil,24,\"['oil', 'pan']\",\"[24, 1]\"\n",
                                 "55.csv");
  ASSERT_TRUE(r55.diagnostics.empty()) << messages(r55.diagnostics)[0];
  EXPECT_EQ(r55.release, "EPIC-KITCHENS-55");
  ASSERT_EQ(r55.segments.size(), 1U);
  const Segment& s = r55.segments[0];
  EXPECT_EQ(s.video, "P01_01");
  EXPECT_EQ(s.start, "00:01:02.37");  // as written
  EXPECT_EQ(s.end, "00:01:10.00");
  EXPECT_DOUBLE_EQ(s.start_s, 62.37);
  EXPECT_EQ(s.narration, "pour oil, slowly, into \"pan\"");
  EXPECT_EQ(s.verb, "pour");
  EXPECT_EQ(s.verb_class, 7);
  ASSERT_EQ(s.nouns.size(), 2U);
  EXPECT_EQ(s.nouns[1].word, "pan");
  EXPECT_EQ(s.nouns[1].class_id, 1);
  EXPECT_EQ(s.line, 2U);

  const auto r100 =
      read_segments(epic100_header +
                        "P01_11_0,P01,P01_11,00:00:00.560,00:00:00.00,00:00:01.89,1,113,take plate,take,0,"
                        "plate,2,['plate'],[2]\n",
                    "100.csv");
  ASSERT_TRUE(r100.diagnostics.empty());
  EXPECT_EQ(r100.release, "EPIC-KITCHENS-100");
  EXPECT_EQ(r100.segments.at(0).nouns.at(0).class_id, 2);
}

TEST(EpicCsv, EveryBrokenRowIsAnErrorAtItsFieldAndNoSegmentOfItIsKept) {
  const std::string rows =
      "0,P01,../x,take plate,00:00:00.00,00:00:01.00,1,2,take,0,plate,2,['plate'],[2]\n"
      "1,P01,/etc/passwd,take plate,00:00:00.00,00:00:01.00,1,2,take,0,plate,2,['plate'],[2]\n"
      "2,P01,P01_01,take plate,-00:00:01.00,00:00:01.00,1,2,take,0,plate,2,['plate'],[2]\n"
      "3,P01,P01_01,take plate,00:00:05.00,00:00:01.00,1,2,take,0,plate,2,['plate'],[2]\n"
      "4,P01,P01_01,take plate,00:00:00.00,00:00:01.00,1,2,take,0,plate,2,plate,[2]\n"
      "5,P01,P01_01,\"take\nplate\",00:00:00.00,00:00:01.00,1,2,take,0,plate,2,['plate'],[2]\n"
      "7,P01,P01_01,take plate\n"
      "8,P01,<script>,take plate,00:00:00.00,00:00:01.00,1,2,take,0,plate,2,['plate'],[2]\n"
      "9,P01,P01_01,take plate,00:00:00.00,00:00:01.00,1,2,take,0,plate,2,[['plate'],[2]\n";
  const auto read = read_segments(epic55_header + rows, "bad.csv");
  EXPECT_EQ(
      messages(read.diagnostics),
      (std::vector<std::string>{
          "bad.csv:2:7: the video id '../x' may hold only letters, digits, '-' and '_' (it names the draft's file)",
          "bad.csv:3:7: the video id '/etc/passwd' may hold only letters, digits, '-' and '_' (it names the "
          "draft's file)",
          "bad.csv:4:25: malformed time '-00:00:01.00'; EPIC-KITCHENS writes hh:mm:ss.ss (00:01:02.37)",
          "bad.csv:5:37: this segment ends (00:00:01.00) before it starts (00:00:05.00)",
          "bad.csv:6:68: all_nouns 'plate' is no list ['plate', 'knife']",
          "bad.csv:7:14: the narration 'take?plate' holds a line break (FOON text cannot hold it)",
          "bad.csv:9:1: this row has 4 fields; the header names 14 columns",
          "bad.csv:10:7: the video id '<script>' may hold only letters, digits, '-' and '_' (it names the "
          "draft's file)",
          "bad.csv:11:68: all_nouns '[['plate']' is no list ['plate', 'knife']"}));
  EXPECT_TRUE(read.segments.empty());
}

TEST(EpicCsv, AMissingColumnIsAnErrorOfTheHeader) {
  const auto read = read_segments("uid,video_id,start_timestamp,narration\n0,P01_01,00:00:01.00,take plate\n", "c.csv");
  EXPECT_EQ(messages(read.diagnostics),
            (std::vector<std::string>{"c.csv:1:1: the EPIC-KITCHENS CSV has no column 'stop_timestamp'"}));
  EXPECT_TRUE(read.segments.empty());
}

TEST(ReadSegments, AFileOfNoKnownShapeIsOneError) {
  for (const std::string text : {"root:x:0:0:root:/root:/bin/bash\n", "", "a,b\n1,2\n", "[1, 2]"}) {
    const auto read = read_segments(text, "u");
    ASSERT_EQ(read.diagnostics.size(), 1U) << text;
    EXPECT_EQ(read.diagnostics[0].line, 1U);
    EXPECT_TRUE(read.segments.empty());
  }
}

TEST(ElanText, ReadsEveryTimeFormWithOrWithoutTierParticipantAndHeaders) {
  // ELAN writes each time in the forms asked for, in the order hh:mm:ss.ms, ss.msec, msec:
  // begin, end, and maybe the duration, after the tier and participant (both optional).
  const std::string clock_and_seconds =
      "\"#file:///videos/P01_01.MP4 -- offset: 0\"\n"
      "actions\tP01\t00:01:02.370\t62.37\t00:01:10.000\t70.0\t00:00:07.630\t7.63\tcut cucumber\n";
  const std::string milliseconds = "1\t62370\t70000\tcut cucumber\n";  // a tier named "1"
  const auto a = read_segments(clock_and_seconds, "a.txt");
  ASSERT_TRUE(a.diagnostics.empty()) << messages(a.diagnostics)[0];
  EXPECT_EQ(a.format, "ELAN tab-delimited text");
  ASSERT_EQ(a.segments.size(), 1U);
  EXPECT_EQ(a.segments[0].video, "P01_01");
  EXPECT_EQ(a.segments[0].start, "00:01:02.370");
  EXPECT_EQ(a.segments[0].end, "00:01:10.000");
  EXPECT_EQ(a.segments[0].narration, "cut cucumber");
  EXPECT_EQ(a.segments[0].line, 2U);
  EXPECT_EQ(a.video_sources.at("P01_01"), "file:///videos/P01_01.MP4");

  SegmentOptions options;
  options.source = "https://example.org/videos/P01_01.MP4?raw=1";
  const auto b = read_segments(milliseconds, "b.txt", options);
  ASSERT_TRUE(b.diagnostics.empty()) << messages(b.diagnostics)[0];
  ASSERT_EQ(b.segments.size(), 1U);
  EXPECT_EQ(b.segments[0].video, "P01_01");
  EXPECT_EQ(b.segments[0].start, "62.37");  // 62370 ms, exactly
  EXPECT_EQ(b.segments[0].end, "70");
  EXPECT_DOUBLE_EQ(b.segments[0].start_s, 62.37);
}

TEST(ElanText, WantsItsVideoNamedAndItsRowsWhole) {
  const auto unnamed = read_segments("62370\t70000\tcut cucumber\n", "n.txt");
  EXPECT_EQ(messages(unnamed.diagnostics),
            (std::vector<std::string>{
                "n.txt:1:1: the ELAN export names no media file: give --source with the video's file or URL"}));
  SegmentOptions hostile;
  hostile.source = "../../etc/passwd x";
  EXPECT_EQ(read_segments("62370\t70000\tcut\n", "h.txt", hostile).diagnostics.size(), 1U);
  SegmentOptions source;
  source.source = "P01_01.MP4";
  const auto broken = read_segments("62370\t70000\tcut cucumber\nnot a row\n70000\t62370\tcut cucumber\n1000\t2000\t\n",
                                    "r.txt", source);
  EXPECT_EQ(messages(broken.diagnostics),
            (std::vector<std::string>{"r.txt:2:1: this line is no row of an ELAN export: a tier, times, then a text",
                                      "r.txt:3:1: this segment ends (62.37) before it starts (70)",
                                      "r.txt:4:1: this row has no text: no segment says what it is"}));
}

const std::string via_project = R"({"project": {"pid": "p"}, "config": {},
 "attribute": {"1": {"aname": "action", "type": 1},
               "2": {"aname": "hand", "type": 3, "options": {"0": "left", "1": "right"}}},
 "file": {"1": {"fid": "1", "fname": "P01_01.MP4", "type": 4, "src": "https://example.org/P01_01.MP4"}},
 "view": {"1": {"fid_list": ["1"]}},
 "metadata": {"1_a": {"vid": "1", "flg": 0, "z": [62.37, 70], "xy": [], "av": {"1": "cut cucumber", "2": "1"}},
              "1_b": {"vid": "1", "flg": 0, "z": [5], "xy": [2, 10, 10, 20, 20], "av": {"1": "a box"}}}}
)";

TEST(ViaProject, ReadsTemporalSegmentsAndLeavesRegionsOut) {
  const auto read = read_segments(via_project, "v.json");
  ASSERT_TRUE(read.diagnostics.empty()) << messages(read.diagnostics)[0];
  ASSERT_EQ(read.segments.size(), 1U);
  EXPECT_EQ(read.not_segments, 1U);
  EXPECT_EQ(read.segments[0].video, "P01_01");
  EXPECT_EQ(read.segments[0].start, "62.37");
  EXPECT_EQ(read.segments[0].end, "70");
  EXPECT_EQ(read.segments[0].narration, "cut cucumber");  // the action, not the hand
  EXPECT_EQ(read.video_sources.at("P01_01"), "https://example.org/P01_01.MP4");
}

TEST(ViaProject, ASegmentOfAFileTheProjectDoesNotListIsAnErrorAtItsPath) {
  std::string project = via_project;
  project.replace(project.find("\"view\": {\"1\": {\"fid_list\": [\"1\"]}}"), 34,
                  "\"view\": {\"1\": {\"fid_list\": [\"7\"]}}");
  auto read = read_segments(project, "v.json");
  EXPECT_EQ(messages(read.diagnostics),
            (std::vector<std::string>{"v.json:6:30: $.metadata.1_a.vid: the segment's view '1' shows the file '7', "
                                      "which the project's 'file' does not list"}));
  EXPECT_TRUE(read.segments.empty());
  project = via_project;
  project.replace(project.find("[62.37, 70]"), 11, "[70, 62.37]");
  read = read_segments(project, "v.json");
  ASSERT_EQ(read.diagnostics.size(), 1U);
  EXPECT_EQ(read.diagnostics[0].message, "$.metadata.1_a.z: this segment ends (62.37) before it starts (70)");
  project = via_project;
  project.replace(project.find("P01_01.MP4\", \"type\""), 10, "<script>.MP4");
  read = read_segments(project, "v.json");
  ASSERT_FALSE(read.diagnostics.empty());
  EXPECT_NE(read.diagnostics[0].message.find("$.file.1.fname: the file '<script>.MP4' names no video id"),
            std::string::npos);
  read = read_segments("{\"metadata\": {}}", "v.json");
  EXPECT_EQ(messages(read.diagnostics),
            (std::vector<std::string>{
                "v.json:1:1: a JSON file that is no VIA 3 project: it needs 'file', 'view' and 'metadata'"}));
  EXPECT_EQ(read_segments("{\"file\": ", "v.json").diagnostics.size(), 1U);
}

TEST(Narration, GivesTheVerbAsEpicWritesItAndEachNounWithItsPreposition) {
  const auto known = [](const std::string& word) {
    return word == "cut" || word == "dice" || word == "stir" || word == "put-in" || word == "pick-up";
  };
  auto words = parse_narration("still dicing the courgette", known);
  EXPECT_EQ(words.verb, "dice");
  ASSERT_EQ(words.nouns.size(), 1U);
  EXPECT_EQ(words.nouns[0].word, "courgette");
  words = parse_narration("Pick up cutting board and knife", known);
  EXPECT_EQ(words.verb, "pick-up");
  ASSERT_EQ(words.nouns.size(), 2U);
  EXPECT_EQ(words.nouns[0].word, "cutting board");
  EXPECT_EQ(words.nouns[1].preposition, "and");
  words = parse_narration("put carrot into the pan", known);
  EXPECT_EQ(words.verb, "put");
  ASSERT_EQ(words.nouns.size(), 2U);
  EXPECT_EQ(words.nouns[1].word, "pan");
  EXPECT_EQ(words.nouns[1].preposition, "into");
  words = parse_narration("put in carrot", known);
  EXPECT_EQ(words.verb, "put-in");
  EXPECT_EQ(words.nouns.at(0).word, "carrot");

  std::vector<SegmentNoun> nouns = {{"oil:olive", {}, ""}, {"pan", {}, ""}, {"spatula", {}, ""}};
  attach_prepositions("pour olive oil onto pan with spatula", nouns);
  EXPECT_EQ(nouns[0].preposition, "");
  EXPECT_EQ(nouns[1].preposition, "onto");
  EXPECT_EQ(nouns[2].preposition, "with");
}

TEST(VideoIds, OnlyPlainNamesNameADraft) {
  EXPECT_EQ(video_id_of_source("file:///videos/P01_01.MP4"), "P01_01");
  EXPECT_EQ(video_id_of_source("C:\\videos\\P01_01.mp4"), "P01_01");
  EXPECT_EQ(video_id_of_source("../x"), "x");  // a file x: its id names no other folder
  for (const char* hostile : {"/etc/passwd/", "a b.mp4", "<script>.mp4", "", ".mp4", "x\ny.mp4"}) {
    EXPECT_EQ(video_id_of_source(hostile), "") << hostile;
  }
  EXPECT_FALSE(is_plain_video_id("../x"));
  EXPECT_FALSE(is_plain_video_id("index html"));
  EXPECT_TRUE(is_plain_video_id("P01_01"));
}

TEST(Excerpt, AQuotedTextStaysOneShortLineAndWholeCharacters) {
  EXPECT_EQ(excerpt("take\nplate"), "take?plate");
  EXPECT_EQ(excerpt(std::string(80, 'x')), std::string(80, 'x'));
  EXPECT_EQ(excerpt(std::string(10'000'000, 'x')), std::string(80, 'x') + "...");
  // "é" is two bytes, the 80th and 81st: the cut comes before it, not inside it.
  EXPECT_EQ(excerpt(std::string(79, 'x') + "\xC3\xA9" + "tail"), std::string(79, 'x') + "...");
}

}  // namespace
}  // namespace foon::annotate
