// The label rule's property: for labels made of characters of every Unicode general
// category, each writer either refuses the FOON (WriteError) or writes what its reader
// reads back to the same FOON; and a label the rule refuses, every writer refuses.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>
#include <vector>

#include "foon/annotation/annotation.h"
#include "foon/annotation/importer.h"
#include "foon/formats/formats.h"
#include "foon/formats/pack/pack.h"
#include "foon/formats/writers.h"
#include "foon/util/file_bytes.h"

namespace foon {
namespace {

/// A code point of each general category (several for the ones that matter to a format),
/// with the category as Unicode gives it. The table is the test's own: it does not ask the
/// rule which characters are refused.
struct Sample {
  char32_t code_point;
  const char* category;
};
const std::vector<Sample> samples = {
    {'A', "Lu"},
    {0xC9, "Lu"},
    {'z', "Ll"},
    {0xE9, "Ll"},
    {0x1C5, "Lt"},
    {0x2B0, "Lm"},
    {0x4E2D, "Lo"},
    {0x5D0, "Lo"},
    {0x301, "Mn"},
    {0xFE0F, "Mn"},
    {0x903, "Mc"},
    {0x20DD, "Me"},
    {'7', "Nd"},
    {0x663, "Nd"},
    {0x2160, "Nl"},
    {0xBD, "No"},
    {'_', "Pc"},
    {'-', "Pd"},
    {0x2013, "Pd"},
    {'(', "Ps"},
    {'[', "Ps"},
    {'{', "Ps"},
    {')', "Pe"},
    {']', "Pe"},
    {'}', "Pe"},
    {0xAB, "Pi"},
    {0xBB, "Pf"},
    {',', "Po"},
    {'#', "Po"},
    {'"', "Po"},
    {'\'', "Po"},
    {'\\', "Po"},
    {'/', "Po"},
    {'*', "Po"},
    {':', "Po"},
    {'!', "Po"},
    {'&', "Po"},
    {'<', "Sm"},
    {'>', "Sm"},
    {'|', "Sm"},
    {0x20AC, "Sc"},
    {'^', "Sk"},
    {'`', "Sk"},
    {0x1F345, "So"},
    {' ', "Zs"},
    {0xA0, "Zs"},
    {0x3000, "Zs"},
    {0x2028, "Zl"},
    {0x2029, "Zp"},
    {0x0, "Cc"},
    {'\t', "Cc"},
    {'\n', "Cc"},
    {'\r', "Cc"},
    {0x1B, "Cc"},
    {0x7F, "Cc"},
    {0x81, "Cc"},
    {0x85, "Cc"},
    {0x9F, "Cc"},
    {0xAD, "Cf"},
    {0x200B, "Cf"},
    {0x200D, "Cf"},
    {0x202E, "Cf"},
    {0x2066, "Cf"},
    {0xFEFF, "Cf"},
    {0xE0041, "Cf"},
    {0xE000, "Co"},
    {0x10FFFD, "Co"},
    {0x378, "Cn"},
    {0xFFFF, "noncharacter"},
    {0xFDD0, "noncharacter"},
    {0x1FFFE, "noncharacter"},
};

bool refused_category(const std::string& category) {
  return category == "Cc" || category == "Cf" || category == "Zl" || category == "Zp" || category == "noncharacter";
}

std::string utf8(char32_t c) {
  std::string out;
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  return out;
}

struct Label {
  std::string text;
  bool refused;  ///< by the category table, or blank
};

/// "kni" + each sample + "fe", then random mixtures of samples and letters.
std::vector<Label> generated_labels() {
  std::vector<Label> labels;
  for (const Sample& s : samples) {
    labels.push_back({"kni" + utf8(s.code_point) + "fe", refused_category(s.category)});
    labels.push_back({utf8(s.code_point), refused_category(s.category)});  // alone: "*" is a motion, not a marker
  }
  std::mt19937 random(17);
  std::uniform_int_distribution<std::size_t> pick(0, samples.size() - 1), length(1, 5), letter(0, 25);
  for (int n = 0; n < 400; ++n) {
    Label label{"", false};
    const std::size_t size = length(random);
    for (std::size_t k = 0; k < size; ++k) {
      if (random() % 2) {
        label.text += static_cast<char>('a' + letter(random));
      } else {
        const Sample& s = samples[pick(random)];
        label.text += utf8(s.code_point);
        label.refused = label.refused || refused_category(s.category);
      }
    }
    labels.push_back(label);
  }
  // A blank label is no label: every writer refuses it (FOON text cannot write one).
  for (Label& label : labels)
    label.refused = label.refused || label.text.find_first_not_of(" \t\r\n\v\f") == std::string::npos;
  return labels;
}

/// One unit that holds the label in every field a FOON has.
Foon foon_holding(const std::string& label) {
  FunctionalUnit unit;
  ObjectNode input;
  input.label = label;
  input.motion_flag = 1;
  input.states.push_back(State{{}, label, {}, {}});
  input.states.push_back(State{{}, "in", label, {}});
  input.states.push_back(State{{}, "contains", {}, std::vector<std::string>{label, "salt"}});
  ObjectNode output = input;
  output.motion_flag = 0;
  output.states[0].label = "sliced";
  unit.inputs.push_back(input);
  unit.inputs.push_back(ObjectNode{{}, "knife", 0, "", {}, 0});
  unit.outputs.push_back(output);
  unit.motion.label = label;
  unit.motion.time_fields = {"<0:12,0:41>"};
  Foon foon;
  foon.add_unit(unit);
  foon.build_index();
  return foon;
}

/// The FOON's content as the id-less text writer gives it (labels that it refuses aside,
/// this is every field the test sets).
std::vector<FunctionalUnit> content(const Foon& foon) {
  auto units = foon.all_units();
  for (auto& unit : units) {
    unit.sources.clear();
    unit.motion.id.reset();
    for (auto* side : {&unit.inputs, &unit.outputs}) {
      for (auto& object : *side) {
        object.id.reset();
        for (auto& state : object.states) state.id.reset();
      }
    }
  }
  return units;
}

/// What FOON text cannot hold whatever the rule: a ',' inside an ingredient (the test puts
/// the label there) and a '*' ending a motion (a composite unit).
bool text_cannot_hold(const std::string& label) {
  return label.find(',') != std::string::npos || (label.size() > 1 && label.back() == '*');
}

bool same(const Foon& a, const Foon& b) {
  const auto x = content(a), y = content(b);
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!x[i].same_content(y[i])) return false;
  }
  return true;
}

