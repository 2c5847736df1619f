// Retrieval on the lab's own FOON (bench/lab_run.h): the 111 videos merged, the kitchen
// every object no unit makes, the goals the videos' final products. Every method answers
// every goal; what each finds is the table of docs/retrieval.md ("On the lab's FOON").

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "dataset_support.h"
#include "foon/query/request_limits.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"
#include "lab_run.h"

namespace foon::search {
namespace {

using foon::testing::data_dir;

/// What a method finds for the lab run's goals: the goals with a tree, those whose tree is
/// executable, and executable once the steps it does not need and that cannot run are left
/// out (--summary's ~), the median and the total of the trees' steps, and (optimal) the
/// trees proved the fewest steps there can be.
struct MethodRow {
  std::string method;
  std::size_t trees = 0, executable = 0, once_pruned = 0;
  double median_steps = 0;
  std::size_t total_steps = 0, proved = 0;
  friend bool operator==(const MethodRow&, const MethodRow&) = default;
};

// The recorded answers. The object model decides what the kitchen holds and which goals
// are one: when it changes, run the test and take the rows it prints in place of these
// (and the table of docs/retrieval.md).
constexpr std::size_t expected_videos = 111, expected_kitchen = 799, expected_goals = 109;
// clang-format off
const std::vector<MethodRow> expected_rows = {
    // method          trees  executable  once pruned  median  total  proved
    {"ids",            109,   20,         0,           39,     5830,  0},
    {"success-rate",   109,   16,         2,           206,    19608, 0},
    {"fewest-inputs",  109,   6,          6,           78,     9038,  0},
    {"bfs",            109,   16,         2,           206,    19608, 0},
    {"optimal",        44,    44,         0,           19,     1022,  44},
    {"knuth",          44,    44,         0,           21,     1265,  0},
};
// clang-format on

std::string printed(const MethodRow& row) {
  char line[160];
  std::snprintf(line, sizeof line, "{\"%s\", %zu, %zu, %zu, %g, %zu, %zu},", row.method.c_str(), row.trees,
                row.executable, row.once_pruned, row.median_steps, row.total_steps, row.proved);
  return line;
}

void PrintTo(const MethodRow& row, std::ostream* out) {
  *out << printed(row);
}

double median(std::vector<std::size_t> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? static_cast<double>(values[middle])
                                : (static_cast<double>(values[middle - 1]) + static_cast<double>(values[middle])) / 2;
}

/// Merged once for every test here.
class LabRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (data_dir().empty()) return;
    run_ = new bench::LabRun(bench::lab_run(data_dir() + "/foon-lab/foon_api-FOON-111"));
    problem_ = new Problem(run_->foon, run_->kitchen, {}, {});
  }
  static void TearDownTestSuite() {
    delete problem_;
    delete run_;
    problem_ = nullptr;
    run_ = nullptr;
  }
  static bench::LabRun* run_;
  static Problem* problem_;
};
bench::LabRun* LabRunTest::run_ = nullptr;
Problem* LabRunTest::problem_ = nullptr;

TEST_F(LabRunTest, TheKitchenAndTheGoalsAreWhatTheVideosGive) {
  REQUIRE_DATASET();
  EXPECT_EQ(run_->videos, expected_videos);
  EXPECT_EQ(run_->kitchen.size(), expected_kitchen);
  EXPECT_EQ(run_->goals.size(), expected_goals);
  for (const auto goal : run_->goals) {
    EXPECT_FALSE(problem_->in_kitchen(goal)) << run_->foon.object(goal).label;  // each is made by some unit
  }
}

// With the tool's default time limit; optimal proves each tree in a fraction of it
// (bench/foon_bench.cc times the hardest).
TEST_F(LabRunTest, EachMethodFindsTheRecordedTreesAndOptimalProvesThemAll) {
  REQUIRE_DATASET();
  Options options;
  options.time_limit = retrieve::default_time_limit;
  std::vector<MethodRow> rows;
  std::vector<std::size_t> fewest(run_->goals.size(), 0);  // optimal's steps, 0: no tree
  // Each method's executable trees, as (goal, steps): none can be shorter than optimal's.
  std::vector<std::pair<std::size_t, std::size_t>> executable_trees;
  for (const auto& info : methods()) {
    MethodRow row{.method = info.name};
    std::vector<std::size_t> steps;
    for (std::size_t i = 0; i < run_->goals.size(); ++i) {
      const std::size_t goal = run_->goals[i];
      const SearchResult result = find_task_tree(*problem_, goal, info.method, options);
      if (result.outcome != SearchResult::Outcome::found) continue;
      ++row.trees;
      steps.push_back(result.units.size());
      row.proved += result.proved;
      const TreeCheck check = check_tree(*problem_, goal, result.units);
      const bool executable = check.executable && check.left_out.empty();
      row.executable += executable;
      row.once_pruned += check.executable && !check.left_out.empty();
      if (check.executable) executable_trees.emplace_back(i, result.units.size());
      if (info.method == Method::optimal) {
        EXPECT_TRUE(executable) << run_->foon.object(goal).label;
        fewest[i] = result.units.size();
      }
    }
    row.total_steps = 0;
    for (const auto n : steps) row.total_steps += n;
    row.median_steps = median(steps);
    rows.push_back(row);
  }
  std::string all_rows;
  for (const auto& row : rows) all_rows += printed(row) + "\n";
  EXPECT_EQ(rows, expected_rows) << "found:\n" << all_rows;
  const auto optimal = std::find_if(rows.begin(), rows.end(), [](const MethodRow& r) { return r.method == "optimal"; });
  ASSERT_NE(optimal, rows.end());
  EXPECT_EQ(optimal->proved, optimal->trees);  // none left to the time limit
  for (const auto& [i, steps] : executable_trees) {
    SCOPED_TRACE(run_->foon.object(run_->goals[i]).label);
    EXPECT_GT(fewest[i], 0u);
    EXPECT_LE(fewest[i], steps);
  }
}

}  // namespace
}  // namespace foon::search
