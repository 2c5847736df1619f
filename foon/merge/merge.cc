#include "foon/merge/merge.h"

#include <algorithm>
#include <optional>
#include <unordered_set>

#include "foon/formats/draft_marker.h"
#include "foon/meaning/wordnet.h"
#include "foon/merge/id_check.h"
#include "foon/merge/label_uses.h"
#include "foon/merge/likely_duplicates.h"
#include "foon/merge/read_ahead.h"
#include "foon/util/text_util.h"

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

/// What the merge makes of one label of an input, for one kind: normalised, then the
/// reconciliation file's rule. Worked out once per label of each input file.
struct LabelFate {
  bool known = false;
  bool normalised = false;    ///< normalising changed it
  bool starred = false;       ///< a motion label that kept a '*': the composite flag
  bool renamed = false;       ///< a rule changed it (its id is dropped)
  std::string normal;         ///< after normalising
  std::string canonical;      ///< after the rule
  LabelId merged = no_label;  ///< the final label, in the merged FOON
};

class Merger {
 public:
  explicit Merger(const MergeOptions& options)
      : options_(options),
        ids_(options.index, options.index_folder),
        result_(options.model),
        census_(result_.labels()) {}

  /// Adds the units of one input, normalised and reconciled, each unit once.
  void add(const Foon& read, const std::string& file) {
    ++stats_.files_read;
    if (!options_.drafts && is_draft_subgraph(read.header_comments)) {
      drafts_refused_.push_back({file, 0, 0, Severity::error,
                                 "the subgraph of a draft (its header says '# Draft:'): complete the annotation, or "
                                 "give --drafts to merge it as it is"});
      return;
    }
    // The run so far: what made this input, or the input itself.
    const MergeTally made = read.merge_tally.value_or(MergeTally{1, read.unit_count(), 0, 0});
    earlier_.subgraphs += made.subgraphs;
    earlier_.units_read += made.units_read;
    earlier_.duplicates_removed += made.duplicates_removed;
    earlier_.labels_reconciled += made.labels_reconciled;
    header_.add(read.header_comments);
    trailing_.add(read.trailing_comments);
    start_file(read, file);
    for (std::size_t unit = 0; unit < read.unit_count(); ++unit) add_unit(read, unit);
    if (counting_ && read.label_census) {
      // A merge's output: its census counted every use its merge read.
      census_.add(
          *read.label_census, [&](LabelKind kind, LabelId label) { return fate(kind, label).merged; },
          [&](LabelId file) { return raw(file); });
    }
    census_.count_states_of(states_of_);
  }

  MergeResult finish(std::vector<Diagnostic> input_diagnostics) {
    MergeResult result{Foon(options_.model), std::move(input_diagnostics), {}, {}, {}};
    result.diagnostics.insert(result.diagnostics.end(), drafts_refused_.begin(), drafts_refused_.end());
    auto notes = changes_.notes();
    result.diagnostics.insert(result.diagnostics.end(), notes.begin(), notes.end());
    result.diagnostics.insert(result.diagnostics.end(), ids_.conflicts().begin(), ids_.conflicts().end());
    if (options_.find_likely_duplicates) {
      const bool by_meaning = options_.by_meaning && WordNet::instance().available();
      result.likely_duplicates = census_.likely_duplicates(by_meaning);
      for (const auto& pair : result.likely_duplicates) result.diagnostics.push_back(LabelCensus::warning(pair));
    }
    for (const auto kind : {LabelKind::object, LabelKind::state, LabelKind::motion}) {
      result.ids_seen[kind] = ids_.seen(kind);
    }
    if (counting_) result_.label_census = census_.counts();
    result_.header_comments = header_.release();
    result_.trailing_comments = trailing_.release();
    result_.shrink();
    result_.build_index();
    stats_.units_written = result_.unit_count();
    stats_.labels_reconciled = changes_.occurrences();
    // This merge's removals and changes, added to those of the merges before it.
    result_.merge_tally =
        MergeTally{earlier_.subgraphs, earlier_.units_read, earlier_.duplicates_removed + stats_.duplicates_removed,
                   earlier_.labels_reconciled + stats_.labels_reconciled};
    stats_.subgraphs = result_.merge_tally->subgraphs;
    stats_.units_read = result_.merge_tally->units_read;
    stats_.duplicates_removed = result_.merge_tally->duplicates_removed;
    stats_.labels_reconciled = result_.merge_tally->labels_reconciled;
    stats_.warnings = count_warnings(result.diagnostics);
    stats_.errors = count_errors(result.diagnostics);
    result.stats = stats_;
    result.foon = std::move(result_);
    return result;
  }

