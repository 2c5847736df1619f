// One FOON shared by several threads: every method on many goals of the course's data, from
// the text and from a pack, gives each thread the trees one thread gets; and a merge whose
// files are read by several threads is the merge of one. `make test-tsan` runs these under
// ThreadSanitizer, which fails them on any data race.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <thread>

#include "dataset_support.h"
#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/formats/pack/pack.h"
#include "foon/formats/writers.h"
#include "foon/merge/merge.h"
#include "foon/merge/read_ahead.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"

namespace foon::search {
namespace {

using foon::testing::data_dir;

constexpr std::size_t thread_count = 4;

struct Course {
  std::vector<AssignmentObject> kitchen, goals;
  std::set<std::string> utensils;
  std::map<std::string, double> rates;

  Course() {
    std::vector<Diagnostic> diagnostics;
    const std::string folder = data_dir() + "/foon-assignment/";
    kitchen = read_object_list(folder + "kitchen.json", diagnostics);
    goals = read_object_list(folder + "goal_nodes.json", diagnostics);
    utensils = read_utensils(folder + "utensils.txt", diagnostics);
    rates = read_motion_rates(folder + "motion.txt", diagnostics);
  }
};

/// What a thread finds for one goal by one method: the tree and its verdict.
struct Found {
  std::vector<std::size_t> units;
  SearchResult::Outcome outcome;
  bool executable;
  friend bool operator==(const Found&, const Found&) = default;
};

/// The course's five goals and every 25th object some unit makes: about 120 goals.
std::vector<std::size_t> goals_of(const Foon& foon, const Course& course) {
  std::vector<std::size_t> goals;
  for (const auto& goal : course.goals) goals.push_back(*foon.find_object(goal));
  for (std::size_t object = 0; object < foon.object_count(); object += 25) {
    if (!foon.producers(object).empty()) goals.push_back(object);
  }
  return goals;
}

/// Every (goal, method) pair, searched from `first` on, wrapping around: each thread walks
/// the list from another place, so that threads search different goals at the same moment.
std::vector<Found> search_all(const Problem& problem, const std::vector<std::size_t>& goals, std::size_t first) {
  const auto& table = methods();
  const std::size_t count = goals.size() * table.size();
  std::vector<Found> found(count);
  Options options;
  options.max_depth = 12;  // ids on goals with no tree would otherwise try every depth
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = (first + k) % count;
    const std::size_t goal = goals[i / table.size()];
    const SearchResult result = find_task_tree(problem, goal, table[i % table.size()].method, options);
    found[i] = {result.units, result.outcome, check_tree(problem, goal, result.units).executable};
  }
  return found;
}

void expect_threads_agree(const Foon& foon, const Course& course) {
  const Problem problem(foon, course.kitchen, course.utensils, course.rates);
  const std::vector<std::size_t> goals = goals_of(foon, course);
  ASSERT_GE(goals.size(), 100u);
  const std::vector<Found> alone = search_all(problem, goals, 0);
  std::vector<std::vector<Found>> together(thread_count);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < thread_count; ++t) {
    threads.emplace_back([&, t] { together[t] = search_all(problem, goals, t * alone.size() / thread_count); });
  }
  for (auto& thread : threads) thread.join();
  for (std::size_t t = 0; t < thread_count; ++t) EXPECT_TRUE(together[t] == alone) << "thread " << t;
  // Not a vacuous agreement: trees were found, and some are not executable.
  EXPECT_GT(std::count_if(alone.begin(), alone.end(), [](const Found& f) { return f.units.size() > 2; }), 100);
  EXPECT_GT(std::count_if(alone.begin(), alone.end(), [](const Found& f) { return !f.executable; }), 0);
}

TEST(Concurrency, ThreadsSearchingOneFoonReadFromTextFindWhatOneThreadFinds) {
  REQUIRE_DATASET();
  const Course course;
  const ReadResult read = read_file(data_dir() + "/foon-assignment/FOON.txt", ObjectModel::assignment);
  expect_threads_agree(read.foon, course);
}

TEST(Concurrency, ThreadsSearchingOneFoonMappedFromAPackFindWhatOneThreadFinds) {
  REQUIRE_DATASET();
  const Course course;
  const ReadResult text = read_file(data_dir() + "/foon-assignment/FOON.txt", ObjectModel::assignment);
  std::string bytes;
  write_pack(text.foon, [&](std::string_view piece) { bytes += piece; });
  const ReadResult pack =
      read_pack(FileBytes::from_string(std::move(bytes)), "course.foonpack", ObjectModel::assignment);
  ASSERT_TRUE(pack.diagnostics.empty());
  expect_threads_agree(pack.foon, course);
}

// A merge that stops early (an error, an exception) destroys its readers while some wait
// for room and others read: each must stop, none left behind, and what was handed over
// is in order. (No data needed: generated files.)
TEST(Concurrency, ReadersStoppedEarlyLeaveNoThreadBehind) {
  const auto folder = std::filesystem::temp_directory_path() / ("foon-read-ahead-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::vector<std::string> files;
  for (int i = 0; i < 200; ++i) {
    files.push_back((folder / ("video-" + std::to_string(i) + ".txt")).string());
    std::ofstream(files.back()) << "//\nO\tegg " << i << "\t0\nM\tcrack\nO\tegg " << i << "\t0\nS\tcracked\n//\n";
  }
  for (const std::size_t readers : {1, 3, 7}) {
    for (const std::size_t taken : {0, 5, 100, 200}) {
      merge::ReadAhead reader(files, ObjectModel::level3, readers);
      for (std::size_t i = 0; i < taken; ++i) {
        const ReadResult read = reader.next();
        ASSERT_EQ(read.foon.unit_count(), 1u);
        EXPECT_EQ(read.foon.text(read.foon.node(read.foon.input_nodes(0)[0]).label), "egg " + std::to_string(i));
      }
    }  // destroyed here, readers waiting or reading
  }
  std::filesystem::remove_all(folder);
}

TEST(Concurrency, AMergeReadByEightThreadsIsTheMergeOfOne) {
  REQUIRE_DATASET();
  const auto files = foon::testing::files_in("foon-lab/task-tree-generation/subgraphs/TXT", ".txt");
  ASSERT_EQ(files.size(), 111u);
  merge::MergeOptions options;
  options.by_meaning = false;  // the judgement is the same for any threads; WordNet only slows it
  options.threads = 1;
  const merge::MergeResult alone = merge::merge_files(files, options);
  options.threads = 8;
  const merge::MergeResult together = merge::merge_files(files, options);
  EXPECT_EQ(together.stats.units_read, 2488u);
  EXPECT_EQ(write_foon(together.foon, Format::json), write_foon(alone.foon, Format::json));
  ASSERT_EQ(together.diagnostics.size(), alone.diagnostics.size());
  for (std::size_t i = 0; i < alone.diagnostics.size(); ++i) {
    EXPECT_EQ(format_diagnostic("merge", together.diagnostics[i]), format_diagnostic("merge", alone.diagnostics[i]));
  }
}

}  // namespace
}  // namespace foon::search
