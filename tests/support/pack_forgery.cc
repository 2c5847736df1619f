#include "tests/support/pack_forgery.h"

#include <cstring>
#include <stdexcept>

#include "foon/formats/formats.h"
#include "foon/formats/pack/pack.h"
#include "foon/query/report.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"
#include "foon/util/diagnostics.h"

namespace foon::forgery {

namespace {

constexpr const char* tea =
    "# Source:\thttps://example.org/tea\n//\n"
    "O\twater\t0\nS\tcold\nS\tin\t[kettle]\nO\tstove\t0\nS\ton\nM\tboil\t<0:01,0:05>\nO\twater\t0\nS\thot\nS\tin\t["
    "kettle]\n//\n"
    "O\twater\t0\nS\thot\nS\tin\t[kettle]\nO\tcup\t0\nS\tcontains\t{tea bag}\nM\tpour\t<0:06,0:09>\n"
    "O\ttea\t0\nS\tbrewed\nS\tin\t[cup]\n//\n"
    "O\ttea\t0\nS\tbrewed\nS\tin\t[cup]\nO\tspoon\t0\nM\tstir\t<0:10,0:12>\nO\ttea\t0\nS\tstirred\nS\tin\t[cup]\n"
    "O\tspoon\t0\n//\n";

constexpr std::size_t table_at = 64, entry_size = 24;

}  // namespace

std::string valid_pack() {
  ReadResult read = read_text(tea, "tea.txt", ObjectModel::assignment);
  // A label census, as a merge keeps it (sections 40-42), so that forgeries reach its
  // checks too: "water" and "hot" each used twice, first at line 3 of the file's label.
  const auto label = [&](std::string_view text) { return *read.foon.labels().find(text); };
  const LabelId water = label("water"), hot = label("hot"), file = label("kettle");
  LabelCensusCounts census;
  census.counts.push_back({VocabularyKind::object, water, 2, 3, file, 1});
  census.counts.push_back({VocabularyKind::state, hot, 2, 9, file, 0});
  census.node_files.push_back(file);
  census.states_of.push_back(std::uint64_t{hot} << 32 | water);
  read.foon.label_census = census;
  std::string bytes;
  write_pack(read.foon, [&](std::string_view piece) { bytes += piece; });
  return bytes;
}

std::uint32_t read32(const std::string& bytes, std::size_t at) {
  std::uint32_t value;
  std::memcpy(&value, bytes.data() + at, sizeof value);
  return value;
}
std::uint64_t read64(const std::string& bytes, std::size_t at) {
  std::uint64_t value;
  std::memcpy(&value, bytes.data() + at, sizeof value);
  return value;
}
void write32(std::string& bytes, std::size_t at, std::uint32_t value) {
  std::memcpy(bytes.data() + at, &value, sizeof value);
}
void write64(std::string& bytes, std::size_t at, std::uint64_t value) {
  std::memcpy(bytes.data() + at, &value, sizeof value);
}

std::map<std::uint32_t, SectionSpan> sections(const std::string& pack) {
  if (pack.size() < table_at) throw std::invalid_argument("not a pack: shorter than its header");
  std::map<std::uint32_t, SectionSpan> found;
  const std::uint32_t count = read32(pack, 12);
  for (std::uint32_t i = 0; i < count && table_at + (i + 1) * entry_size <= pack.size(); ++i) {
    const std::size_t at = table_at + i * entry_size;
    found[read32(pack, at)] = {read64(pack, at + 8), read32(pack, at + 4), read64(pack, at + 16)};
  }
  return found;
}

void use_every_way(const Foon& foon) {
  std::vector<AssignmentObject> kitchen;
  for (std::size_t object = 0; object < foon.object_count(); ++object) {
    if (foon.producers(object).empty()) kitchen.push_back(to_assignment_object(foon.object(object)));
  }
  kitchen.push_back({"zzz", {"missing"}, {}, std::nullopt});
  const search::Problem problem(foon, kitchen, {"cup", "kettle"}, {{"boil", 0.5}});
  (void)foon.find_object(AssignmentObject{"zzz", {}, {}, std::nullopt});
  search::Options options;
  options.max_depth = 8;
  for (std::size_t goal = 0; goal < foon.object_count(); ++goal) {
    (void)foon.consumers(goal);
    (void)foon.find_object(foon.object(goal));
    for (const auto& method : search::methods()) {
      for (const std::size_t assists : {0, 1}) {
        options.assists = assists;
        const search::SearchResult result = search::find_task_tree(problem, goal, method.method, options);
        const search::TreeCheck check = search::check_tree(problem, goal, result.units);
        try {
          (void)retrieve::write_task_tree(problem, check.executable ? check.execution_order : result.units);
        } catch (const WriteError&) {  // a label the text form refuses: the tool says so (exit 4)
        }
      }
    }
  }
}

}  // namespace foon::forgery
