#include "foon/merge/likely_duplicates.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <optional>

#include "foon/meaning/label_meaning.h"
#include "foon/merge/label_judgement.h"
#include "foon/util/text_util.h"
#include "foon/util/unicode.h"

namespace foon::merge {

namespace {

using VariantIndex = std::vector<std::pair<std::size_t, std::size_t>>;  // (hash of a variant, label)

/// Indexes the label under the hash of itself and of every string left by deleting up to
/// `edits` of its letters. Two labels within `edits` edits share one of these. Hashes that
/// collide only add candidates, which are all checked.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): named at every call
void index_deletions(const std::string& word, std::size_t edits, std::size_t label, VariantIndex& index) {
  const std::hash<std::string_view> hash;
  index.emplace_back(hash(word), label);
  std::string once, twice;
  for (std::size_t i = 0; i < word.size(); ++i) {
    if (i > 0 && word[i] == word[i - 1]) continue;  // deleting either of two equal letters gives one string
    once.assign(word).erase(i, 1);
    index.emplace_back(hash(once), label);
    if (edits < 2) continue;
    for (std::size_t j = 0; j < once.size(); ++j) {
      if (j > 0 && once[j] == once[j - 1]) continue;
      twice.assign(once).erase(j, 1);
      index.emplace_back(hash(twice), label);
    }
  }
}

/// Every key under which a label meets the labels it may be the same as: its deletion
/// variants, its singular, its letters alone and, by meaning, its base forms and its
/// kitchen sense. Keys of the last four start with a byte no label holds.
void index_label(const std::string& label, std::size_t at, LabelKind kind, bool by_meaning, VariantIndex& index) {
  const std::hash<std::string_view> hash;
  const std::string one = singular(label);
  if (!one.empty()) index.emplace_back(hash("\x1f" + one), at);
  index.emplace_back(hash("\x1f" + label), at);
  // A label typed in another Unicode form meets its NFC twin, which is indexed as itself.
  if (const std::string composed = nfc(label); composed != label) index.emplace_back(hash("\x1f" + composed), at);
  index.emplace_back(hash("\x1e" + letters_only(label)), at);
  // Labels with digits ("step 1", "spice 12") are numbered things, never misspelt words;
  // longer labels are sentences, whose deletion variants would be many.
  const bool numbered = std::any_of(label.begin(), label.end(), [](unsigned char c) { return std::isdigit(c); });
  if (numbered || label.size() > WordNet::longest_word) return;
  if (label.size() >= shortest_compared) {
    index_deletions(label, by_meaning ? most_edits : allowed_edits(label.size()), at, index);
  }
  if (!by_meaning || !wordnet_can_look_up(label)) return;
  for (const auto& form : base_forms(label, kind)) index.emplace_back(hash("\x1f" + form), at);
  if (kind != LabelKind::object) return;
  for (const auto& sense : kitchen_senses(label))
    index.emplace_back(hash("\x1d" + std::to_string(sense.id.offset)), at);
}

/// Whether two labels name nodes in one file: an annotator who wrote both, "jigger" and
/// "shot glass", told two things apart, whatever WordNet says.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): the question is symmetric
bool named_in_one_file(const std::vector<LabelId>& a, const std::vector<LabelId>& b) {
  std::vector<LabelId> x = a, y = b;
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  std::vector<LabelId> both;
  std::set_intersection(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(both));
  return !both.empty();
}

/// A misspelling is of one word: of the words it is near, the nearest ("scrapper" is
/// "scraper", not "wrapper"), then the most used. Pairs come sorted by kind and variant.
std::vector<LabelCensus::Pair> nearest_spellings(std::vector<LabelCensus::Pair> pairs) {
  std::vector<LabelCensus::Pair> kept;
  for (std::size_t first = 0; first < pairs.size();) {
    std::size_t last = first;
    while (last < pairs.size() && pairs[last].kind == pairs[first].kind && pairs[last].variant == pairs[first].variant)
      ++last;
    std::optional<std::size_t> best;
    auto distance = [&](std::size_t i) { return edit_distance(pairs[i].variant, pairs[i].canonical, most_edits * 2); };
    for (std::size_t i = first; i < last; ++i) {
      if (pairs[i].reason != SameBecause::misspelling) {
        kept.push_back(pairs[i]);
      } else if (!best || std::make_pair(distance(i), pairs[*best].canonical_uses) <
                              std::make_pair(distance(*best), pairs[i].canonical_uses)) {
        best = i;
      }
    }
    if (best) kept.push_back(pairs[*best]);
    first = last;
  }
  return kept;
}

}  // namespace

LabelCensusCounts LabelCensus::counts() const {
  LabelCensusCounts counted;
  for (std::uint32_t k = 0; k < 3; ++k) {
    for (LabelId id = 0; id < by_id_[k].size(); ++id) {
      const IdUse& use = by_id_[k][id];
      if (use.count == 0) continue;
      counted.counts.push_back({static_cast<LabelKind>(k), id, use.count, use.line, use.file,
                                static_cast<std::uint32_t>(use.node_files.size())});
      counted.node_files.insert(counted.node_files.end(), use.node_files.begin(), use.node_files.end());
    }
  }
  counted.states_of = state_objects_;
  sort_distinct(counted.states_of);
  return counted;
}

std::unordered_map<LabelId, std::vector<std::string>> LabelCensus::objects_of_states() const {
  std::unordered_map<LabelId, std::vector<std::string>> objects;
  for (const std::uint64_t pair : state_objects_) {
    objects[static_cast<LabelId>(pair >> 32)].emplace_back(labels_[static_cast<LabelId>(pair & 0xffffffffU)]);
  }
  for (auto& [state, names] : objects) {
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());  // a pair may be listed twice
  }
  return objects;
}