 private:
  void start_file(const Foon& read, const std::string& file) {
    read_ = &read;
    file_ = file;
    file_label_ = result_.intern(file);
    for (auto& fates : fates_) fates.assign(read.labels().size(), LabelFate{});
    raw_.assign(read.labels().size(), no_label);
    nodes_.assign(read.node_count(), none);
  }

  const LabelFate& fate(LabelKind kind, LabelId label) {
    LabelFate& fate = fates_[static_cast<int>(kind)][label];
    if (fate.known) return fate;
    fate.known = true;
    const std::string_view text = read_->text(label);
    fate.normal = std::string(text);
    if (options_.normalise) {
      std::string fixed = normalised_label(text);
      bool starred = false;
      if (kind == LabelKind::motion && fixed.size() > 1 && fixed.back() == '*') {
        fixed = std::string(rtrim(std::string_view(fixed).substr(0, fixed.size() - 1)));
        starred = true;
      }
      if (fixed != text) {
        fate.normalised = true;
        fate.starred = starred;
        fate.normal = std::move(fixed);
      }
    }
    fate.canonical = fate.normal;
    if (!options_.rules.empty()) {
      const auto& map = options_.rules.map(kind);
      if (const auto it = map.find(fate.normal); it != map.end()) {
        fate.renamed = true;
        fate.canonical = it->second;
      }
    }
    fate.merged = result_.intern(fate.canonical);
    return fate;
  }

  LabelId raw(LabelId label) {
    if (label == no_label) return no_label;
    if (raw_[label] == no_label) raw_[label] = result_.intern(read_->text(label));
    return raw_[label];
  }

  /// A node of the input as the merged FOON's node: labels reconciled, renamed ones
  /// without their id.
  std::uint32_t merged_node(std::uint32_t index) {
    if (nodes_[index] != none) return nodes_[index];
    const NodeRecord& node = read_->node(index);
    draft_node_.clear();
    const LabelFate& label = fate(LabelKind::object, node.label);
    draft_node_.node = node;
    draft_node_.node.label = label.merged;
    if (label.renamed) draft_node_.node.id = no_id;
    draft_node_.node.marker = raw(node.marker);
    for (const StateRecord& state : read_->states(node)) {
      StateRecord copy = state;
      const LabelFate& state_fate = fate(LabelKind::state, state.label);
      copy.label = state_fate.merged;
      if (state_fate.renamed) copy.id = no_id;
      if (state.related != no_label) copy.related = fate(LabelKind::object, state.related).merged;
      if (state.ingredient_count != none) {
        copy.ingredients_begin = static_cast<std::uint32_t>(draft_node_.ingredients.size());
        for (const LabelId ingredient : read_->ingredients(state)) {
          draft_node_.ingredients.push_back(fate(LabelKind::object, ingredient).merged);
        }
      }
      draft_node_.states.push_back(copy);
    }
    nodes_[index] = result_.intern_node(draft_node_);
    return nodes_[index];
  }

