#include <gtest/gtest.h>

#include "foon/formats/formats.h"
#include "foon/formats/label_rule.h"
#include "foon/formats/writers.h"
#include "foon/util/text_util.h"
#include "test_support.h"

namespace foon {
namespace {

using testing::messages;

constexpr const char* lab_unit =
    "# Source:\thttps://www.youtube.com/watch?v=x\r\n"
    "//\r\n"
    "O12\tonion\t1\r\n"
    "S3\twhole\r\n"
    "S7\ton\t[cutting board]\r\n"
    "O9\tknife\t0\r\n"
    "M4\tslice*\t0:12\t0:41\r\n"
    "O12\tonion\t0\t!\r\n"
    "S5\tsliced\r\n"
    "S8\tcontains\t{salt, pepper}\r\n"
    "//\r\n";

TEST(ReadText, ASubgraphsVideoIsItsOneSourceLinesFirstField) {
  const char* unit = "O\tonion\t1\nM\tchop\t<0:12,0:41>\nO\tonion\t1\nS\tchopped\n//\n";
  const auto video = [&](const std::string& header) {
    return read_text(header + unit, "v.txt").foon.unit(0).sources.at(0).video_source;
  };
  EXPECT_EQ(video("# Source:\thttps://x.test/a b\tnote\n"), "https://x.test/a b");
  EXPECT_EQ(video("# Source:\thttps://x.test/a\n# Source:\thttps://x.test/b\n"), "");  // a merge's: no one video
  EXPECT_EQ(video(""), "");
}

TEST(ReadText, ReadsTheLabDialectWithIds) {
  const ReadResult result = read_text(lab_unit, "a.txt");
  EXPECT_TRUE(result.diagnostics.empty()) << messages(result)[0];
  EXPECT_EQ(result.format, Format::lab);
  ASSERT_EQ(result.foon.unit_count(), 1u);
  const FunctionalUnit& unit = result.foon.unit(0);
  EXPECT_EQ(result.foon.header_comments, std::vector<std::string>{"# Source:\thttps://www.youtube.com/watch?v=x"});
  ASSERT_EQ(unit.inputs.size(), 2u);
  EXPECT_EQ(unit.inputs[0].id, 12);
  EXPECT_EQ(unit.inputs[0].label, "onion");
  EXPECT_TRUE(unit.inputs[0].in_motion());
  EXPECT_EQ(unit.inputs[0].states[1].related_object, "cutting board");
  EXPECT_EQ(unit.motion.label, "slice");
  EXPECT_TRUE(unit.motion.composite);
  EXPECT_EQ(unit.motion.id, 4);
  EXPECT_EQ(unit.motion.time_fields, (std::vector<std::string>{"0:12", "0:41"}));
  ASSERT_EQ(unit.outputs.size(), 1u);
  EXPECT_TRUE(unit.outputs[0].is_goal());
  EXPECT_EQ(unit.outputs[0].states[1].ingredients, (std::vector<std::string>{"salt", " pepper"}));
  // Seen in the one video the header names, at the motion's times.
  EXPECT_EQ(unit.sources,
            (std::vector<Provenance>{{"a.txt", 3, "a", "https://www.youtube.com/watch?v=x", {"0:12", "0:41"}}}));
}

TEST(ReadText, CrlfLfBomMissingFinalNewlineAndTrailingBlanksAllReadAlike) {
  const std::string lf = "//\nO\tonion\t1\nS\twhole\nM\tslice\t<Assumed>\nO\tonion\t0\nS\tsliced\n//\n";
  const std::string quirky =
      "\xEF\xBB\xBF//\r\nO\tonion\t1\t\r\nS\twhole\t \nM\tslice\t<Assumed>\nO\tonion\t0\nS\tsliced\n//";
  const ReadResult plain = read_text(lf, "lf.txt");
  const ReadResult odd = read_text(quirky, "odd.txt");
  EXPECT_TRUE(odd.diagnostics.empty()) << messages(odd)[0];
  ASSERT_EQ(odd.foon.unit_count(), 1u);
  EXPECT_TRUE(odd.foon.unit(0).same_content(plain.foon.unit(0)));
  EXPECT_EQ(odd.format, Format::idless);
}

TEST(ReadText, EveryTimeNotationIsKeptAsWritten) {
  for (const std::string times : {"<0:12,0:41>", "<1:06-1:10>", "<Assumed>", "<1:54-1:57,1:58-2:01>", "0:12\t1:02:03",
                                  "Assumed\tAssumed", "assumed\tassumed", "1:16\t1:19:50"}) {
    const ReadResult result = read_text("O\tpot\t0\nM\tstir\t" + times + "\nO\tpot\t0\n//\n", "t.txt");
    EXPECT_TRUE(result.diagnostics.empty()) << times;
    ASSERT_EQ(result.foon.unit_count(), 1u);
    std::string joined;
    for (const auto& field : result.foon.unit(0).motion.time_fields) joined += (joined.empty() ? "" : "\t") + field;
    EXPECT_EQ(joined, times);
  }
}

TEST(ReadText, ReadsActorAndSuccessRateAfterEitherTimeNotation) {
  const ReadResult a = read_text("O\tpot\t0\nM\tstir\t<Assumed>\trobot\t0.8\nO\tpot\t0\n//\n", "a.txt");
  const ReadResult b = read_text("O1\tpot\t0\nM2\tstir\t0:01\t0:05\thuman\t0.25\nO1\tpot\t0\n//\n", "b.txt");
  EXPECT_TRUE(a.diagnostics.empty());
  EXPECT_TRUE(b.diagnostics.empty());
  EXPECT_EQ(a.foon.unit(0).motion.actor, "robot");
  EXPECT_EQ(a.foon.unit(0).motion.success_rate, "0.8");
  EXPECT_EQ(b.foon.unit(0).motion.actor, "human");
  EXPECT_EQ(b.foon.unit(0).motion.success_rate, "0.25");
}

TEST(ReadText, DetectsTheAssignmentDialectByItsMissingFlagsAndTimes) {
  const ReadResult result =
      read_text("# Date created:\t21.10.2021\n//\nO\tonion\nS\twhole\nM\tchop\nO\tonion\nS\tchopped\n//\n", "FOON.txt");
  EXPECT_EQ(result.format, Format::assignment);
  EXPECT_FALSE(result.foon.unit(0).inputs[0].motion_flag.has_value());
}

TEST(ReadText, KeepsTextAsWritten) {
  const ReadResult result =
      read_text("O\tBowl \t0\nS\tcontains\t{ peanut butter,jam}\nM\tspread\t<Assumed>\nO\tBowl \t0\n//\n", "k.txt");
  const auto input = result.foon.unit(0).inputs[0];
  EXPECT_EQ(input.label, "Bowl ");
  EXPECT_EQ(input.states[0].ingredients, (std::vector<std::string>{" peanut butter", "jam"}));
}

TEST(ReadText, ReportsEveryMalformedLineAndGoesOn) {
  const std::string text =
      "S\twhole\n"                     // 1: state before any object
      "O\tonion\t2\n"                  // 2: bad flag
      "S\tin\t[bowl\n"                 // 3: unclosed [
      "S\tcontains\t{salt\n"           // 4: unclosed {
      "S\tcut\tbowl\n"                 // 5: third field of unknown shape
      "Ox\tknife\t0\n"                 // 6: non-numeric id
      "X\twhat\n"                      // 7: unknown line kind
      "M\tslice\t<0:01,0:02>\tcook\n"  // 8: bad actor
      "O\tonion\t0\n"
      "//\n"
      "O\tpot\t0\n"
      "M\tstir\t<Assumed>\trobot\t1.5\n"  // 12: bad rate
      "O\tpot\t0\n"
      "//\n";
  const ReadResult result = read_text(text, "bad.txt");
  EXPECT_EQ(messages(result),
            (std::vector<std::string>{
                "test: error: bad.txt:1:1: state line before any object",
                "test: error: bad.txt:2:9: the motion identifier must be 0 or 1, not '2'",
                "test: error: bad.txt:3:6: unclosed '[' in related object '[bowl'",
                "test: error: bad.txt:4:12: unclosed '{' in ingredients '{salt'",
                "test: error: bad.txt:5:7: a state's third field must be [related object] or {ingredients}, not 'bowl'",
                "test: error: bad.txt:6:2: object id 'x' is not a number",
                "test: error: bad.txt:7:1: a line must start with O (object), S (state), M (motion), '//' (end of "
                "unit) or '#' (comment)",
                "test: error: bad.txt:8:21: the actor must be 'robot' or 'human', not 'cook'",
                "test: error: bad.txt:12:24: the success rate must be a number from 0 to 1, not '1.5'",
            }));
  EXPECT_EQ(result.foon.unit_count(), 2u);
}

TEST(ReadText, IncompleteUnitsAreWarnedAbout) {
  const std::string text =
      "O\tonion\t0\n"
      "//\n"  // a unit without a motion
      "O\tbowl\t0\n"
      "M\tpour\t<Assumed>\n"
      "//\n"  // without outputs
      "M\tstir\t<Assumed>\n"
      "O\tpot\t0\n"
      "//\n"  // without inputs
      "O\tpot\t0\n"
      "M\tstir\t<Assumed>\n"
      "O\tpot\t0\n"
      "M\tserve\t<Assumed>\n"  // a '//' is missing
      "O\tplate\t00\n"
      "//\n";
  const ReadResult result = read_text(text, "w.txt");
  EXPECT_EQ(
      messages(result),
      (std::vector<std::string>{
          "test: warning: w.txt:1: functional unit has no motion line; its 1 object(s) are read as inputs of the "
          "next unit (line 3), as the lab's tools read them",
          "test: warning: w.txt:3: functional unit has no output object",
          "test: warning: w.txt:6: functional unit has no input object",
          "test: warning: w.txt:12:1: second motion line in one functional unit (the first is on line 10); a '//' is "
          "probably missing: read as two units, the objects between the motions being the outputs of the first and "
          "the inputs of the second",
          "test: warning: w.txt:13:9: the motion identifier '00' is read as 0",
      }));
  // Nothing is lost: the onion is an input of the pour, and both stir and serve are read.
  ASSERT_EQ(result.foon.unit_count(), 4u);
  EXPECT_EQ(write_foon(result.foon, Format::idless),
            "O\tonion\t0\nO\tbowl\t0\nM\tpour\t<Assumed>\n//\nM\tstir\t<Assumed>\nO\tpot\t0\n//\n"
            "O\tpot\t0\nM\tstir\t<Assumed>\nO\tpot\t0\n//\nO\tpot\t0\nM\tserve\t<Assumed>\nO\tplate\t0\n//\n");
  // A block without a motion at the end of a file has no unit to go to.
  EXPECT_EQ(messages(read_text("O\tpot\t0\nM\tstir\nO\tpot\t0\n//\nO\tonion\t0\n", "e.txt")),
            std::vector<std::string>{"test: warning: e.txt:5: functional unit has no motion line; its 1 object(s) "
                                     "are not read: no unit follows to take them as inputs"});
}

TEST(ReadText, AnEmptyFileIsAWarning) {
  EXPECT_EQ(messages(read_text("# nothing\n", "e.txt")),
            std::vector<std::string>{"test: warning: e.txt: the file holds no functional unit"});
}

TEST(TextFault, AcceptsUtf8AndTabsAndNamesTheFirstBadByte) {
  EXPECT_FALSE(find_text_fault("jalape\xC3\xB1o\tcr\xC3\xA8me \xE2\x80\x93 \xF0\x9F\x8D\x85"));
  const auto where = [](std::string_view text) {
    const auto fault = find_text_fault(text);
    return fault ? std::to_string(fault->offset) + " " + fault->what : std::string("none");
  };
  EXPECT_EQ(where("ab\xFF"), "2 byte 0xFF is not valid UTF-8 (the file must be UTF-8)");
  EXPECT_EQ(where("\xC0\xAF"), "0 byte 0xC0 is not valid UTF-8 (the file must be UTF-8)");          // overlong '/'
  EXPECT_EQ(where("x\xED\xA0\x80"), "1 byte 0xED is not valid UTF-8 (the file must be UTF-8)");     // a surrogate
  EXPECT_EQ(where("\xF4\x90\x80\x80"), "0 byte 0xF4 is not valid UTF-8 (the file must be UTF-8)");  // past U+10FFFF
  EXPECT_EQ(where("\xE2\x80"), "0 byte 0xE2 is not valid UTF-8 (the file must be UTF-8)");          // cut short
  EXPECT_EQ(where(std::string_view("a\0b", 3)),
            "1 control character U+0000 (NUL) in the text (is this a binary file?)");
  EXPECT_EQ(where("a\rb"), "1 carriage return inside a line (old Mac line ends? use LF or CR LF)");
}

TEST(ReadText, ABadByteIsOneErrorAndTheLineIsStillRead) {
  const ReadResult result = read_text("//\nO\toni\xFFon\t1\nS\twhole\nM\tslice\nO\tonion\t0\n//\n", "u.txt");
  EXPECT_EQ(messages(result),
            std::vector<std::string>{"test: error: u.txt:2:6: byte 0xFF is not valid UTF-8 (the file must be UTF-8)"});
}

TEST(ReadText, StopsAfterTwentyErrors) {
  std::string text;
  for (int i = 0; i < 50; ++i) text += "X\tnot foon\n";
  const auto found = messages(read_text(text, "x.txt"));
  ASSERT_EQ(found.size(), 21u);
  EXPECT_EQ(found[20], "test: error: x.txt:20: too many errors: the rest of the file is not read");
}

TEST(ReadFile, AMissingFileIsAnError) {
  EXPECT_EQ(messages(read_file("/nonexistent/x.txt")),
            std::vector<std::string>{"test: error: /nonexistent/x.txt: cannot open the file"});
}

}  // namespace
}  // namespace foon
