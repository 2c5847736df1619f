#include "foon/annotation/annotation.h"

#include <gtest/gtest.h>

#include "foon/annotation/importer.h"
#include "foon/formats/writers.h"
#include "foon/formats/yaml_writer.h"
#include "foon/present/review_page.h"
#include "test_support.h"

namespace foon::annotate {
namespace {

TEST(ParseTime, AcceptsMinutesHoursFractionsAndSeconds) {
  EXPECT_EQ(parse_time("0:12"), 12.0);
  EXPECT_EQ(parse_time("12:05"), 725.0);
  EXPECT_EQ(parse_time("1:02:03"), 3723.0);
  EXPECT_EQ(parse_time("0:12.5"), 12.5);
  EXPECT_EQ(parse_time("42"), 42.0);
  for (const char* bad : {"1:75", "1:5", "1:116", "3:0s7", "a:bc", "", "1:00:75", ":12"}) {
    EXPECT_FALSE(parse_time(bad)) << bad;
  }
}

constexpr const char* annotation =
    "video:\n  id: lamp\n  source: [https://example.org/a, https://example.org/b]\nunits:\n"
    "  - motion: pour*\n    start: 12\n    end: \"0:20\"\n    actor: robot\n    success_rate: 0.8\n"
    "    inputs:\n      - &jug {object: jug, in_motion: true, states: [{contains: [water]}, on]}\n"
    "    outputs:\n      - object: jug\n        goal: true\n        states: [{greased: [butter]}, {on: {ingredients: "
    "[salt]}}, {contains: {object: bowl}}]\n";

TEST(ReadAnnotation, KeepsYamlBooleanWordsAndReadsEveryForm) {
  const auto result = read_annotation(annotation, "a.yaml");
  ASSERT_TRUE(result.annotation) << testing::messages(result.diagnostics)[0];
  EXPECT_TRUE(result.diagnostics.empty());
  const Annotation& a = *result.annotation;
  EXPECT_EQ(a.sources, (std::vector<std::string>{"https://example.org/a", "https://example.org/b"}));
  const AnnotatedUnit& unit = a.units[0];
  EXPECT_EQ(unit.motion, "pour");
  EXPECT_TRUE(unit.composite);
  EXPECT_EQ(unit.start.seconds, 12.0);
  EXPECT_EQ(unit.inputs[0].node.states[1], State{.label = "on"});
  EXPECT_TRUE(unit.inputs[0].node.in_motion());
  const auto& made = unit.outputs[0].node;
  EXPECT_TRUE(made.is_goal());
  EXPECT_EQ(made.states[0], (State{.label = "greased", .ingredients = std::vector<std::string>{"butter"}}));
  EXPECT_EQ(made.states[1], (State{.label = "on", .ingredients = std::vector<std::string>{"salt"}}));
  EXPECT_EQ(made.states[2], (State{.label = "contains", .related_object = "bowl"}));
}

// Written out of time order, a video's units are drawn in the order it shows them (the
// stove, turned on at 0:40, before the eggs poured at 0:50).
TEST(ReviewDot, DrawsTheUnitsInTheOrderTheVideoShowsThem) {
  const auto result = read_annotation(
      "video: {id: eggs}\nunits:\n"
      "  - {motion: pour, start: \"0:50\", end: \"1:00\", inputs: [{object: egg}], outputs: [{object: egg, states: "
      "[{in: pan}]}]}\n"
      "  - {motion: turn on, start: \"0:40\", end: \"0:45\", inputs: [{object: stove, states: [off]}], outputs: "
      "[{object: stove, states: [\"on\"]}]}\n",
      "eggs.yaml");
  ASSERT_TRUE(result.annotation) << testing::messages(result.diagnostics)[0];
  const std::string dot = review_dot(*result.annotation);
  EXPECT_LT(dot.find("  u1 [id=\"u1\""), dot.find("  u0 [id=\"u0\"")) << dot;
  EXPECT_NE(dot.find("  ordering=out;\n"), std::string::npos) << dot;
}

TEST(ToSubgraph, WritesSourcesTimesActorAndRateAsFoonText) {
  const auto result = read_annotation(annotation, "a.yaml");
  ASSERT_TRUE(result.annotation);
  EXPECT_EQ(write_foon(to_subgraph(*result.annotation), Format::idless),
            "# Source:\thttps://example.org/a\n# Source:\thttps://example.org/b\n//\n"
            "O\tjug\t1\nS\tcontains\t{water}\nS\ton\nM\tpour*\t<12,0:20>\trobot\t0.8\n"
            "O\tjug\t0\t!\nS\tgreased\t{butter}\nS\ton\t{salt}\nS\tcontains\t[bowl]\n//\n");
}

TEST(Import, AnnotatingTheImportGivesBackTheSubgraph) {
  const auto first = read_annotation(annotation, "a.yaml");
  ASSERT_TRUE(first.annotation);
  const Foon subgraph = to_subgraph(*first.annotation);
  std::vector<Diagnostic> diagnostics;
  const std::string yaml = to_annotation_yaml(subgraph, "lamp", "lamp.txt", diagnostics);
  EXPECT_TRUE(diagnostics.empty());
  const auto again = read_annotation(yaml, "lamp.yaml");
  ASSERT_TRUE(again.annotation) << testing::messages(again.diagnostics)[0];
  EXPECT_EQ(write_foon(to_subgraph(*again.annotation), Format::idless), write_foon(subgraph, Format::idless));
}

TEST(YamlScalar, QuotesWhatYamlWouldReadOtherwise) {
  EXPECT_EQ(yaml_scalar("cutting board"), "cutting board");
  EXPECT_EQ(yaml_scalar("on"), "\"on\"");
  EXPECT_EQ(yaml_scalar("Yes"), "\"Yes\"");
  EXPECT_EQ(yaml_scalar("0:12"), "\"0:12\"");
  EXPECT_EQ(yaml_scalar("42"), "\"42\"");
  // The rest as libyaml's emitter quotes it.
  EXPECT_EQ(yaml_scalar(" peanut butter"), "' peanut butter'");
  EXPECT_EQ(yaml_scalar("say \"hi\""), "say \"hi\"");
  EXPECT_EQ(yaml_scalar("salt, pepper"), "salt, pepper");
  EXPECT_EQ(yaml_scalar("a: b"), "'a: b'");
  EXPECT_EQ(yaml_scalar("tab\there"), "\"tab\\there\"");
  EXPECT_EQ(yaml_scalar(""), "\"\"");
}

}  // namespace
}  // namespace foon::annotate
