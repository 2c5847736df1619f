#pragma once
/// What a retrieval writes, as foon-retrieve writes it: each answer in the format asked
/// (to standard output, or a file of its own in -o DIR, a goal without a tree too), the
/// trees of --assist, the pictures of --render, the verdicts for standard error, and the
/// summary tables.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/query/answer.h"
#include "foon/query/output_names.h"
#include "foon/search/pddl.h"
#include "foon/util/diagnostics.h"

namespace foon::retrieve {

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

/// How the answers are written (foon-retrieve's output options).
struct TreeOutputRequest {
  std::string folder;  ///< -o DIR; empty: standard output
  TreeFormat format = TreeFormat::text;
  Order order = Order::reference;  ///< text: the units' order
  std::string review_pages;        ///< html: the review pages' folder, relative to the page, ending in '/'
  search::PddlForm pddl_form = search::PddlForm::foon;
  bool pddl_whole_foon = false;   ///< pddl: every unit, not the tree's
  bool spreadsheet_safe = false;  ///< clips: cells a spreadsheet would run as formulas made text
  std::string render;             ///< png or svg: each DOT file drawn beside it
  bool summary = false;           ///< the table of units per goal and method
  bool paper = false;             ///< with summary: the paper's Table I beside it
  bool quiet = false;             ///< no notes
};

/// Throws RequestError (in foon-retrieve's words) for outputs that do not go together, or
/// with the search: --render without --format dot and a folder, --paper without --summary,
/// --assist in a format that cannot mark who takes each step.
void check(const TreeOutputRequest& request, const SearchRequest& search);

struct TreeOutputs {
  NamedOutputs files;           ///< with a folder: every file (write() refuses two of one name)
  bool all_executable = false;  ///< an executable tree for every goal, by every method
};

/// Where what is printed goes, as it is made (a tree of a whole FOON is never held for
/// every goal at once).
using TextSink = std::function<void(std::string_view)>;

/// The outputs of the answers (answer_all's) to the goals, by the request's methods: the
/// verdicts said and, without a folder, the trees printed, answer by answer; the files
/// with a folder.
TreeOutputs tree_outputs(const search::Problem& problem, const std::vector<Answer>& answers,
                         const std::vector<ResolvedGoal>& goals, const SearchRequest& search,
                         const TreeOutputRequest& request, const DiagnosticSink& say, const TextSink& print);

/// --summary's tables (with --assist, the assist table too), or nothing without it: printed
/// once the files are written.
std::string summary_text(const search::Problem& problem, const std::vector<Answer>& answers,
                         const std::vector<ResolvedGoal>& goals, const SearchRequest& search,
                         const TreeOutputRequest& request);

}  // namespace foon::retrieve
