// Benchmarks of foon-annotate --segments on the public EPIC-KITCHENS files (when
// ../shared/data is there): the whole run as the tool does it (the maps and the CSV read
// from disk, every draft written to a new folder), the reading and drafting alone in
// memory, and the same on the EPIC-KITCHENS-55 file repeated up to 8 times under new video
// ids, whose fitted complexity and peak heap a segment show how time and memory grow.
//
// The peak heap is counted here, by this program's own operator new and delete: it is a
// separate program from foon_bench so that the counting costs nothing there.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "foon/annotation/segments/draft_run.h"
#include "foon/annotation/segments/drafts.h"
#include "foon/util/atomic_file.h"

namespace {

// --- The heap in use and its peak, for the memory counters ---------------------------

std::atomic<std::size_t> heap_in_use{0};
std::atomic<std::size_t> heap_peak{0};

void count_allocation(std::size_t bytes) {
  const std::size_t now = heap_in_use.fetch_add(bytes, std::memory_order_relaxed) + bytes;
  std::size_t peak = heap_peak.load(std::memory_order_relaxed);
  while (now > peak && !heap_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
  }
}

/// Each block carries its size before it, so that delete knows what it frees.
constexpr std::size_t header = alignof(std::max_align_t);

void* allocate(std::size_t bytes) {
  void* block = std::malloc(bytes + header);
  if (!block) throw std::bad_alloc();
  *static_cast<std::size_t*>(block) = bytes;
  count_allocation(bytes);
  return static_cast<char*>(block) + header;
}

void release(void* pointer) noexcept {
  if (!pointer) return;
  void* block = static_cast<char*>(pointer) - header;
  heap_in_use.fetch_sub(*static_cast<std::size_t*>(block), std::memory_order_relaxed);
  std::free(block);
}

/// The peak from now on: the heap in use now is its start.
void reset_peak() {
  heap_peak.store(heap_in_use.load(std::memory_order_relaxed), std::memory_order_relaxed);
}

// --- The data -------------------------------------------------------------------------

const std::string data_dir = FOON_DATA_DIR;
const std::string maps_dir = FOON_SEGMENT_MAPS;

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string epic_path(const char* name) {
  return data_dir + "/epic-kitchens/" + name;
}

foon::annotate::SegmentMaps shipped_maps() {
  foon::annotate::SegmentMaps maps;
  std::vector<foon::Diagnostic> diagnostics;
  maps.verbs = foon::annotate::read_verbs_map(read_bytes(maps_dir + "/verbs.yaml"), "verbs.yaml", diagnostics);
  maps.nouns = foon::annotate::read_nouns_map(read_bytes(maps_dir + "/nouns.yaml"), "nouns.yaml", diagnostics);
  return maps;
}

/// The EPIC-KITCHENS-55 file's rows COPIES times, copy k's video ids given the suffix
/// "_k" (P01_01_2): COPIES times the videos, each as large as the file's own.
std::string repeated_epic55(std::size_t copies) {
  const std::string text = read_bytes(epic_path("EPIC_55_train_action_labels.csv"));
  if (text.empty()) return {};
  const std::size_t header_end = text.find('\n') + 1;
  std::string out = text.substr(0, header_end);
  for (std::size_t copy = 1; copy <= copies; ++copy) {
    std::size_t at = header_end;
    while (at < text.size()) {
      std::size_t end = text.find('\n', at);
      end = end == std::string::npos ? text.size() : end + 1;
      const std::string_view row(text.data() + at, end - at);
      // uid,participant_id,video_id,...: the video id is the third field, never quoted.
      const std::size_t first = row.find(',');
      const std::size_t second = row.find(',', first + 1);
      const std::size_t third = row.find(',', second + 1);
      out.append(row.substr(0, third));
      if (copy > 1) out += "_" + std::to_string(copy);
      out.append(row.substr(third));
      at = end;
    }
  }
  return out;
}

// --- The benchmarks -------------------------------------------------------------------

/// The whole run of `foon-annotate --segments FILE -d DIR` but for the process: the maps
/// and the CSV read from disk, the drafts made, every one written to a new folder.
void whole_run(benchmark::State& state, const char* name, std::size_t drafts_expected) {
  foon::annotate::DraftRequest request;
  request.files = {epic_path(name)};
  request.verbs = maps_dir + "/verbs.yaml";
  request.nouns = maps_dir + "/nouns.yaml";
  if (!std::filesystem::is_regular_file(request.files[0])) {
    state.SkipWithError("the EPIC-KITCHENS data folder is missing");
    return;
  }
  const auto folder = std::filesystem::temp_directory_path() / ("foon-segments-bench-" + std::to_string(::getpid()));
  std::size_t drafts = 0, units = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(folder);
    state.ResumeTiming();
    const auto result = foon::annotate::draft_from_segments(request);
    std::vector<std::pair<std::string, std::string>> files;
    files.reserve(result.made.drafts.size());
    for (const auto& draft : result.made.drafts)
      files.emplace_back(folder.string() + "/" + draft.video + ".yaml", draft.text);
    foon::make_folders(folder.string());
    if (const auto taken = foon::write_new_files(files)) {
      state.SkipWithError(("could not write " + *taken).c_str());
      break;
    }
    drafts = result.made.drafts.size();
    units = result.made.units;
  }
  std::filesystem::remove_all(folder);
  if (drafts != drafts_expected) state.SkipWithError("not one draft a video");
  state.counters["drafts"] = static_cast<double>(drafts);
  state.counters["units"] = static_cast<double>(units);
  state.counters["units/s"] =
      benchmark::Counter(static_cast<double>(units), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_SegmentsRunEpic100Validation(benchmark::State& state) {
  whole_run(state, "EPIC_100_validation.csv", 138);
}
BENCHMARK(BM_SegmentsRunEpic100Validation)->Unit(benchmark::kMillisecond);

void BM_SegmentsRunEpic55Train(benchmark::State& state) {
  whole_run(state, "EPIC_55_train_action_labels.csv", 272);
}
BENCHMARK(BM_SegmentsRunEpic55Train)->Unit(benchmark::kMillisecond);

/// Reading and drafting alone, from the CSV in memory (COPIES times EPIC-KITCHENS-55's
/// rows): the time, and the peak heap above what was in use before, a segment.
void BM_SegmentsDraftEpic55Copies(benchmark::State& state) {
  const auto copies = static_cast<std::size_t>(state.range(0));
  const std::string csv = repeated_epic55(copies);
  if (csv.empty()) {
    state.SkipWithError("the EPIC-KITCHENS data folder is missing");
    return;
  }
  const foon::annotate::SegmentMaps maps = shipped_maps();
  std::size_t segments = 0, drafts = 0, peak = 0;
  for (auto _ : state) {
    reset_peak();
    const std::size_t before = heap_in_use.load(std::memory_order_relaxed);
    const auto read = foon::annotate::read_segments(csv, "epic55.csv");
    const auto made = foon::annotate::make_drafts({{"epic55.csv", &read}}, maps);
    segments = read.segments.size();
    drafts = made.drafts.size();
    peak = heap_peak.load(std::memory_order_relaxed) - before;
    benchmark::DoNotOptimize(made.drafts.data());
  }
  if (drafts != 272 * copies) state.SkipWithError("not one draft a video");
  state.SetComplexityN(static_cast<int64_t>(segments));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * csv.size()));
  state.counters["segments"] = static_cast<double>(segments);
  state.counters["peak_MiB"] = static_cast<double>(peak) / (1024.0 * 1024.0);
  state.counters["peak_B/segment"] = static_cast<double>(peak) / static_cast<double>(segments);
}
BENCHMARK(BM_SegmentsDraftEpic55Copies)
    ->RangeMultiplier(2)
    ->Range(1, 8)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

}  // namespace

void* operator new(std::size_t bytes) {
  return allocate(bytes);
}
void* operator new[](std::size_t bytes) {
  return allocate(bytes);
}
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
  try {
    return allocate(bytes);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept {
  try {
    return allocate(bytes);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void operator delete(void* pointer) noexcept {
  release(pointer);
}
void operator delete[](void* pointer) noexcept {
  release(pointer);
}
void operator delete(void* pointer, std::size_t) noexcept {
  release(pointer);
}
void operator delete[](void* pointer, std::size_t) noexcept {
  release(pointer);
}

BENCHMARK_MAIN();
