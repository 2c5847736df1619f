// The label rule (foon/formats/label_rule.h) in every reader: each character of the rule, written
// as each format writes it, is refused with its code point, line and column.
#include "foon/formats/label_rule.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "foon/annotation/annotation.h"
#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/formats/label_check.h"
#include "foon/formats/pack/pack.h"
#include "foon/formats/vocabulary.h"
#include "foon/formats/writers.h"
#include "foon/merge/labels.h"
#include "foon/util/file_bytes.h"
#include "test_support.h"

namespace foon {
namespace {

using testing::messages;

/// One refused character: as raw UTF-8, as a YAML and a JSON escape, and how it is named.
struct Row {
  std::string raw, yaml, json, name;
};
const std::vector<Row> rows = {
    {"\xC2\x81", "\\x81", "\\u0081", "control character U+0081 (HOP)"},
    {"\xC2\x85", "\\x85", "\\u0085", "control character U+0085 (NEL)"},
    {"\xE2\x80\xA8", "\\u2028", "\\u2028", "line separator U+2028"},
    {"\xE2\x80\xA9", "\\u2029", "\\u2029", "paragraph separator U+2029"},
    {"\xE2\x80\x8B", "\\u200b", "\\u200b", "invisible format character U+200B (ZERO WIDTH SPACE)"},
    {"\xEF\xBB\xBF", "\\ufeff", "\\ufeff",
     "invisible format character U+FEFF (ZERO WIDTH NO-BREAK SPACE, the byte order mark)"},
    {"\x7F", "\\x7f", "\\u007f", "control character U+007F (DEL)"},
    {"\x1B", "\\e", "\\u001b", "control character U+001B (ESC)"},
    {std::string(1, '\0'), "\\0", "\\u0000", "control character U+0000 (NUL)"},
    {"\xEF\xBF\xBF", "\\uffff", "\\uffff", "noncharacter U+FFFF"},
};

/// The end of a text reader's sentence for a raw character: C0 controls suggest a binary file.
std::string in_the_text(const Row& row) {
  const bool c0 = row.raw.size() == 1;
  return row.name + (c0 ? " in the text (is this a binary file?)" : " in the text, which no label may hold");
}
std::string in_a_field(const Row& row) {
  return "holds the " + row.name + " at character 4, which no label may hold";
}

std::string write_temporary(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("foon-rule-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

TEST(LabelRule, NamesEachKindOfRefusedCharacterAndAllowsTheRest) {
  EXPECT_EQ(refused_code_point(0x85), "control character U+0085 (NEL)");
  EXPECT_EQ(refused_code_point(0x9F), "control character U+009F (APC)");
  EXPECT_EQ(refused_code_point(0x202E), "invisible format character U+202E");
  EXPECT_EQ(refused_code_point(0xE0041), "invisible format character U+E0041");
  EXPECT_EQ(refused_code_point(0x10FFFF), "noncharacter U+10FFFF");
  for (const char32_t allowed : {U' ', U'~', U'\u00A0', U'\u00E9', U'\u0301', U'\u3000', U'\uE000', U'\U0001F345'}) {
    EXPECT_FALSE(refused_code_point(allowed)) << static_cast<unsigned>(allowed);
  }
  const auto fault = find_char_fault(
      "a\xC3\xA9"
      "b\xE2\x80\x8B",
      false);
  ASSERT_TRUE(fault);
  EXPECT_EQ(fault->offset, 4u);     // bytes
  EXPECT_EQ(fault->character, 4u);  // characters: a é b, then U+200B
}

TEST(LabelRule, TheTextReaderRefusesEachAtItsLineAndColumn) {
  for (const Row& row : rows) {
    const auto result = read_text("//\nO\tkni" + row.raw + "fe\t1\nS\twhole\nM\tslice\nO\tonion\t0\n//\n", "t.txt");
    EXPECT_EQ(messages(result), std::vector<std::string>{"test: error: t.txt:2:6: " + in_the_text(row)});
  }
}

TEST(LabelRule, BothJsonShapesRefuseEachEscape) {
  for (const Row& row : rows) {
    const auto ours =
        read_json(R"({"functional_units": [{"input_nodes": [{"object_label": "kni)" + row.json +
                      R"(fe"}], "motion_node": {"motion_label": "a"}, "output_nodes": [{"object_label": "b"}]}]})",
                  "o.json");
    EXPECT_EQ(messages(ours), std::vector<std::string>{"test: error: o.json:1:57: the string " + in_a_field(row)});
    const auto lab = read_json(R"([{"input_nodes": [{"label": "b", "states": ["kni)" + row.json +
                                   R"(fe"]}], "motion_node": "a", "output_nodes": [{"label": "c"}]}])",
                               "l.json");
    EXPECT_EQ(messages(lab), std::vector<std::string>{"test: error: l.json:1:45: the string " + in_a_field(row)});
  }
}

