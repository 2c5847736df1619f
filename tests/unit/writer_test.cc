#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "foon/core/times.h"
#include "foon/formats/formats.h"
#include "foon/formats/writers.h"
#include "foon/present/html.h"

namespace foon {
namespace {

constexpr const char* idless =
    "# Source:\thttps://example.org/v\n"
    "//\n"
    "O\tonion\t1\n"
    "S\twhole\n"
    "S\ton\t[cutting board]\n"
    "O\tknife\t0\n"
    "M\tslice\t<0:12,0:41>\n"
    "O\tonion\t1\n"
    "S\tsliced\n"
    "S\ton\t[cutting board]\n"
    "//\n"
    "O\tbowl\t0\n"
    "S\tempty\n"
    "O\tonion\t1\n"
    "S\tsliced\n"
    "S\ton\t[cutting board]\n"
    "M\tpour*\t0:50\t1:02\n"
    "O\tbowl\t0\n"
    "S\tcontains\t{onion}\n"
    "O\tonion\t1\n"
    "S\tsliced\n"
    "S\tin\t[bowl]\n"
    "//\n";

TEST(WriteText, TheIdlessDialectRoundTripsByteForByte) {
  EXPECT_EQ(write_text(read_text(idless, "v.txt").foon, Format::idless, {}), idless);
}

TEST(WriteText, TheLabDialectTakesIdsFromTheVocabularyAndUsesCrlfWhenAsked) {
  Vocabulary vocabulary;
  vocabulary.add(VocabularyKind::object, {278, "onion", ""});
  const Foon foon = read_text(idless, "v.txt").foon;
  assign_ids(foon, Format::lab, vocabulary);
  WriteOptions options;
  options.crlf = true;
  options.vocabulary = &vocabulary;
  const std::string lab = write_text(foon, Format::lab, options);
  const std::string start =
      "# Source:\thttps://example.org/v\r\n//\r\nO278\tonion\t1\r\nS0\twhole\r\nS1\ton\t[cutting board]\r\n"
      "O279\tknife\t0\r\nM0\tslice\t<0:12,0:41>\r\n";
  EXPECT_EQ(lab.substr(0, start.size()), start);
  EXPECT_EQ(vocabulary.id_of(VocabularyKind::object, "bowl"), 280);
  EXPECT_EQ(vocabulary.id_of(VocabularyKind::motion, "pour"), 1);
  const ReadResult again = read_text(lab, "v-lab.txt");
  EXPECT_EQ(again.format, Format::lab);
  EXPECT_EQ(write_text(again.foon, Format::idless, {}), idless);
}

TEST(WriteText, TheAssignmentDialectUsesTheCoursesLayout) {
  // Plain states, then the ingredients, then the container, its relation as annotated.
  const std::string expected =
      "# Source:\thttps://example.org/v\n"
      "//\n"
      "O\tonion\nS\twhole\nS\ton\t[cutting board]\nO\tknife\nM\tslice\nO\tonion\nS\tsliced\nS\ton\t[cutting board]\n"
      "//\n"
      "O\tbowl\nS\tempty\nO\tonion\nS\tsliced\nS\ton\t[cutting board]\nM\tpour\nO\tbowl\nS\tcontains\t{onion}\n"
      "O\tonion\nS\tsliced\nS\tin\t[bowl]\n"
      "//\n";
  EXPECT_EQ(write_text(read_text(idless, "v.txt").foon, Format::assignment, {}), expected);
}

TEST(WriteText, FlagsAndTimesThatWereNotWrittenAreNotInvented) {
  const Foon foon = read_text("//\nO\tonion\nM\tchop\nO\tonion\t0\t!\nS\tchopped\n//\n", "a.txt").foon;
  EXPECT_EQ(write_text(foon, Format::lab, {}), "//\nO0\tonion\nM0\tchop\nO0\tonion\t0\t!\nS0\tchopped\n//\n");
}

TEST(WriteDot, DrawsObjectsAsGreenEllipsesAndMotionsAsRedBoxesLeftToRight) {
  const Foon foon =
      read_text("O\tonion\t1\nS\twhole\nM\tslice\t<0:12,0:41>\nO\tonion\t1\nS\tsliced\n//\n", "d.txt").foon;
  EXPECT_EQ(
      write_dot(foon),
      "digraph foon {\n"
      "  rankdir=LR;\n"
      "  ordering=out;\n"
      "  node [fontname=\"Helvetica\", fontsize=11];\n"
      "  n0 [shape=box, style=filled, fillcolor=\"#f28b82\", label=\"slice\\n0:12\u20130:41\"];\n"
      "  n1 [shape=ellipse, style=filled, fillcolor=\"#9be39b\", margin=\"0.06,0.03\", label=\"onion\\nwhole\"];\n"
      "  n2 [shape=ellipse, style=filled, fillcolor=\"#9be39b\", margin=\"0.06,0.03\", label=\"onion\\nsliced\"];\n"
      "  n1 -> n0;\n"
      "  n0 -> n2;\n"
      "}\n");
}

// A task tree's page draws what is made above what it is made from, the goal in gold.
TEST(WriteDot, DrawsATreeGoalOnTopWithItsOwnColour) {
  const Foon foon =
      read_text("O\tonion\t1\nS\twhole\nM\tslice\nO\tonion\t1\nS\tsliced\n//\n", "d.txt", ObjectModel::assignment).foon;
  const std::string dot = write_dot(foon, {.made_on_top = true, .goal = 1});
  EXPECT_NE(dot.find("  rankdir=BT;\n"), std::string::npos) << dot;
  EXPECT_NE(
      dot.find("  n2 [id=\"goal\", shape=ellipse, style=\"filled,bold\", fillcolor=\"#ffd54f\", margin=\"0.06,0.03\", "
               "label=\"onion\\nsliced\"];\n"),
      std::string::npos)
      << dot;
  EXPECT_EQ(dot.find("#ffd54f", dot.find("#ffd54f") + 1), std::string::npos) << "one goal only";
}

// Written in the file out of time order, the video's units are drawn as it shows them.
TEST(WriteDot, DrawsUnitsInTheOrderTheVideoShowsThem) {
  const Foon foon = read_text(
                        "O\tpan\t1\nS\tempty\nM\tfry\t0:50\t1:00\nO\tpan\t0\nS\thot\n//\n"
                        "O\tegg\t1\nS\twhole\nM\tcrack\t0:10\t0:20\nO\tegg\t0\nS\tcracked\n//\n",
                        "v.txt")
                        .foon;
  const std::string dot = write_dot(foon);
  EXPECT_NE(dot.find("  n0 [shape=box, style=filled, fillcolor=\"#f28b82\", label=\"crack\\n0:10\u20130:20\"];\n"),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("  n3 [shape=box, style=filled, fillcolor=\"#f28b82\", label=\"fry\\n0:50\u20131:00\"];\n"),
            std::string::npos)
      << dot;
}

// A state listing many ingredients is broken into lines after a word, so nodes stay narrow.
TEST(WriteDot, BreaksALongStateIntoLinesAfterAWord) {
  const Foon foon = read_text(
                        "O\tbowl\t1\nS\tempty\nM\tmix\nO\tbowl\t0\n"
                        "S\tcontains\t{tomato,onion,cucumber,sweet pepper,\"olive\"}\n//\n",
                        "v.txt")
                        .foon;
  EXPECT_NE(
      write_dot(foon).find("label=\"bowl\\ncontains {tomato, onion,\\ncucumber, sweet pepper,\\n\\\"olive\\\"}\"]"),
      std::string::npos)
      << write_dot(foon);
}

// The JSON writers dump one unit at a time; what they write must be what one dump of the
// whole document would be, in both shapes, comments and empty FOONs included.
TEST(WriteJson, UnitByUnitIsTheWholeDocumentsDump) {
  const std::string text = std::string(idless) + "# the end\n";
  for (const std::string& input : {text, std::string("# only a comment\n")}) {
    const ReadResult read = read_text(input, "v.txt");
    const std::string json = write_json(read.foon);
    EXPECT_EQ(json, nlohmann::ordered_json::parse(json).dump(2) + "\n");
    const std::string lab = write_json_lab(read.foon);
    EXPECT_EQ(lab, nlohmann::ordered_json::parse(lab).dump(4) + "\n");
  }
}

TEST(TimeRangeText, ShowsStartAndEndOrNothingWhenAssumed) {
  MotionNode motion;
  motion.time_fields = {"0:12", "0:41"};
  EXPECT_EQ(time_range_text(motion), "0:12\u20130:41");
  motion.time_fields = {"<Assumed>"};
  EXPECT_EQ(time_range_text(motion), "");
  motion.time_fields = {"<1:06-1:10>"};
  EXPECT_EQ(time_range_text(motion), "1:06-1:10");
}

// JSON inside a <script>: no '<' at all, so that no label ends the script or opens a
// comment or a script in it, and no U+2028 or U+2029; each escape reads back as the text.
TEST(JsonForScript, EscapesEveryLessThanSignAndTheLineSeparators) {
  const std::string json = nlohmann::json({"<!--<script>", "</script>",
                                           "a\xE2\x80\xA8"
                                           "b\xE2\x80\xA9"
                                           "c",
                                           "\\<"})
                               .dump(-1, ' ', false);
  const std::string escaped = json_for_script(json);
  EXPECT_EQ(escaped, R"(["\u003c!--\u003cscript>","\u003c/script>","a\u2028b\u2029c","\\\u003c"])");
  EXPECT_EQ(nlohmann::json::parse(escaped), nlohmann::json::parse(json));
}

}  // namespace
}  // namespace foon