std::vector<LabelCensus::Pair> LabelCensus::likely_duplicates(bool by_meaning) const {
  std::vector<Pair> pairs;
  const auto said_of = objects_of_states();
  for (int k = 0; k < 3; ++k) {
    const auto kind = static_cast<LabelKind>(k);
    std::unordered_map<std::string, Use> uses;
    for (LabelId id = 0; id < by_id_[k].size(); ++id) {
      const IdUse& use = by_id_[k][id];
      if (use.count == 0) continue;
      const auto objects = kind == LabelKind::state ? said_of.find(id) : said_of.end();
      uses.emplace(labels_[id], Use{use.count, std::string(labels_[use.file]), use.line, &use.node_files,
                                    objects == said_of.end() ? nullptr : &objects->second});
    }
    std::vector<const std::string*> labels;
    labels.reserve(uses.size());
    for (const auto& [label, use] : uses) labels.push_back(&label);
    std::sort(labels.begin(), labels.end(), [](const std::string* a, const std::string* b) { return *a < *b; });
    VariantIndex index;
    for (std::size_t i = 0; i < labels.size(); ++i) index_label(*labels[i], i, kind, by_meaning, index);
    std::sort(index.begin(), index.end());
    index.erase(std::unique(index.begin(), index.end()), index.end());
    std::vector<std::pair<std::size_t, std::size_t>> candidates;
    for (std::size_t first = 0; first < index.size();) {
      std::size_t last = first;
      while (last < index.size() && index[last].first == index[first].first) ++last;
      for (std::size_t a = first; a < last; ++a) {
        for (std::size_t b = a + 1; b < last; ++b) candidates.emplace_back(index[a].second, index[b].second);
      }
      first = last;
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    for (const auto& [i, j] : candidates) {
      const std::string& a = *labels[i];
      const std::string& b = *labels[j];
      const Use& use_a = uses.at(a);
      const Use& use_b = uses.at(b);
      const auto judgement =
          judge_labels({a, use_a.count, use_a.said_of}, {b, use_b.count, use_b.said_of}, kind, by_meaning);
      if (!judgement) continue;
      if (judgement->reason == SameBecause::synonym && named_in_one_file(*use_a.node_files, *use_b.node_files))
        continue;
      const bool a_variant =
          judgement->first_is_variant.value_or(use_a.count < use_b.count || (use_a.count == use_b.count && a < b));
      const auto& [variant, canonical] = a_variant ? std::tie(a, b) : std::tie(b, a);
      const Use& v = uses.at(variant);
      const Use& c = uses.at(canonical);
      pairs.push_back({kind, variant, canonical, v.count, c.count, v.file, c.file, v.line, c.line, judgement->reason,
                       judgement->evidence});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return std::tie(x.kind, x.variant, x.canonical) < std::tie(y.kind, y.variant, y.canonical);
  });
  return nearest_spellings(std::move(pairs));
}

Diagnostic LabelCensus::warning(const Pair& pair) {
  auto uses = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " use" : " uses"); };
  std::string message = vocabulary_kind_name(pair.kind) + " labels '" + pair.variant + "' (" + uses(pair.variant_uses) +
                        ") and '" + pair.canonical + "' (" + uses(pair.canonical_uses) + ", first at " +
                        pair.canonical_file + ":" + std::to_string(pair.canonical_line) + ") are probably the same (" +
                        same_because_name(pair.reason) + ": " + pair.evidence +
                        "); if so, map one to the other in a reconciliation file (--labels, or --suggest-labels)";
  return {pair.variant_file, pair.variant_line, 0, Severity::warning, std::move(message)};
}

}  // namespace foon::merge