TEST(LabelRule, AnnotationsRefuseEachEscapeAndEachRawCharacter) {
  const std::string head = "video:\n  id: v\nunits:\n  - motion: slice\n    inputs:\n      - object: ";
  const std::string tail = "\n    outputs:\n      - object: onion\n";
  for (const Row& row : rows) {
    const auto escaped = annotate::read_annotation(head + "\"kni" + row.yaml + "fe\"" + tail, "e.yaml");
    EXPECT_EQ(messages(escaped.diagnostics).front(), "test: error: e.yaml:6:17: 'object' " + in_a_field(row));
    const auto raw = annotate::read_annotation(head + "kni" + row.raw + "fe" + tail, "r.yaml");
    EXPECT_EQ(messages(raw.diagnostics), std::vector<std::string>{"test: error: r.yaml:6:20: " + in_the_text(row)});
  }
}

TEST(LabelRule, KitchensAndGoalsRefuseEachEscape) {
  for (const Row& row : rows) {
    std::vector<Diagnostic> json, yaml;
    read_object_list_text(R"([{"label": "kni)" + row.json + R"(fe"}])", "k.json", false, json);
    EXPECT_EQ(messages(json), std::vector<std::string>{"test: error: k.json:1:12: the string " + in_a_field(row)});
    read_object_list_text("- label: \"kni" + row.yaml + "fe\"\n", "k.yaml", true, yaml);
    EXPECT_EQ(messages(yaml), std::vector<std::string>{"test: error: k.yaml:1:10: the string " + in_a_field(row)});
  }
}

TEST(LabelRule, LabelsFilesRefuseEachEscape) {
  for (const Row& row : rows) {
    const auto path = write_temporary("labels.yaml", "objects:\n  \"kni" + row.yaml + "fe\": knife\n");
    std::vector<Diagnostic> diagnostics;
    merge::read_label_rules(path, diagnostics);
    ASSERT_EQ(diagnostics.size(), 1u) << row.name;
    EXPECT_EQ(diagnostics[0].line, 2u);
    EXPECT_EQ(diagnostics[0].message, "the entry " + in_a_field(row));
    std::filesystem::remove(path);
  }
}

TEST(LabelRule, ListFilesRefuseEachRawCharacter) {
  for (const Row& row : rows) {
    std::vector<Diagnostic> rates, utensils;
    const auto rates_path = write_temporary("motion.txt", "slice\t0.5\nkni" + row.raw + "fe\t0.3\n");
    read_motion_rates(rates_path, rates);
    EXPECT_EQ(messages(rates), std::vector<std::string>{"test: error: " + rates_path + ":2:4: " + in_the_text(row)});
    const auto utensils_path = write_temporary("utensils.txt", "bowl\nkni" + row.raw + "fe\n");
    read_utensils(utensils_path, utensils);
    EXPECT_EQ(messages(utensils),
              std::vector<std::string>{"test: error: " + utensils_path + ":2:4: " + in_the_text(row)});
    std::filesystem::remove(rates_path);
    std::filesystem::remove(utensils_path);
  }
  const auto folder = std::filesystem::temp_directory_path() / ("foon-rule-index-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "FOON-object_index.txt") << "1\tbowl\n2\tkni\xC2\x85"
                                                     "fe\n";
  std::ofstream(folder / "FOON-state_index.txt");  // empty tables: an index folder holds all three
  std::ofstream(folder / "FOON-motion_index.txt");
  std::vector<Diagnostic> diagnostics;
  const Vocabulary vocabulary = Vocabulary::read_folder(folder.string(), diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].line, 2u);
  EXPECT_EQ(diagnostics[0].column, 6u);
  EXPECT_EQ(diagnostics[0].message, "control character U+0085 (NEL) in the text, which no label may hold");
  EXPECT_FALSE(vocabulary.id_of(VocabularyKind::object,
                                "kni\xC2\x85"
                                "fe"));
  std::filesystem::remove_all(folder);
}

TEST(LabelRule, APackHoldingARefusedLabelIsRefused) {
  // A pack is written from a FOON with a label of the same length, which is then changed
  // byte for byte and the checksum made again, as a hostile pack would be.
  for (const Row& row : rows) {
    const std::string stand_in(row.raw.size(), 'x');
    std::string bytes =
        write_foon(read_text("//\nO\tkni" + stand_in + "fe\t1\nM\tslice\nO\tb\t0\n//\n", "p.txt").foon, Format::pack);
    const auto at = bytes.find("kni" + stand_in + "fe");
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at + 3, stand_in.size(), row.raw);
    seal_pack(bytes);
    const auto result = read_pack(FileBytes::from_string(bytes), "p.foonpack", ObjectModel::level3);
    ASSERT_EQ(result.diagnostics.size(), 1u) << row.name;
    EXPECT_NE(result.diagnostics[0].message.find(": " + in_the_text(row)), std::string::npos)
        << result.diagnostics[0].message;
  }
}

