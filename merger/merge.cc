#include "merger/merge.h"

#include <unordered_map>
#include <unordered_set>

#include "merger/id_check.h"
#include "merger/likely_duplicates.h"

namespace foon::merge {

namespace {

/// Lines in order of first appearance, each once (the "# Source:" lines of thousands of
/// videos: a set, so that adding one costs O(1), not a scan).
class DistinctLines {
 public:
  void add(const std::vector<std::string>& more) {
    for (const auto& line : more) {
      if (seen_.insert(line).second) lines_.push_back(line);
    }
  }
  std::vector<std::string> release() { return std::move(lines_); }

 private:
  std::vector<std::string> lines_;
  std::unordered_set<std::string> seen_;
};

class Merger {
 public:
  explicit Merger(const MergeOptions& options) : options_(options), ids_(options.index, options.index_folder) {}

  /// Takes the units of one input (changed in place: normalised, reconciled).
  void add(std::vector<FunctionalUnit> units, const Foon& read, const std::string& file) {
    ++stats_.files_read;
    header_.add(read.header_comments);
    trailing_.add(read.trailing_comments);
    for (auto& unit : units) {
      ++stats_.units_read;
      if (options_.normalise) normalise_unit(unit, file, changes_);
      check_ids(unit, file);
      apply_rules(unit, options_.rules, file, changes_);
      count_labels(unit, file);
      key_buffer_.clear();
      append_unit_key(unit, options_.model, key_buffer_);
      const auto [it, inserted] = index_.try_emplace(key_buffer_, units_.size());
      if (inserted) {
        units_.push_back(std::move(unit));
      } else {
        ++stats_.duplicates_removed;
        auto& sources = units_[it->second].sources;
        sources.insert(sources.end(), unit.sources.begin(), unit.sources.end());
      }
    }
  }

  MergeResult finish(std::vector<Diagnostic> input_diagnostics) {
    MergeResult result{Foon(options_.model), std::move(input_diagnostics), {}, {}};
    result.foon.header_comments = header_.release();
    result.foon.trailing_comments = trailing_.release();
    for (auto& unit : units_) result.foon.add_unit(std::move(unit));
    auto notes = changes_.notes();
    result.diagnostics.insert(result.diagnostics.end(), notes.begin(), notes.end());
    result.diagnostics.insert(result.diagnostics.end(), ids_.conflicts().begin(), ids_.conflicts().end());
    if (options_.find_likely_duplicates) {
      for (const auto& pair : census_.likely_duplicates()) result.diagnostics.push_back(LabelCensus::warning(pair));
    }
    for (int k = 0; k < 3; ++k) result.ids_seen[k] = ids_.seen(static_cast<LabelKind>(k));
    stats_.units_written = result.foon.units().size();
    stats_.labels_reconciled = changes_.occurrences();
    stats_.warnings = count_warnings(result.diagnostics);
    stats_.errors = count_errors(result.diagnostics);
    result.stats = stats_;
    return result;
  }

 private:
  void check_ids(FunctionalUnit& unit, const std::string& file) {
    for_each_label(unit, [&](LabelUse use) {
      if (use.id && *use.id) ids_.check(use.kind, **use.id, use.label, file, use.line);
    });
  }

  void count_labels(FunctionalUnit& unit, const std::string& file) {
    if (!options_.find_likely_duplicates) return;
    for_each_label(unit, [&](LabelUse use) { census_.count(use.kind, use.label, file, use.line); });
  }

  const MergeOptions& options_;
  IdChecker ids_;
  ChangeLog changes_;
  LabelCensus census_;
  MergeStats stats_;
  DistinctLines header_, trailing_;
  std::vector<FunctionalUnit> units_;
  std::unordered_map<std::string, std::size_t> index_;
  std::string key_buffer_;
};

}  // namespace

MergeResult merge_foons(const std::vector<const Foon*>& foons, const std::vector<std::string>& names,
                        const MergeOptions& options) {
  Merger merger(options);
  for (std::size_t i = 0; i < foons.size(); ++i) merger.add(foons[i]->units(), *foons[i], names[i]);
  return merger.finish({});
}

MergeResult merge_files(const std::vector<std::string>& files, const MergeOptions& options) {
  Merger merger(options);
  std::vector<Diagnostic> diagnostics;
  for (const auto& file : files) {
    // Objects are interned by the merge's own model; reading in it costs nothing extra.
    ReadResult read = read_file(file, options.model);
    diagnostics.insert(diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
    std::vector<FunctionalUnit> units = read.foon.release_units();
    merger.add(std::move(units), read.foon, file == "-" ? "<stdin>" : file);
  }
  return merger.finish(std::move(diagnostics));
}

Vocabulary vocabulary_of(const MergeResult& merged, const Vocabulary& index) {
  Vocabulary vocabulary = index;
  for (int k = 0; k < 3; ++k) {
    for (const auto& [id, label] : merged.ids_seen[k]) {
      vocabulary.add(static_cast<LabelKind>(k), {id, label, ""});  // refused when taken: the index wins
    }
  }
  for (const auto& read : merged.foon.units()) {
    FunctionalUnit unit = read;  // for_each_label visits mutable labels
    for_each_label(unit, [&](LabelUse use) { vocabulary.assign(use.kind, use.label); });
  }
  return vocabulary;
}

}  // namespace foon::merge