namespace foon {
namespace {

TEST(Times, EveryFormOfTheFieldsReadsAsAStartAndAnEnd) {
  const auto check = [](const std::vector<std::string>& fields, std::optional<std::string> start,
                        std::optional<std::string> end, std::optional<double> start_s, std::optional<double> end_s,
                        bool valid) {
    const Times times = times_of(fields);
    EXPECT_EQ(times.start, start);
    EXPECT_EQ(times.end, end);
    EXPECT_EQ(times.start_s, start_s);
    EXPECT_EQ(times.end_s, end_s);
    EXPECT_EQ(times.valid, valid);
  };
  check({"<0:12,0:41>"}, "0:12", "0:41", 12.0, 41.0, true);
  check({"<0:12-0:41>"}, "0:12", "0:41", 12.0, 41.0, true);
  check({"1:02:03.5", "1:02:04"}, "1:02:03.5", "1:02:04", 3723.5, 3724.0, true);
  check({"<Assumed>"}, std::nullopt, std::nullopt, std::nullopt, std::nullopt, true);
  check({"Assumed", "assumed"}, std::nullopt, std::nullopt, std::nullopt, std::nullopt, true);
  check({"0:12", "Assumed"}, "0:12", std::nullopt, 12.0, std::nullopt, true);
  check({}, std::nullopt, std::nullopt, std::nullopt, std::nullopt, true);
  // Two ranges, a time that is none, an end before the start: nothing is made up.
  check({"<1:00-1:05,2:00-2:05>"}, std::nullopt, std::nullopt, std::nullopt, std::nullopt, false);
  check({"soon", "later"}, std::nullopt, std::nullopt, std::nullopt, std::nullopt, false);
  check({"4:21:50", "4:24"}, std::nullopt, std::nullopt, std::nullopt, std::nullopt, false);
}

TEST(WriteClips, OneRowAUnitAndDemonstrationQuotedAsRfc4180Says) {
  Foon foon;
  FunctionalUnit unit;
  const auto object = [](const std::string& label, const std::vector<State>& states) {
    ObjectNode node;
    node.label = label;
    node.states = states;
    return node;
  };
  unit.inputs.push_back(object("salt, \"fine\"\nsea", {State{.label = "dry"}}));
  unit.inputs.push_back(object("bowl", {}));
  unit.motion.label = "pour";
  unit.motion.time_fields = {"<0:12,0:41>"};
  unit.outputs.push_back(object("bowl", {State{.label = "contains", .ingredients = std::vector<std::string>{"salt"}}}));
  unit.sources = {{"a.yaml", 5, "a", "https://youtu.be/a", {"<0:12,0:41>"}}, {"b, \"c\".txt", 3, "b", "", {}}};
  foon.add_unit(unit);
  foon.build_index();
  std::string csv;
  write_foon(foon, Format::clips, {}, [&](std::string_view piece) { csv += piece; });
  EXPECT_EQ(csv,
            "unit,motion,inputs,outputs,video,video_id,start,end,start_s,end_s,at\r\n"
            "1,pour,\"salt, \"\"fine\"\"\nsea (dry); bowl\",bowl (contains salt),https://youtu.be/a,a,0:12,0:41,12,41,"
            "a.yaml:5\r\n"
            "1,pour,\"salt, \"\"fine\"\"\nsea (dry); bowl\",bowl (contains salt),\"b, \"\"c\"\".txt\",b,,,,,"
            "\"b, \"\"c\"\".txt:3\"\r\n");
  EXPECT_EQ(write_clips(foon, {0, 0}, "step").substr(0, 5), "step,");
  // Seconds as exact as the JSON's: a clip never ends past its end.
  Foon fractions;
  unit.sources = {{"f.yaml", 2, "f", "v.mp4", {"0:12.3456", "0:41.99999"}}};
  fractions.add_unit(unit);
  fractions.build_index();
  EXPECT_NE(
      write_clips(fractions, std::vector<std::size_t>{0}).find(",0:12.3456,0:41.99999,12.3456,41.99999,f.yaml:2\r\n"),
      std::string::npos);
  EXPECT_EQ(format_for_path("clips.csv"), Format::clips);
}

}  // namespace
}  // namespace foon

