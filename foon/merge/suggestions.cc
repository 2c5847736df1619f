#include "foon/merge/suggestions.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>

#include "foon/formats/yaml_writer.h"

namespace foon::merge {

namespace {

struct LabelFacts {
  std::size_t uses = 0;
  std::string file;
  std::size_t line = 0;
};

/// Labels joined by judged pairs, with the pairs that join them.
struct Group {
  LabelKind kind = LabelKind::object;
  std::map<std::string, LabelFacts> labels;
  std::vector<const LabelCensus::Pair*> pairs;
  std::string canonical;
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t at) {
  while (parent[at] != at) at = parent[at] = parent[parent[at]];
  return at;
}

std::vector<Group> groups_of(const std::vector<LabelCensus::Pair>& pairs) {
  std::map<std::pair<LabelKind, std::string>, std::size_t> index;
  std::vector<std::size_t> parent;
  const auto node = [&](LabelKind kind, const std::string& label) {
    const auto [it, inserted] = index.try_emplace({kind, label}, parent.size());
    if (inserted) parent.push_back(parent.size());
    return it->second;
  };
  for (const auto& pair : pairs) {
    const std::size_t a = find_root(parent, node(pair.kind, pair.variant));
    const std::size_t b = find_root(parent, node(pair.kind, pair.canonical));
    parent[std::max(a, b)] = std::min(a, b);
  }
  std::map<std::size_t, Group> by_root;
  std::set<std::pair<LabelKind, std::string>> misspelt;
  for (const auto& pair : pairs) {
    Group& group = by_root[find_root(parent, index.at({pair.kind, pair.variant}))];
    group.kind = pair.kind;
    group.pairs.push_back(&pair);
    group.labels[pair.variant] = {pair.variant_uses, pair.variant_file, pair.variant_line};
    group.labels[pair.canonical] = {pair.canonical_uses, pair.canonical_file, pair.canonical_line};
    if (pair.reason == SameBecause::misspelling) misspelt.emplace(pair.kind, pair.variant);
  }
  std::vector<Group> groups;
  for (auto& [root, group] : by_root) {
    // The most used label that is not a misspelling (of two as used, the first in order).
    const std::pair<const std::string, LabelFacts>* best = nullptr;
    for (const auto& entry : group.labels) {
      const bool eligible = !misspelt.count({group.kind, entry.first});
      const bool best_eligible = best != nullptr && !misspelt.count({group.kind, best->first});
      if (best == nullptr ||
          std::make_tuple(eligible, entry.second.uses) > std::make_tuple(best_eligible, best->second.uses)) {
        best = &entry;
      }
    }
    group.canonical = best->first;
    groups.push_back(std::move(group));
  }
  std::sort(groups.begin(), groups.end(), [](const Group& x, const Group& y) {
    return std::tie(x.kind, x.canonical) < std::tie(y.kind, y.canonical);
  });
  return groups;
}

std::string uses_text(std::size_t uses) {
  return std::to_string(uses) + (uses == 1 ? " use" : " uses");
}

/// A YAML mapping entry; a key longer than YAML's 1024-character limit on simple keys is
/// written as an explicit one ("? key").
void write_mapping(std::ostream& out, const std::string& key, const std::string& value) {
  const std::string quoted_key = yaml_scalar(key);
  if (quoted_key.size() > 1000) {
    out << "  ? " << quoted_key << "\n  : " << yaml_scalar(value) << "\n";
  } else {
    out << "  " << quoted_key << ": " << yaml_scalar(value) << "\n";
  }
}

void write_group(std::ostream& out, const Group& group) {
  for (const auto& [label, facts] : group.labels) {
    out << "  # '" << yaml_comment_text(label) << "': " << uses_text(facts.uses) << ", first at "
        << yaml_comment_text(facts.file) << ":" << facts.line << "\n";
  }
  for (const auto* pair : group.pairs) {
    out << "  # " << same_because_name(pair->reason) << ": '" << yaml_comment_text(pair->variant) << "' and '"
        << yaml_comment_text(pair->canonical) << "': " << yaml_comment_text(pair->evidence) << "\n";
  }
  for (const auto& [label, facts] : group.labels) {
    if (label != group.canonical) write_mapping(out, label, group.canonical);
  }
}

}  // namespace

std::vector<Suggestion> suggestions_of(const std::vector<LabelCensus::Pair>& pairs) {
  std::vector<Suggestion> suggestions;
  for (const auto& group : groups_of(pairs)) {
    for (const auto& [label, facts] : group.labels) {
      if (label != group.canonical) suggestions.push_back({group.kind, label, group.canonical});
    }
  }
  std::sort(suggestions.begin(), suggestions.end(), [](const Suggestion& x, const Suggestion& y) {
    return std::tie(x.kind, x.variant) < std::tie(y.kind, y.variant);
  });
  return suggestions;
}

std::string suggestion_file(const std::vector<LabelCensus::Pair>& pairs, std::size_t files, bool by_meaning) {
  std::ostringstream out;
  out << "# A draft reconciliation file, written by foon-merge --suggest-labels over " << files
      << (files == 1 ? " file" : " files") << ",\n"
      << "# judging labels " << (by_meaning ? "by meaning (WordNet) and spelling" : "by spelling alone (no WordNet)")
      << ". Each map sends a variant label to its canonical label.\n"
      << "# Review every group: delete the mappings that are wrong, then merge with --labels FILE.\n";
  const auto groups = groups_of(pairs);
  for (const LabelKind kind : {LabelKind::object, LabelKind::state, LabelKind::motion}) {
    const std::string section = vocabulary_kind_name(kind) + "s";
    const bool any = std::any_of(groups.begin(), groups.end(), [&](const Group& group) { return group.kind == kind; });
    if (!any) {
      out << section << ": {}\n";
      continue;
    }
    out << section << ":\n";
    for (const auto& group : groups) {
      if (group.kind == kind) write_group(out, group);
    }
  }
  return out.str();
}

}  // namespace foon::merge