/// Writes the FOON in a format and reads it back; nullopt when the writer refused.
std::optional<ReadResult> round_trip(const Foon& foon, Format format) {
  std::string bytes;
  try {
    bytes = write_foon(foon, format);
  } catch (const WriteError&) {
    return std::nullopt;
  }
  if (format == Format::pack) return read_pack(FileBytes::from_string(bytes), "x.foonpack", ObjectModel::level3);
  if (format == Format::json) return read_json(bytes, "x.json");
  return read_text(bytes, "x.txt");
}

std::string shown(const std::string& label) {
  std::string out;
  for (const unsigned char c : label) {
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      out += "\\x" + std::string(1, "0123456789abcdef"[c >> 4]) + "0123456789abcdef"[c & 0xF];
    }
  }
  return out;
}

TEST(LabelRoundTrip, EveryWriterRefusesOrIsReadBackTheSame) {
  std::size_t written = 0;
  for (const Label& label : generated_labels()) {
    SCOPED_TRACE("label \"" + shown(label.text) + "\"");
    const Foon foon = foon_holding(label.text);
    for (const Format format : {Format::idless, Format::lab, Format::json, Format::pack}) {
      SCOPED_TRACE(format_name(format));
      const auto read = round_trip(foon, format);
      if (label.refused) {
        EXPECT_FALSE(read) << "a label the rule refuses was written";
        continue;
      }
      // JSON and the pack hold any text: only the rule may stop them.
      if (format == Format::json || format == Format::pack) {
        ASSERT_TRUE(read) << "the writer refused";
      }
      if (!read) {
        EXPECT_TRUE(text_cannot_hold(label.text)) << "the text writer refused a label it can hold";
        continue;
      }
      ++written;
      EXPECT_EQ(count_errors(read->diagnostics), 0u);
      EXPECT_TRUE(same(read->foon, foon)) << "read back differently";
    }
  }
  EXPECT_GT(written, 1000u);  // most labels pass: the property is not vacuous
}

TEST(LabelRoundTrip, AnImportedAnnotationReadsBackTheSame) {
  std::size_t imported = 0;
  for (const Label& label : generated_labels()) {
    SCOPED_TRACE("label \"" + shown(label.text) + "\"");
    const Foon foon = foon_holding(label.text);
    std::vector<Diagnostic> diagnostics;
    std::string yaml;
    try {
      yaml = annotate::to_annotation_yaml(foon, "video", "x.txt", diagnostics);
    } catch (const WriteError&) {
      EXPECT_TRUE(label.refused || (label.text.size() > 1 && label.text.back() == '*'))
          << "the importer refused a label it can hold";
      continue;
    }
    EXPECT_FALSE(label.refused) << "a label the rule refuses was written";
    const auto again = annotate::read_annotation(yaml, "x.yaml");
    ASSERT_TRUE(again.annotation) << yaml;
    EXPECT_TRUE(same(annotate::to_subgraph(*again.annotation), foon)) << yaml;
    ++imported;
  }
  EXPECT_GT(imported, 200u);
}

}  // namespace
}  // namespace foon
