#include "merger/likely_duplicates.h"

#include <algorithm>
#include <cctype>

#include "foon/text_util.h"

namespace foon::merge {

namespace {

std::size_t allowed_edits(std::size_t length) {
  return length >= 10 ? 2 : 1;
}

/// Labels shorter than this are too short to tell a typo from another word ("pan", "pot").
constexpr std::size_t shortest_compared = 4;

using VariantIndex = std::vector<std::pair<std::size_t, std::size_t>>;  // (hash of a variant, label)

/// Indexes the label under the hash of itself and of every string left by deleting up to
/// `edits` of its letters. Two labels within `edits` edits share one of these. Hashes that
/// collide only add candidates, which are all checked.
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

bool has_digit(const std::string& word) {
  return std::any_of(word.begin(), word.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// "tomatoes" → "tomato", "berries" → "berry", "tongs" → "tong"; "" when not plural-looking.
std::string singular(const std::string& word) {
  auto ends = [&](std::string_view tail) { return word.size() > tail.size() + 2 && word.ends_with(tail); };
  if (ends("ies")) return word.substr(0, word.size() - 3) + "y";
  if (ends("oes") || ends("ches") || ends("shes") || ends("sses") || ends("xes"))
    return word.substr(0, word.size() - 2);
  if (ends("s") && !ends("ss")) return word.substr(0, word.size() - 1);
  return "";
}

/// The letters alone: "table spoon", "table-spoon" and "tablespoon" are one word.
std::string letters_only(const std::string& word) {
  std::string letters;
  for (char c : word) {
    if (c != ' ' && c != '-' && c != '_') letters += c;
  }
  return letters;
}

/// A misspelling is rare beside the right spelling; two real words that differ by a
/// letter ("fried", "dried") are both common.
constexpr std::size_t typo_rarity = 4;

bool likely_same(const std::string& a, std::size_t a_uses, const std::string& b, std::size_t b_uses) {
  if (singular(a) == b || singular(b) == a) return true;
  if (letters_only(a) == letters_only(b)) return true;
  const std::size_t shorter = std::min(a.size(), b.size());
  if (shorter < shortest_compared) return false;
  if (std::min(a_uses, b_uses) * typo_rarity > std::max(a_uses, b_uses)) return false;
  // Labels with digits ("step 1", "step 2") are numbered things, not misspellings.
  if (has_digit(a) || has_digit(b)) return false;
  const std::size_t edits = allowed_edits(shorter);
  return edit_distance(a, b, edits) <= edits;
}

}  // namespace

std::vector<LabelCensus::Pair> LabelCensus::likely_duplicates() const {
  std::vector<Pair> pairs;
  for (int k = 0; k < 3; ++k) {
    std::unordered_map<std::string, Use> uses;
    for (LabelId id = 0; id < by_id_[k].size(); ++id) {
      const IdUse& use = by_id_[k][id];
      if (use.count > 0) uses.emplace(labels_[id], Use{use.count, std::string(labels_[use.file]), use.line});
    }
    std::vector<const std::string*> labels;
    for (const auto& [label, use] : uses) labels.push_back(&label);
    std::sort(labels.begin(), labels.end(), [](const std::string* a, const std::string* b) { return *a < *b; });
    // Index each label by its deletion variants, its singular form and its letters alone.
    VariantIndex index;
    const std::hash<std::string_view> hash;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const std::string& label = *labels[i];
      if (label.size() >= shortest_compared && !has_digit(label)) {
        index_deletions(label, allowed_edits(label.size()), i, index);
      }
      // Plural and blank-free forms meet under keys that no deletion variant can take.
      const std::string one = singular(label);
      if (!one.empty()) index.emplace_back(hash("\x1f" + one), i);
      index.emplace_back(hash("\x1f" + label), i);
      index.emplace_back(hash("\x1e" + letters_only(label)), i);
    }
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
      if (!likely_same(a, use_a.count, b, use_b.count)) continue;
      const bool a_rarer = use_a.count < use_b.count || (use_a.count == use_b.count && a < b);
      const auto& [rarer, commoner] = a_rarer ? std::tie(a, b) : std::tie(b, a);
      const Use& r = uses.at(rarer);
      const Use& c = uses.at(commoner);
      pairs.push_back({static_cast<LabelKind>(k), rarer, commoner, r.count, c.count, r.file, c.file, r.line, c.line});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return std::tie(x.kind, x.rarer, x.commoner) < std::tie(y.kind, y.rarer, y.commoner);
  });
  return pairs;
}

Diagnostic LabelCensus::warning(const Pair& pair) {
  auto uses = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " use" : " uses"); };
  std::string message = vocabulary_kind_name(pair.kind) + " labels '" + pair.rarer + "' (" + uses(pair.rarer_uses) +
                        ") and '" + pair.commoner + "' (" + uses(pair.commoner_uses) + ", first at " +
                        pair.commoner_file + ":" + std::to_string(pair.commoner_line) +
                        ") are probably the same; if so, map one to the other in a reconciliation file (--labels)";
  return {pair.rarer_file, pair.rarer_line, 0, Severity::warning, std::move(message)};
}

}  // namespace foon::merge
