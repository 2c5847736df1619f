// FGA's weighted FOON: who does each step (robot or human) and its success rate, carried
// through every dialect that can hold them, and read as the retrieval's rates.
#include <gtest/gtest.h>

#include "foon/annotation/annotation.h"
#include "foon/annotation/importer.h"
#include "foon/formats/formats.h"
#include "foon/formats/pack/pack.h"
#include "foon/formats/writers.h"
#include "foon/search/problem.h"
#include "foon/util/file_bytes.h"

namespace foon {
namespace {

constexpr const char* weighted =
    "O\tlettuce\t0\nS\twhole\nM\twash\t<0:01,0:05>\trobot\t0.8\nO\tlettuce\t0\nS\tclean\n//\n"
    "O\tlettuce\t0\nS\tclean\nM\ttoss\t<Assumed>\thuman\nO\tsalad\t0\nS\ttossed\n//\n"
    "O\tsalad\t0\nS\ttossed\nM\tserve\t<0:09,0:12>\nO\tsalad\t0\nS\tserved\n//\n";

/// (actor, success rate) of each unit, as read.
std::vector<std::pair<std::string, std::string>> weights(const Foon& foon) {
  std::vector<std::pair<std::string, std::string>> all;
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    const MotionNode motion = foon.expand_motion(unit);
    all.emplace_back(motion.actor, motion.success_rate);
  }
  return all;
}

const std::vector<std::pair<std::string, std::string>> expected = {{"robot", "0.8"}, {"human", ""}, {"", ""}};

TEST(WeightedFoon, ActorsAndRatesRoundTripThroughEveryDialectThatHoldsThem) {
  const Foon foon = read_text(weighted, "w.txt").foon;
  ASSERT_EQ(weights(foon), expected);
  // The course's text and the lab's JSON list have no place for them: a motion is its label.
  for (const Format format : {Format::idless, Format::lab, Format::json}) {
    SCOPED_TRACE(format_name(format));
    const std::string written = write_foon(foon, format);
    const ReadResult read = format == Format::json ? read_json(written, "w.json") : read_text(written, "w.txt");
    EXPECT_TRUE(read.diagnostics.empty()) << read.diagnostics.front().message;
    EXPECT_EQ(weights(read.foon), expected) << written;
  }
  // FGA's own JSON keys.
  const std::string json = write_foon(foon, Format::json);
  EXPECT_NE(json.find("\"robot_type\": \"robot\""), std::string::npos);
  EXPECT_NE(json.find("\"weight_success\": \"0.8\""), std::string::npos);
  const auto pack =
      read_pack(FileBytes::from_string(write_foon(foon, Format::pack)), "w.foonpack", ObjectModel::level3);
  EXPECT_EQ(weights(pack.foon), expected);
  // An annotation holds them as actor and success_rate.
  std::vector<Diagnostic> diagnostics;
  const std::string yaml = annotate::to_annotation_yaml(foon, "salad", "w.txt", diagnostics);
  EXPECT_NE(yaml.find("actor: human"), std::string::npos) << yaml;
  const auto annotation = annotate::read_annotation(yaml, "w.yaml");
  ASSERT_TRUE(annotation.annotation) << yaml;
  EXPECT_EQ(weights(annotate::to_subgraph(*annotation.annotation)), expected) << yaml;
}

TEST(WeightedFoon, RetrievalTakesTheUnitsOwnRateOverItsMotionsAndAPersonsStepAsSure) {
  const Foon foon = read_text(weighted, "w.txt", ObjectModel::assignment).foon;
  const search::Problem problem(foon, {}, {}, {{"wash", 0.3}, {"toss", 0.2}, {"serve", 0.6}});
  EXPECT_DOUBLE_EQ(problem.success_rate(0), 0.8);  // its own, not wash's 0.3
  EXPECT_TRUE(problem.by_human(1));
  EXPECT_DOUBLE_EQ(problem.success_rate(1), 1.0);
  EXPECT_FALSE(problem.by_human(2));
  EXPECT_DOUBLE_EQ(problem.success_rate(2), 0.6);  // none of its own: its motion's
}

}  // namespace
}  // namespace foon