TEST(LabelRule, EveryWriterRefusesAFoonBuiltWithARefusedLabel) {
  FunctionalUnit unit;
  unit.inputs.push_back(ObjectNode{{},
                                   "kni\xC2\x85"
                                   "fe",
                                   1,
                                   "",
                                   {},
                                   0});
  unit.motion.label = "slice";
  unit.outputs.push_back(ObjectNode{{}, "onion", 0, "", {}, 0});
  Foon foon;
  foon.add_unit(unit);
  const std::string expected =
      "cannot write the label \"kni<U+0085>fe\": it holds the control character U+0085 (NEL) at character 4, which no "
      "label "
      "may hold";
  for (const Format format :
       {Format::idless, Format::assignment, Format::lab, Format::json, Format::json_lab, Format::dot, Format::pack}) {
    try {
      write_foon(foon, format);
      ADD_FAILURE() << format_name(format) << " wrote it";
    } catch (const WriteError& e) {
      EXPECT_EQ(e.what(), expected);
    }
  }
}

TEST(LabelRule, TheTextWriterRefusesWhatFoonTextCannotHold) {
  FunctionalUnit unit;
  unit.inputs.push_back(
      ObjectNode{{}, "bowl", 1, "", {State{{}, "contains", {}, std::vector<std::string>{"salt, coarse"}}}, 0});
  unit.motion.label = "mix";
  unit.outputs.push_back(ObjectNode{{}, "bowl", 0, "", {}, 0});
  Foon ingredient;
  ingredient.add_unit(unit);
  EXPECT_THROW(
      {
        try {
          write_foon(ingredient, Format::idless);
        } catch (const WriteError& e) {
          EXPECT_STREQ(e.what(),
                       "cannot write the ingredient \"salt, coarse\" in FOON text, where ',' separates ingredients "
                       "(JSON or a pack can hold it)");
          throw;
        }
      },
      WriteError);
  EXPECT_NO_THROW(write_foon(ingredient, Format::json));
}

}  // namespace
}  // namespace foon

namespace foon {
namespace {

// No label is empty: an empty related object or ingredient is a warning where it stands
// and is not kept, in FOON text, JSON and annotations alike.
TEST(EmptyLabels, AnEmptyRelatedObjectOrIngredientIsAWarningAndNotKept) {
  const auto text =
      read_text("//\nO\tbowl\t1\nS\ton\t[]\nS\tcontains\t{salt,,pepper,}\nM\tmix\nO\tbowl\t0\n//\n", "e.txt");
  EXPECT_EQ(testing::messages(text),
            (std::vector<std::string>{"test: warning: e.txt:3:6: empty related object '[]' is not kept",
                                      "test: warning: e.txt:4:18: empty ingredient in '{salt,,pepper,}' is not kept",
                                      "test: warning: e.txt:4:26: empty ingredient in '{salt,,pepper,}' is not kept"}));
  EXPECT_EQ(write_foon(text.foon, Format::idless),
            "//\nO\tbowl\t1\nS\ton\nS\tcontains\t{salt,pepper}\nM\tmix\nO\tbowl\t0\n//\n");
  const auto json = read_json(
      R"({"functional_units": [{"input_nodes": [{"object_label": "bowl", "object_states": [{"state_label": "on", "relative_object": ""}], "ingredients": ["salt", ""]}], "motion_node": {"motion_label": "mix"}, "output_nodes": [{"object_label": "bowl"}]}]})",
      "e.json");
  EXPECT_EQ(testing::messages(json),
            (std::vector<std::string>{"test: warning: e.json:1:124: empty related object is not kept",
                                      "test: warning: e.json:1:154: empty ingredient is not kept"}));
  const auto annotation = annotate::read_annotation(
      "video:\n  id: v\nunits:\n  - motion: mix\n    inputs:\n      - object: bowl\n        states: [{on: \"\"}, "
      "{contains: [salt, \" \"]}]\n    outputs:\n      - object: bowl\n",
      "e.yaml");
  ASSERT_TRUE(annotation.annotation);
  EXPECT_EQ(testing::messages(annotation.diagnostics),
            (std::vector<std::string>{"test: warning: e.yaml:7:23: the object of 'on' is blank and not kept",
                                      "test: warning: e.yaml:7:46: an ingredient is blank and not kept"}));
}

}  // namespace
}  // namespace foon
