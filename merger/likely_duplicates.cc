#include "merger/likely_duplicates.h"

#include <algorithm>
#include <set>
#include <unordered_map>

#include "foon/text_util.h"

namespace foon::merge {

namespace {

std::size_t allowed_edits(std::size_t length) { return length >= 10 ? 2 : 1; }

/// Labels shorter than this are too short to tell a typo from another word ("pan", "pot").
constexpr std::size_t shortest_compared = 4;

void add_deletions(const std::string& word, std::size_t edits, std::vector<std::string>& out) {
  out.push_back(word);
  if (edits == 0) return;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < word.size(); ++i) {
    std::string shorter = word.substr(0, i) + word.substr(i + 1);
    if (!seen.insert(shorter).second) continue;
    std::vector<std::string> deeper;
    add_deletions(shorter, edits - 1, deeper);
    out.insert(out.end(), deeper.begin(), deeper.end());
  }
}

/// "tomatoes" → "tomato", "berries" → "berry", "tongs" → "tong"; "" when not plural-looking.
std::string singular(const std::string& word) {
  auto ends = [&](std::string_view tail) { return word.size() > tail.size() + 2 && word.ends_with(tail); };
  if (ends("ies")) return word.substr(0, word.size() - 3) + "y";
  if (ends("oes") || ends("ches") || ends("shes") || ends("sses") || ends("xes")) return word.substr(0, word.size() - 2);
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
  // Labels that differ only in digits ("step 1", "step 2") are different things.
  const auto digits = [](const std::string& s) { return std::count_if(s.begin(), s.end(), ::isdigit); };
  if (digits(a) > 0 || digits(b) > 0) return false;
  const std::size_t edits = allowed_edits(shorter);
  return edit_distance(a, b, edits) <= edits;
}

}  // namespace

void LabelCensus::count(LabelKind kind, const std::string& label, const std::string& file, std::size_t line) {
  auto [it, inserted] = uses_[static_cast<int>(kind)].try_emplace(label);
  if (inserted) {
    it->second.file = file;
    it->second.line = line;
  }
  ++it->second.count;
}

std::vector<LabelCensus::Pair> LabelCensus::likely_duplicates() const {
  std::vector<Pair> pairs;
  for (int k = 0; k < 3; ++k) {
    const auto& uses = uses_[k];
    std::vector<const std::string*> labels;
    for (const auto& [label, use] : uses) labels.push_back(&label);
    // Index each label by its deletion variants and by its singular form.
    std::unordered_map<std::string, std::vector<std::size_t>> by_variant;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const std::string& label = *labels[i];
      std::vector<std::string> variants;
      if (label.size() >= shortest_compared) add_deletions(label, allowed_edits(label.size()), variants);
      std::sort(variants.begin(), variants.end());
      variants.erase(std::unique(variants.begin(), variants.end()), variants.end());
      for (const auto& variant : variants) by_variant[variant].push_back(i);
      // Plural and blank-free forms meet under keys no deletion variant can take.
      const std::string one = singular(label);
      if (!one.empty()) by_variant["\x1f" + one].push_back(i);
      by_variant["\x1f" + label].push_back(i);
      by_variant["\x1e" + letters_only(label)].push_back(i);
    }
    std::set<std::pair<std::size_t, std::size_t>> candidates;
    for (const auto& [variant, members] : by_variant) {
      for (std::size_t a = 0; a < members.size(); ++a) {
        for (std::size_t b = a + 1; b < members.size(); ++b) candidates.emplace(members[a], members[b]);
      }
    }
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