  void add_unit(const Foon& read, std::size_t unit) {
    // Where a label is reported: where its unit was first written when that is another
    // file (the annotation a JSON subgraph was made from, the videos of a merged FOON), or
    // for an input that keeps no lines (a pack); else its own line in this input.
    const bool has_lines = read.motion_line(unit) != 0 || !read.node_lines(unit).empty();
    const auto& first_source = read.sources(unit);
    const bool at_source =
        !first_source.empty() && (!has_lines || read.text(first_source[0].file) != std::string_view(file_));
    const std::string place_file = at_source ? std::string(read.text(first_source[0].file)) : file_;
    const LabelId place_label = at_source ? raw(first_source[0].file) : file_label_;
    const auto line_of = [&](const LabelUse& use) {
      return at_source ? static_cast<std::size_t>(first_source[0].line) : use.line;
    };
    // The four passes of the merger over the unit's labels, in this order: normalising,
    // checking ids, the reconciliation file, the census.
    if (options_.normalise) {
      for_each_label(read, unit, [&](const LabelUse& use) {
        const LabelFate& f = fate(use.kind, use.label);
        if (f.normalised) {
          changes_.record(use.kind, std::string(read.text(use.label)), f.normal, "normalised", place_file,
                          line_of(use));
        }
      });
    }
    for_each_label(read, unit, [&](const LabelUse& use) {
      if (use.has_id) ids_.check(use.kind, use.id, fate(use.kind, use.label).normal, place_file, line_of(use));
    });
    if (!options_.rules.empty()) {
      const std::string reason = "reconciled (" + options_.rules.file + ")";
      for_each_label(read, unit, [&](const LabelUse& use) {
        const LabelFate& f = fate(use.kind, use.label);
        if (f.renamed) changes_.record(use.kind, f.normal, f.canonical, reason, place_file, line_of(use));
      });
    }
    if (counting_ && !read.label_census) {
      LabelId object = no_label;  // the object whose states come next
      for_each_label(read, unit, [&](const LabelUse& use) {
        const LabelId merged = fate(use.kind, use.label).merged;
        census_.count(use.kind, merged, place_label, line_of(use), use.names_node);
        if (use.names_node) object = merged;
        if (use.kind == LabelKind::state && object != no_label) {
          states_of_.push_back(LabelCensus::state_of(merged, object));
        }
      });
    }

    draft_.clear();
    for (const auto node : read.input_nodes(unit)) draft_.nodes.push_back(merged_node(node));
    draft_.input_count = static_cast<std::uint32_t>(draft_.nodes.size());
    for (const auto node : read.output_nodes(unit)) draft_.nodes.push_back(merged_node(node));
    const MotionRecord& motion = read.motion(unit);
    const LabelFate& motion_fate = fate(LabelKind::motion, motion.label);
    draft_.motion = motion;
    draft_.motion.label = motion_fate.merged;
    if (motion_fate.starred) draft_.motion.composite = 1;
    if (motion_fate.renamed) draft_.motion.id = no_id;
    for (std::size_t i = 0; i < motion.time_count; ++i) draft_.motion.times[i] = raw(motion.times[i]);
    draft_.motion.actor = raw(motion.actor);
    draft_.motion.success_rate = raw(motion.success_rate);
    const auto sources = read.sources(unit);
    for (std::size_t i = 0; i < sources.size(); ++i) {
      draft_.sources.push_back({raw(sources[i].file), raw(sources[i].video), sources[i].line});
      DemonstrationRecord seen = read.demonstration(unit, i);
      seen.video = raw(seen.video);
      for (std::size_t t = 0; t < seen.time_count; ++t) seen.times[t] = raw(seen.times[t]);
      draft_.demonstrations.push_back(seen);
    }

    result_.unit_key(draft_, key_);  // identity.h's rule, on the merged FOON's objects
    const std::uint64_t hash = stable_hash(key_.data(), key_.size() * sizeof(std::uint32_t));
    if (const auto kept = find_kept(hash)) {
      ++stats_.duplicates_removed;
      for (std::size_t i = 0; i < draft_.sources.size(); ++i) {
        result_.add_source(*kept, draft_.sources[i], draft_.demonstrations[i]);
      }
      return;
    }
    for (const LabelId comment : read.comments(unit)) draft_.comments.push_back(raw(comment));
    hashes_.push_back(hash);
    insert_kept(result_.add_unit(draft_));
  }

  void kept_key(std::size_t unit, std::vector<std::uint32_t>& key) {
    UnitDraft& draft = kept_draft_;
    draft.nodes.assign(result_.input_nodes(unit).begin(), result_.input_nodes(unit).end());
    draft.input_count = static_cast<std::uint32_t>(draft.nodes.size());
    const auto outputs = result_.output_nodes(unit);
    draft.nodes.insert(draft.nodes.end(), outputs.begin(), outputs.end());
    draft.motion = result_.motion(unit);
    result_.unit_key(draft, key);
  }

