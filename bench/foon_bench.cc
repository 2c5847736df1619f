// Benchmarks of reading and merging: on the public data (when ../shared/data is there) and
// on synthetic FOONs of growing size, whose fitted complexity shows how merging grows.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "foon/annotation/annotation.h"
#include "foon/annotation/importer.h"
#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/formats/writers.h"
#include "foon/meaning/wordnet.h"
#include "foon/merge/merge.h"
#include "foon/present/graphviz.h"
#include "foon/present/review_page.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"
#include "synthetic_foon.h"

namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

const std::string data_dir = FOON_DATA_DIR;

void BM_ReadAssignmentFoon(benchmark::State& state) {
  const std::string text = read_bytes(data_dir + "/foon-assignment/FOON.txt");
  if (text.empty()) {
    state.SkipWithError("the FOON data folder is missing");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(foon::read_text(text, "FOON.txt", foon::ObjectModel::level3, {}, foon::Indexing::skip));
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ReadAssignmentFoon)->Unit(benchmark::kMillisecond);

// Reading and then building the graph and the object index (what a retriever needs).
void BM_ReadAndIndexAssignmentFoon(benchmark::State& state) {
  const std::string text = read_bytes(data_dir + "/foon-assignment/FOON.txt");
  if (text.empty()) {
    state.SkipWithError("the FOON data folder is missing");
    return;
  }
  for (auto _ : state) {
    const foon::ReadResult result = foon::read_text(text, "FOON.txt");
    benchmark::DoNotOptimize(result.foon.object_count());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ReadAndIndexAssignmentFoon)->Unit(benchmark::kMillisecond);

void BM_MergeRevisedSubgraphs(benchmark::State& state) {
  const std::string folder = data_dir + "/foon-lab/task-tree-generation/subgraphs/TXT";
  if (!std::filesystem::is_directory(folder)) {
    state.SkipWithError("the FOON data folder is missing");
    return;
  }
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    files.emplace_back(entry.path().filename().string(), read_bytes(entry.path().string()));
  }
  for (auto _ : state) {
    // Read (without the index, which a merge does not use) and merge, as foon-merge does,
    // from files already in memory.
    std::vector<foon::Foon> foons;
    std::vector<const foon::Foon*> pointers;
    std::vector<std::string> names;
    foons.reserve(files.size());
    for (const auto& [name, text] : files) {
      foons.push_back(foon::read_text(text, name, foon::ObjectModel::level3, {}, foon::Indexing::skip).foon);
      names.push_back(name);
    }
    for (const auto& f : foons) pointers.push_back(&f);
    benchmark::DoNotOptimize(foon::merge::merge_foons(pointers, names, {}));
  }
  state.counters["units"] = 2487;
}
BENCHMARK(BM_MergeRevisedSubgraphs)->Unit(benchmark::kMillisecond);

/// The merge's label census by meaning (WordNet) over n distinct labels that are real
/// nouns (from WordNet's own index, read once), each run on words not looked up before, so
/// that WordNet's answers are not yet kept: what a merge pays for each new label.
void BM_LabelCensusByMeaning(benchmark::State& state) {
  std::ifstream index("/usr/share/wordnet/index.noun");
  if (!index || !foon::WordNet::instance().available()) {
    state.SkipWithError("WordNet's database is missing");
    return;
  }
  static std::size_t skip = 0;  // each run starts where the last one stopped
  const auto n = static_cast<std::size_t>(state.range(0));
  std::string text, line;
  std::size_t taken = 0, seen = 0;
  while (taken < n && std::getline(index, line)) {
    if (line.empty() || line[0] == ' ' || seen++ < skip) continue;
    std::string word = line.substr(0, line.find(' '));
    std::replace(word.begin(), word.end(), '_', ' ');
    if (!foon::wordnet_can_look_up(word)) continue;
    text += "O\t" + word + "\t0\nM\tmix\t<Assumed>\nO\t" + word + "\t0\nS\tmixed\n//\n";
    ++taken;
  }
  skip = seen;
  const foon::Foon foon = foon::read_text(text, "nouns.txt").foon;
  for (auto _ : state) benchmark::DoNotOptimize(foon::merge::merge_foons({&foon}, {"nouns.txt"}, {}));
  state.counters["labels"] = static_cast<double>(taken);
}
BENCHMARK(BM_LabelCensusByMeaning)->Arg(1'000)->Arg(10'000)->Unit(benchmark::kMillisecond)->Iterations(1);

/// Merges synthetic subgraphs already read; with_census: also look for likely-duplicate
/// labels (foon-merge does, by default).
void merge_synthetic(benchmark::State& state, bool with_census) {
  const auto videos = foon::bench::synthetic_videos(static_cast<std::size_t>(state.range(0)));
  std::vector<foon::Foon> foons;
  std::vector<std::string> names;
  for (const auto& video : videos) {
    foons.push_back(foon::read_text(video.text, video.name).foon);
    names.push_back(video.name);
  }
  std::vector<const foon::Foon*> pointers;
  for (const auto& f : foons) pointers.push_back(&f);
  foon::merge::MergeOptions options;
  options.find_likely_duplicates = with_census;
  options.count_labels = with_census;
  std::size_t written = 0;
  for (auto _ : state) {
    const auto merged = foon::merge::merge_foons(pointers, names, options);
    written = merged.foon.unit_count();
  }
  state.SetComplexityN(state.range(0));
  state.counters["distinct"] = static_cast<double>(written);
}
void BM_MergeSynthetic(benchmark::State& state) {
  merge_synthetic(state, true);
}
void BM_MergeSyntheticWithoutLabelCensus(benchmark::State& state) {
  merge_synthetic(state, false);
}
BENCHMARK(BM_MergeSynthetic)
    ->RangeMultiplier(10)
    ->Range(10'000, 1'000'000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Complexity(benchmark::oN);
BENCHMARK(BM_MergeSyntheticWithoutLabelCensus)
    ->RangeMultiplier(10)
    ->Range(10'000, 1'000'000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Complexity(benchmark::oN);

void BM_ReadSynthetic(benchmark::State& state) {
  const auto videos = foon::bench::synthetic_videos(static_cast<std::size_t>(state.range(0)));
  std::size_t bytes = 0;
  for (const auto& video : videos) bytes += video.text.size();
  for (auto _ : state) {
    for (const auto& video : videos) {
      benchmark::DoNotOptimize(
          foon::read_text(video.text, video.name, foon::ObjectModel::level3, {}, foon::Indexing::skip));
    }
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ReadSynthetic)
    ->RangeMultiplier(10)
    ->Range(10'000, 1'000'000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Complexity(benchmark::oN);

// All five methods for the five goals of the course, with loading the FOON, the kitchen
// and the rest: what one foon-retrieve run costs.
void BM_RetrieveAssignment(benchmark::State& state) {
  const std::string folder = data_dir + "/foon-assignment/";
  if (!std::filesystem::is_directory(folder)) {
    state.SkipWithError("the FOON data folder is missing");
    return;
  }
  for (auto _ : state) {
    std::vector<foon::Diagnostic> diagnostics;
    const auto read = foon::read_file(folder + "FOON.txt", foon::ObjectModel::assignment);
    const auto kitchen = foon::read_object_list(folder + "kitchen.json", diagnostics);
    const auto goals = foon::read_object_list(folder + "goal_nodes.json", diagnostics);
    const foon::search::Problem problem(read.foon, kitchen, foon::read_utensils(folder + "utensils.txt", diagnostics),
                                        foon::read_motion_rates(folder + "motion.txt", diagnostics));
    for (const auto& goal : goals) {
      const auto object = read.foon.find_object(goal);
      for (const auto& method : foon::search::methods()) {
        const auto result = foon::search::find_task_tree(problem, *object, method.method);
        benchmark::DoNotOptimize(foon::search::check_tree(problem, *object, result.units));
      }
    }
  }
}
BENCHMARK(BM_RetrieveAssignment)->Unit(benchmark::kMillisecond);

// The course's kitchen.json (175 KB): as it is read (the fast path of plain JSON,
// foon/formats/detail/plain_object_list.h), and through the full reader (nlohmann's DOM
// and every value's line), which one escape in its first key sends it to.
void read_course_kitchen(benchmark::State& state, bool in_full) {
  std::string text = read_bytes(data_dir + "/foon-assignment/kitchen.json");
  if (text.empty()) {
    state.SkipWithError("the FOON data folder is missing");
    return;
  }
  if (in_full) text.replace(text.find("\"label\""), 7, "\"l\\u0061bel\"");
  for (auto _ : state) {
    std::vector<foon::Diagnostic> diagnostics;
    benchmark::DoNotOptimize(foon::read_object_list_text(text, "kitchen.json", false, diagnostics));
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
void BM_ReadCourseKitchen(benchmark::State& state) {
  read_course_kitchen(state, false);
}
void BM_ReadCourseKitchenInFull(benchmark::State& state) {
  read_course_kitchen(state, true);
}
BENCHMARK(BM_ReadCourseKitchen)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadCourseKitchenInFull)->Unit(benchmark::kMillisecond);

// optimal and ids on a synthetic FOON: the kitchen holds every object that no unit makes;
// the goal is the last unit's output. The FOON is read and indexed outside the timing.
void retrieve_synthetic(benchmark::State& state, foon::search::Method method) {
  foon::Foon foon(foon::ObjectModel::assignment);
  for (const auto& video : foon::bench::synthetic_videos(static_cast<std::size_t>(state.range(0)))) {
    for (auto& unit : foon::read_text(video.text, video.name, foon::ObjectModel::assignment).foon.all_units()) {
      foon.add_unit(std::move(unit));
    }
  }
  foon.build_index();
  std::vector<foon::AssignmentObject> kitchen;
  for (std::size_t i = 0; i < foon.object_count(); ++i) {
    if (foon.producers(i).empty()) kitchen.push_back(foon::to_assignment_object(foon.object(i)));
  }
  const foon::search::Problem problem(foon, kitchen, {}, {});
  const std::size_t goal = foon.unit_outputs(foon.unit_count() - 1).front();
  foon::search::Options options;
  options.max_depth = 20;
  options.time_limit = 5;
  std::size_t size = 0;
  for (auto _ : state) size = foon::search::find_task_tree(problem, goal, method, options).units.size();
  state.counters["tree"] = static_cast<double>(size);
}
void BM_RetrieveSyntheticOptimal(benchmark::State& state) {
  retrieve_synthetic(state, foon::search::Method::optimal);
}
void BM_RetrieveSyntheticIds(benchmark::State& state) {
  retrieve_synthetic(state, foon::search::Method::ids);
}
BENCHMARK(BM_RetrieveSyntheticOptimal)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_RetrieveSyntheticIds)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);

// Writing a merged 10^6-unit FOON as text (152 MB), by 1 and 2 threads (WriteOptions::
// threads: blocks of units written apart, put out in order); the bytes are counted, not kept.
void BM_WriteSyntheticText(benchmark::State& state) {
  foon::Foon foon;
  for (const auto& video : foon::bench::synthetic_videos(1'000'000)) {
    for (auto& unit : foon::read_text(video.text, video.name).foon.all_units()) foon.add_unit(std::move(unit));
  }
  foon::WriteOptions options;
  options.threads = static_cast<std::size_t>(state.range(0));
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = 0;
    foon::write_foon(foon, foon::Format::idless, options, [&](std::string_view piece) { bytes += piece.size(); });
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_WriteSyntheticText)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

// Validating a 1,000-unit annotation and writing its subgraph, as foon-annotate does.
void BM_AnnotateThousandUnits(benchmark::State& state) {
  foon::Foon subgraph;
  for (const auto& video : foon::bench::synthetic_videos(1000)) {
    for (auto& unit : foon::read_text(video.text, video.name).foon.all_units()) subgraph.add_unit(std::move(unit));
  }
  std::vector<foon::Diagnostic> diagnostics;
  const std::string yaml = foon::annotate::to_annotation_yaml(subgraph, "synthetic", "synthetic.txt", diagnostics);
  for (auto _ : state) {
    const auto result = foon::annotate::read_annotation(yaml, "synthetic.yaml");
    benchmark::DoNotOptimize(foon::write_foon(foon::annotate::to_subgraph(*result.annotation), foon::Format::idless));
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * yaml.size()));
}
BENCHMARK(BM_AnnotateThousandUnits)->Unit(benchmark::kMillisecond);

// The review page of a 100-unit annotation, its drawing laid out by Graphviz's dot
// (foon-annotate --format html): what a reviewer waits for before the browser opens it.
void BM_ReviewPageHundredUnits(benchmark::State& state) {
  foon::Foon subgraph;
  for (const auto& video : foon::bench::synthetic_videos(100)) {
    for (auto& unit : foon::read_text(video.text, video.name).foon.all_units()) subgraph.add_unit(std::move(unit));
  }
  std::vector<foon::Diagnostic> diagnostics;
  const std::string yaml = foon::annotate::to_annotation_yaml(subgraph, "synthetic", "synthetic.txt", diagnostics);
  auto result = foon::annotate::read_annotation(yaml, "synthetic.yaml");
  const foon::annotate::ReviewedFile reviewed{"synthetic.yaml", yaml, std::move(result.annotation),
                                              std::move(result.diagnostics)};
  std::size_t bytes = 0;
  for (auto _ : state) {
    try {
      bytes = foon::annotate::review_page(reviewed, foon::draw_svg).size();
    } catch (const foon::WriteError& error) {
      state.SkipWithError(error.what());
      return;
    }
  }
  state.counters["page_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_ReviewPageHundredUnits)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
