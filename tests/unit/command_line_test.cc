// The shared command-line parser: the conventions every tool gets from its one table.

#include "cli/command_line.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/run_tool.h"

namespace {

using foon::cli::Choice;
using foon::cli::CommandLine;
using foon::cli::Completes;

/// A small tool: files, -o FILE (repeatable), -f FORMAT (a choice), --goal/--state pairs,
/// -q, and --stats[=text|json].
struct Toy {
  std::vector<std::string> files, outputs, events;
  std::string format = "idless";
  std::string stats;
  bool quiet = false;
  CommandLine command_line{{"foon-toy", "Usage: foon-toy FILE...\n", "Does toy things.\n", "  0  done\n"}};

  Toy() {
    command_line.operands("FILE", files);
    command_line.option("-o,--output", "FILE", "write to FILE", [this](const std::string& v) { outputs.push_back(v); });
    command_line.option("-f,--format", "FORMAT", "the format", Choice{"format", {"idless", "json", "lab"}, ""},
                        [this](const std::string& v) { format = v; });
    command_line.heading("Goals");
    command_line.option(
        "--goal", "LABEL", "a goal", [this](const std::string& v) { events.push_back("goal " + v); },
        Completes::nothing);
    command_line.option(
        "--state", "S", "its state", [this](const std::string& v) { events.push_back("state " + v); },
        Completes::nothing);
    command_line.flag("-q,--quiet", "say less", quiet);
    command_line.flag(
        "--stats", "counts", [this](const std::string& v) { stats = v; }, Choice{"form", {"text", "json"}, ""}, "text");
  }

  bool parse(std::vector<const char*> words) {
    words.insert(words.begin(), "foon-toy");
    return command_line.parse(static_cast<int>(words.size()), words.data());
  }
};

std::string usage_error(std::vector<const char*> words) {
  Toy toy;
  try {
    toy.parse(std::move(words));
  } catch (const foon::UsageError& e) {
    return e.message;
  }
  return "(no error)";
}

TEST(CommandLine, TakesValuesInEveryConventionalSpelling) {
  Toy toy;
  ASSERT_TRUE(toy.parse({"a", "--output", "x", "--output=y", "-oz", "-qfjson", "--", "-b", "--c"}));
  EXPECT_EQ(toy.files, (std::vector<std::string>{"a", "-b", "--c"}));
  EXPECT_EQ(toy.outputs, (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(toy.format, "json");
  EXPECT_TRUE(toy.quiet);
}

TEST(CommandLine, StandardInputAndAnEmptyWordAreFiles) {
  Toy toy;
  ASSERT_TRUE(toy.parse({"-", ""}));
  EXPECT_EQ(toy.files, (std::vector<std::string>{"-", ""}));
}

TEST(CommandLine, ARepeatedSingleValueKeepsTheLast) {
  Toy toy;
  ASSERT_TRUE(toy.parse({"-f", "lab", "--format", "json"}));
  EXPECT_EQ(toy.format, "json");
}

TEST(CommandLine, HandsValuesOverInCommandLineOrder) {
  Toy toy;
  ASSERT_TRUE(toy.parse({"--goal", "tea", "--state", "hot", "--goal", "salad", "--state", "mixed"}));
  EXPECT_EQ(toy.events, (std::vector<std::string>{"goal tea", "state hot", "goal salad", "state mixed"}));
}

TEST(CommandLine, AFlagMayTakeAChoiceAfterAnEqualsSign) {
  Toy plain, json;
  ASSERT_TRUE(plain.parse({"--stats", "a"}));
  EXPECT_EQ(plain.stats, "text");
  EXPECT_EQ(plain.files, std::vector<std::string>{"a"});
  ASSERT_TRUE(json.parse({"--stats=json"}));
  EXPECT_EQ(json.stats, "json");
  EXPECT_EQ(usage_error({"--stats=xml"}), "unknown form 'xml'; expected text or json");
}

TEST(CommandLine, UsageErrorsSayWhatWasWrong) {
  EXPECT_EQ(usage_error({"--ouput", "x"}), "unknown option '--ouput'; did you mean '--output'?");
  EXPECT_EQ(usage_error({"--frobnicate=1"}), "unknown option '--frobnicate'");
  EXPECT_EQ(usage_error({"-f", "jsonn"}), "unknown format 'jsonn'; did you mean 'json'?");
  EXPECT_EQ(usage_error({"-f", "yaml"}), "unknown format 'yaml'; expected idless, json or lab");
  EXPECT_EQ(usage_error({"a", "-o"}), "option --output needs a value");
}

TEST(CommandLine, HelpAndVersionEndTheParse) {
  Toy toy;
  testing::internal::CaptureStdout();
  EXPECT_FALSE(toy.parse({"a", "--help", "--no-such-option"}));
  EXPECT_EQ(testing::internal::GetCapturedStdout(), toy.command_line.help());
  testing::internal::CaptureStdout();
  EXPECT_FALSE(toy.parse({"--version"}));
  EXPECT_EQ(testing::internal::GetCapturedStdout(), std::string("foon-toy ") + foon::cli::version() + "\n");
}

TEST(CommandLine, HelpListsEveryOptionInOneLayout) {
  Toy toy;
  EXPECT_EQ(toy.command_line.help(),
            "Usage: foon-toy FILE...\n"
            "\n"
            "Does toy things.\n"
            "\n"
            "Options:\n"
            "  -o, --output FILE      write to FILE\n"
            "  -f, --format FORMAT    the format\n"
            "\n"
            "Goals:\n"
            "      --goal LABEL       a goal\n"
            "      --state S          its state\n"
            "  -q, --quiet            say less\n"
            "      --stats[=text|json]\n"
            "                         counts\n"
            "  -h, --help             print this help and exit\n"
            "      --version          print the version and exit\n"
            "\n"
            "Exit status:\n"
            "  0  done\n");
}

TEST(CommandLine, CompletionKnowsOptionsChoicesAndFiles) {
  Toy toy;
  const std::string script = toy.command_line.bash_completion();
  EXPECT_NE(script.find("-f|--format) COMPREPLY=($(compgen -W 'idless json lab' -- \"$cur\")); return ;;"),
            std::string::npos);
  EXPECT_NE(script.find("--goal) COMPREPLY=(); return ;;"), std::string::npos);
  EXPECT_NE(script.find("-o|--output) COMPREPLY=($(compgen -f -- \"$cur\")); return ;;"), std::string::npos);
  EXPECT_NE(script.find("compgen -W '--output --format --goal --state --quiet --stats --help --version'"),
            std::string::npos);
  EXPECT_NE(script.find("complete -o filenames -F _foon_toy foon-toy"), std::string::npos);
}

TEST(RunTool, ABugIsAnInternalErrorWithItsOwnExitCodeNotBadInput) {
  ::testing::internal::CaptureStderr();
  const int status = foon::run_tool("foon-test", []() -> int { throw std::logic_error("the index is not built"); });
  EXPECT_EQ(status, 70);
  EXPECT_EQ(
      ::testing::internal::GetCapturedStderr(),
      "foon-test: error: internal error (a bug in foon-test, not in the input: please report it): the index is not "
      "built\n");
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(
      foon::run_tool("foon-test", []() -> int { throw std::length_error("a FOON may hold at most 4 GiB of labels"); }),
      3);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "foon-test: error: a FOON may hold at most 4 GiB of labels\n");
}

}  // namespace