  /// The kept unit with the same key as key_, if any. The table holds units and their
  /// keys' hashes: a unit whose hash matches has its key made again and compared, so a
  /// collision never merges two units.
  std::optional<std::size_t> find_kept(std::uint64_t hash) {
    if (slots_.empty()) return std::nullopt;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t slot = hash & mask; slots_[slot] != 0; slot = (slot + 1) & mask) {
      const std::uint32_t unit = slots_[slot] - 1;
      if (hashes_[unit] != hash) continue;
      kept_key(unit, other_key_);
      if (other_key_ == key_) return unit;
    }
    return std::nullopt;
  }

  /// Puts a kept unit, whose key's hash is hashes_[unit], in the table.
  void insert_kept(std::size_t unit) {
    const std::uint64_t hash = hashes_[unit];
    if ((hashes_.size() + 1) * 2 > slots_.size()) {
      std::vector<std::uint32_t> slots(std::max<std::size_t>(1024, slots_.size() * 2), 0);
      const std::size_t mask = slots.size() - 1;
      for (std::size_t u = 0; u < hashes_.size(); ++u) {
        std::size_t slot = hashes_[u] & mask;
        while (slots[slot] != 0) slot = (slot + 1) & mask;
        slots[slot] = static_cast<std::uint32_t>(u + 1);
      }
      slots_ = std::move(slots);
      return;
    }
    const std::size_t mask = slots_.size() - 1;
    std::size_t slot = hash & mask;
    while (slots_[slot] != 0) slot = (slot + 1) & mask;
    slots_[slot] = static_cast<std::uint32_t>(unit + 1);
  }

  const MergeOptions& options_;
  const bool counting_ = options_.count_labels || options_.find_likely_duplicates;
  IdChecker ids_;
  ChangeLog changes_;
  Foon result_;
  LabelCensus census_;
  MergeStats stats_;
  std::vector<Diagnostic> drafts_refused_;  // inputs made from drafts, without --drafts
  MergeTally earlier_;                      // the run before this merge: its inputs, or the merges that made them
  DistinctLines header_, trailing_;

  // The input being added, and what its labels and nodes become.
  const Foon* read_ = nullptr;
  std::string file_;
  LabelId file_label_ = no_label;
  std::vector<LabelFate> fates_[3];
  std::vector<LabelId> raw_;
  std::vector<std::uint32_t> nodes_;

  // Reused from unit to unit.
  NodeDraft draft_node_;
  UnitDraft draft_, kept_draft_;
  std::vector<std::uint32_t> key_, other_key_;
  std::vector<std::uint64_t> states_of_;  // the census's state-object pairs of this input

  // The kept units by the hash of their key.
  std::vector<std::uint64_t> hashes_;
  std::vector<std::uint32_t> slots_;
};

}  // namespace

MergeResult merge_foons(const std::vector<const Foon*>& foons, const std::vector<std::string>& names,
                        const MergeOptions& options) {
  Merger merger(options);
  for (std::size_t i = 0; i < foons.size(); ++i) merger.add(*foons[i], names[i]);
  return merger.finish({});
}

MergeResult merge_files(const std::vector<std::string>& files, const MergeOptions& options) {
  Merger merger(options);
  std::vector<Diagnostic> diagnostics;
  // One thread merges; the others read the files ahead of it.
  ReadAhead reader(files, options.model, options.threads > 1 ? options.threads - 1 : 0);
  std::size_t done = 0, units = 0;
  for (const auto& file : files) {
    const ReadResult read = reader.next();
    diagnostics.insert(diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
    merger.add(read.foon, file == "-" ? "<stdin>" : file);
    units += read.foon.unit_count();
    if (options.progress) options.progress(++done, units);
  }
  return merger.finish(std::move(diagnostics));
}

Vocabulary vocabulary_of(const MergeResult& merged, const Vocabulary& index) {
  Vocabulary vocabulary = index;
  for (const auto& [kind, seen] : merged.ids_seen) {
    for (const auto& [id, label] : seen) vocabulary.add(kind, {id, label, ""});  // refused when taken: the index wins
  }
  const Foon& foon = merged.foon;
  std::vector<char> assigned[3];
  for (auto& done : assigned) done.assign(foon.labels().size(), 0);
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    for_each_label(foon, unit, [&](const LabelUse& use) {
      char& done = assigned[static_cast<int>(use.kind)][use.label];
      if (done) return;
      done = 1;
      vocabulary.assign(use.kind, std::string(foon.text(use.label)));
    });
  }
  return vocabulary;
}

}  // namespace foon::merge
