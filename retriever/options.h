#pragma once
/// foon-retrieve's command line: its option table (cli/command_line.h) and what it asks for.

#include <optional>
#include <string>
#include <vector>

#include "foon/query/goals.h"
#include "foon/query/report.h"
#include "foon/query/request_limits.h"
#include "foon/search/pddl.h"
#include "foon/search/search.h"

namespace foon::retrieve {

inline constexpr const char* tool = "foon-retrieve";

/// What a task tree is written as (--format), its name and its files' extension.
enum class TreeFormat { text, json, plan, dot, html, pddl, clips };
struct TreeFormatInfo {
  TreeFormat format;
  const char* name;
  const char* extension;  ///< pddl writes two files of its own, _domain.pddl and _problem.pddl
};
/// Every format, in the order --help lists them.
const std::vector<TreeFormatInfo>& tree_formats();
const TreeFormatInfo& tree_format_info(TreeFormat format);

/// What the command line asks for.
struct Arguments {
  std::string foon_file, kitchen_file, goals_file, motions_file, utensils_file, output_folder;
  std::vector<GoalRequest> goals;
  std::vector<search::Method> methods;
  search::Options options{.time_limit = default_time_limit};
  TreeFormat format = TreeFormat::text;
  Order order = Order::reference;
  std::string render;
  std::string review_pages;
  search::PddlForm pddl_form = search::PddlForm::foon;
  bool pddl_whole_foon = false;
  bool substitute = false;
  std::optional<std::size_t> assist;
  bool cost_given = false;
  bool summary = false;
  bool spreadsheet_safe = false;  ///< clips: cells a spreadsheet would run as formulas made text
  bool paper = false;
  bool quiet = false;
  /// -j: how many (goal, method) answers are searched at once (set once parsed: by -j, or
  /// the default, which depends on --substitute).
  std::optional<std::size_t> threads;
};

/// The command line, checked (nothing is opened); nullopt when it was answered already
/// (--help, --version, --method list). Throws UsageError.
std::optional<Arguments> parse_arguments(int argc, char** argv);

}  // namespace foon::retrieve