namespace foon {
namespace {

// Units written on several threads, in blocks put out in order, are the bytes of one
// thread: in every text dialect the blocks apply to, with comments, CR LF and a block
// boundary that falls in the middle of the units (10,000 units: blocks of 4,096).
TEST(WriteText, OnSeveralThreadsIsTheTextOfOne) {
  std::string text = "# Source:\thttps://example.org/v\n//\n";
  for (int u = 0; u < 10000; ++u) {
    if (u % 999 == 998) text += "# unit " + std::to_string(u) + "\n";
    text += "O\tegg " + std::to_string(u % 97) + "\t0\nS\twhole\nM\tcrack\t<0:0" + std::to_string(u % 10) +
            ",0:10>\nO\tegg " + std::to_string(u % 89) + "\t0\nS\tcracked\nS\tin\t[bowl]\n//\n";
  }
  text += "# the end\n";
  const ReadResult read = read_text(text, "eggs.txt");
  ASSERT_TRUE(read.diagnostics.empty());
  ASSERT_EQ(read.foon.unit_count(), 10000u);
  for (const Format format : {Format::idless, Format::assignment, Format::lab}) {
    for (const bool crlf : {false, true}) {
      WriteOptions one;
      one.crlf = crlf;
      const std::string expected = write_foon(read.foon, format, one);
      for (const std::size_t threads : {2, 3, 8}) {
        WriteOptions many = one;
        many.threads = threads;
        // (Compared whole, not diffed: a diff of 600 KB strings would take minutes.)
        EXPECT_TRUE(write_foon(read.foon, format, many) == expected) << threads << " threads";
      }
    }
  }
  EXPECT_TRUE(write_foon(read.foon, Format::idless, {}) == text);  // and it is what was read
}

}  // namespace
}  // namespace foon
