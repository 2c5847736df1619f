#include "merger/merge.h"

#include <optional>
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

/// Vectors filled by push_back keep up to twice the room they need; a merge keeps a
/// million units, and the room was a third of its memory.
void compact(FunctionalUnit& unit) {
  for (auto* side : {&unit.inputs, &unit.outputs}) {
    side->shrink_to_fit();
    for (auto& object : *side) object.states.shrink_to_fit();
  }
}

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
      if (const auto kept = find_kept(unit)) {
        ++stats_.duplicates_removed;
        auto& sources = units_[*kept].sources;
        sources.insert(sources.end(), unit.sources.begin(), unit.sources.end());
      } else {
        index_.emplace(key_hash_, units_.size());
        compact(unit);
        units_.push_back(std::move(unit));
      }
    }
  }

  MergeResult finish(std::vector<Diagnostic> input_diagnostics) {
    MergeResult result{Foon(options_.model), std::move(input_diagnostics), {}, {}};
    result.foon.header_comments = header_.release();
    result.foon.trailing_comments = trailing_.release();
    result.foon.add_units(std::move(units_));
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
  /// The kept unit with the same key as this one, if any. The index holds only the keys'
  /// hashes (a million keys would cost hundreds of megabytes): a unit whose hash matches
  /// has its key made again and compared, so a collision never merges two units.
  std::optional<std::size_t> find_kept(const FunctionalUnit& unit) {
    key_buffer_.clear();
    append_unit_key(unit, options_.model, key_buffer_);
    key_hash_ = std::hash<std::string>{}(key_buffer_);
    const auto [first, last] = index_.equal_range(key_hash_);
    for (auto it = first; it != last; ++it) {
      other_key_buffer_.clear();
      append_unit_key(units_[it->second], options_.model, other_key_buffer_);
      if (other_key_buffer_ == key_buffer_) return it->second;
    }
    return std::nullopt;
  }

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
  std::unordered_multimap<std::size_t, std::size_t> index_;  // key hash -> kept unit
  std::string key_buffer_, other_key_buffer_;
  std::size_t key_hash_ = 0;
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
