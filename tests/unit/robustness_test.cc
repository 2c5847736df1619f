// Bad bytes never crash a reader or go unreported: garbage, deep nesting, huge units.

#include <gtest/gtest.h>

#include <random>

#include "foon/annotation/annotation.h"
#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"

namespace foon {
namespace {

std::string garbage(std::size_t size, unsigned seed) {
  std::mt19937 random(seed);
  std::string bytes(size, '\0');
  for (auto& byte : bytes) byte = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(random));
  return bytes;
}

TEST(Robustness, GarbageIsReportedByEveryReader) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    const std::string bytes = garbage(5000, seed);
    EXPECT_GT(count_errors(read_text(bytes, "g.txt").diagnostics), 0u) << seed;
    EXPECT_GT(count_errors(read_json(bytes, "g.json").diagnostics), 0u) << seed;
    EXPECT_FALSE(annotate::read_annotation(bytes, "g.yaml").annotation) << seed;
  }
}

TEST(Robustness, DeepNestingIsRefusedWithoutRecursingThroughIt) {
  const std::string deep_json = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_GT(count_errors(read_json(deep_json, "deep.json").diagnostics), 0u);
  const std::string deep_yaml = "video: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  const auto result = annotate::read_annotation(deep_yaml, "deep.yaml");
  ASSERT_FALSE(result.annotation);
  EXPECT_EQ(result.diagnostics[0].message,
            "invalid YAML: nested deeper than 64 levels; no FOON input needs more than a few");
}

TEST(Robustness, HugeUnitsAndStatesAreRead) {
  std::string text;
  for (int i = 0; i < 10000; ++i) text += "O\tthing " + std::to_string(i) + "\t0\n";
  text += "O\tbowl\t0\nS\tcontains\t{";
  for (int i = 0; i < 100000; ++i) text += (i ? "," : "") + std::string("grain");
  text += "}\nM\tmix\t<Assumed>\nO\tbowl\t0\nS\tmixed\n//\n";
  const ReadResult result = read_text(text, "huge.txt");
  EXPECT_TRUE(result.diagnostics.empty());
  ASSERT_EQ(result.foon.unit_count(), 1u);
  EXPECT_EQ(result.foon.unit(0).inputs.size(), 10001u);
  EXPECT_EQ(result.foon.unit(0).inputs.back().states[0].ingredients->size(), 100000u);
  EXPECT_EQ(result.foon.object_count(), 10002u);
}

// Found by fuzz_text_reader: an empty flag field before a 4th field threw from std::stoi.
TEST(Robustness, AnEmptyFlagFieldIsAnError) {
  const ReadResult result = read_text("O\tonion\t\t[bowl]\nM\tstir\t0:01\t0:02\nO\tonion\t1\n//\n", "f.txt");
  ASSERT_EQ(count_errors(result.diagnostics), 1u);
  EXPECT_EQ(result.diagnostics[0].message, "the motion identifier must be 0 or 1, not ''");
}

// Found by fuzz_text_reader: a carriage return before a trailing blank field stayed in the
// last real field, and went when the file was written back without the blank field.
TEST(Robustness, CarriageReturnsBeforeTrailingBlankFieldsAreDropped) {
  const ReadResult result = read_text("O\tpot\t0\nM\tstir\t<Assumed>\r\t \nO\tpot\t0\n//\n", "cr.txt");
  ASSERT_EQ(result.foon.unit_count(), 1u);
  EXPECT_EQ(result.foon.unit(0).motion.time_fields, std::vector<std::string>{"<Assumed>"});
}

// Found by fuzz_json_reader: a number too large for a double threw out_of_range, not a
// parse error.
TEST(Robustness, AHugeNumberInJsonIsAnError) {
  const ReadResult result = read_json("[1" + std::string(400, '0') + "]", "n.json");
  ASSERT_EQ(count_errors(result.diagnostics), 1u);
  EXPECT_EQ(result.diagnostics[0].message.rfind("invalid JSON: number overflow", 0), 0u)
      << result.diagnostics[0].message;
}

// Found by fuzzing, when the NUL went unreported: the line is still read as written (so
// that a round trip keeps it), and the byte is an error.
TEST(Robustness, ANulByteIsAnErrorAndTheLineIsStillRead) {
  const std::string text("O\tcup\t0\nM\tfill\t<Assumed>\nO\tcup\0\t1", 33);
  const ReadResult result = read_text(text, "nul.txt");
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].message, "control character U+0000 (NUL) in the text (is this a binary file?)");
  ASSERT_EQ(result.foon.unit_count(), 1u);
  EXPECT_EQ(result.foon.unit(0).outputs[0].label, std::string("cup\0", 4));
  EXPECT_TRUE(result.foon.unit(0).outputs[0].in_motion());
}

// Found by fuzzing: yaml-cpp's LoadAll never returned on these six bytes (the reason the
// kitchens are read with libyaml now).
TEST(Robustness, AFlowEndWithoutAStartInAYamlKitchenIsAnError) {
  std::vector<Diagnostic> diagnostics;
  EXPECT_TRUE(read_object_list_text(", ]3]\n", "k.yaml", true, diagnostics).empty());
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].severity, Severity::error);
  EXPECT_EQ(diagnostics[0].message.rfind("invalid YAML: ", 0), 0u) << diagnostics[0].message;
}

}  // namespace
}  // namespace foon
