// The importer's YAML, written by libyaml's emitter, reads back as what was written: over
// generated annotations whose labels YAML would misread if they were not quoted ("on",
// "0:12", "0x1f", "a: b", "#", leading blanks, quotes, markup: hostile_labels.h), every
// part of an annotation (video, notes, times, actors, flags, states of every form) makes
// the same subgraph again.

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "foon/annotation/annotation.h"
#include "foon/annotation/importer.h"
#include "foon/formats/writers.h"
#include "hostile_labels.h"
#include "test_support.h"

namespace foon::annotate {
namespace {

const std::vector<std::string>& labels = testing::hostile_labels;
// Related objects and ingredients: FOON text keeps no ',', '[', ']', '{' or '}' there.
const std::vector<std::string> plain_labels = {"bowl", "on",         "yes",         "0:12", "42",    "a: b", "#hash",
                                               "it's", "say \"hi\"", "<b>bold</b>", "../x", "crème", " lead"};
// Notes are comment lines: a tab may stand in them.
const std::vector<std::string> notes = {"Date created:\t2019-01-01", "tab\tinside", "on", "0:12", "a: b", "it's",
                                        "<script>alert(1)</script>", "crème brûlée"};
const std::vector<std::string> relations = {"in", "on", "with", "under", "contains", "next to"};

class Generator {
 public:
  explicit Generator(unsigned seed) : random_(seed) {}

  Annotation annotation() {
    Annotation a;
    a.video_id = "video-" + std::to_string(number(1000));
    if (coin()) a.title = trimmed(pick(labels));
    for (int i = number(3); i > 0; --i)
      a.sources.push_back("https://example.org/watch?v=" + std::to_string(i) + "&t=1#x");
    for (int i = number(3); i > 0; --i) a.notes.push_back(pick(notes));
    for (int i = 1 + number(4); i > 0; --i) a.units.push_back(unit());
    return a;
  }

 private:
  AnnotatedUnit unit() {
    AnnotatedUnit u;
    u.motion = trimmed(pick(labels));
    if (!u.motion.empty() && u.motion.back() == '*') u.motion += "x";  // a trailing '*' marks a composite
    u.composite = coin();
    if (coin()) {
      const int start = number(300), end = start + number(300);
      u.start = {std::to_string(start / 60) + ":" + two_digits(start % 60), double(start), 0, 0};
      u.end = {std::to_string(end / 60) + ":" + two_digits(end % 60), double(end), 0, 0};
    }
    if (coin()) {
      u.actor = coin() ? "robot" : "human";
      if (coin()) u.success_rate = "0." + std::to_string(number(100));
    }
    for (int i = number(2); i > 0; --i) u.notes.push_back(pick(notes));
    for (int i = 1 + number(3); i > 0; --i) u.inputs.push_back(object());
    for (int i = 1 + number(2); i > 0; --i) u.outputs.push_back(object());
    return u;
  }

  AnnotatedObject object() {
    AnnotatedObject o;
    o.node.label = pick(labels);
    o.node.motion_flag = coin() ? 1 : 0;  // as the reader gives it: in_motion or not
    if (number(4) == 0) o.node.marker = "!";
    for (int i = number(4); i > 0; --i) {
      State state;
      const int form = number(4);
      if (form == 0) {
        state.label = pick(labels);
      } else if (form == 1) {
        state.label = pick(relations);
        state.related_object = trimmed(pick(plain_labels));
      } else {
        state.label = form == 2 ? pick(relations) : pick(labels);
        state.ingredients.emplace();
        for (int j = 1 + number(3); j > 0; --j) state.ingredients->push_back(trimmed(pick(plain_labels)));
      }
      o.node.states.push_back(state);
    }
    return o;
  }

  static std::string trimmed(const std::string& text) {
    const auto first = text.find_first_not_of(' '), last = text.find_last_not_of(' ');
    return text.substr(first, last - first + 1);
  }
  static std::string two_digits(int n) { return (n < 10 ? "0" : "") + std::to_string(n); }
  const std::string& pick(const std::vector<std::string>& from) { return from[number(int(from.size()))]; }
  int number(int below) { return std::uniform_int_distribution<int>(0, below - 1)(random_); }
  bool coin() { return number(2) == 1; }

  std::mt19937 random_;
};

TEST(AnnotationRoundTrip, WhatTheImporterWritesReadsBackAsTheSameAnnotation) {
  Generator generate(20261215);
  for (int i = 0; i < 400; ++i) {
    const Annotation annotation = generate.annotation();
    const Foon subgraph = to_subgraph(annotation);
    std::vector<Diagnostic> diagnostics;
    const std::string yaml = to_annotation_yaml(subgraph, annotation.video_id, "generated.txt", diagnostics);
    EXPECT_TRUE(diagnostics.empty()) << testing::messages(diagnostics)[0];
    const AnnotationResult again = read_annotation(yaml, "generated.yaml");
    ASSERT_TRUE(again.annotation) << testing::messages(again.diagnostics)[0] << "\n" << yaml;
    EXPECT_EQ(write_foon(to_subgraph(*again.annotation), Format::idless), write_foon(subgraph, Format::idless)) << yaml;
    EXPECT_EQ(again.annotation->notes, annotation.notes);
    EXPECT_EQ(again.annotation->title, annotation.title);
    ASSERT_EQ(again.annotation->units.size(), annotation.units.size());
    for (std::size_t u = 0; u < annotation.units.size(); ++u) {
      EXPECT_EQ(again.annotation->units[u].notes, annotation.units[u].notes);
      EXPECT_EQ(again.annotation->units[u].start.text, annotation.units[u].start.text);
    }
  }
}

}  // namespace
}  // namespace foon::annotate
