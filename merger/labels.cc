#include "merger/labels.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>

#include "foon/text_util.h"

namespace foon::merge {

void for_each_label(FunctionalUnit& unit, const std::function<void(LabelUse)>& visit) {
  auto visit_object = [&](ObjectNode& object) {
    visit({LabelKind::object, object.label, &object.id, object.line});
    for (auto& state : object.states) {
      visit({LabelKind::state, state.label, &state.id, state.line});
      if (state.related_object) visit({LabelKind::object, *state.related_object, nullptr, state.line});
      if (state.ingredients) {
        for (auto& ingredient : *state.ingredients) visit({LabelKind::object, ingredient, nullptr, state.line});
      }
    }
  };
  for (auto& input : unit.inputs) visit_object(input);
  visit({LabelKind::motion, unit.motion.label, &unit.motion.id, unit.motion.line});
  for (auto& output : unit.outputs) visit_object(output);
}

namespace {
/// True when normalising would not change the label (most labels): no capital, no blank
/// at either end, no blank but single spaces inside.
bool is_normal(std::string_view label) {
  if (label.empty()) return true;
  if (label.front() == ' ' || label.back() == ' ') return false;
  char previous = 'x';
  for (const char c : label) {
    if ((c >= 'A' && c <= 'Z') || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f') return false;
    if (c == ' ' && previous == ' ') return false;
    previous = c;
  }
  return true;
}
}  // namespace

std::string normalised_label(std::string_view label) {
  return is_normal(label) ? std::string(label) : to_lower(collapse_blanks(label));
}

void ChangeLog::record(LabelKind kind, const std::string& from, const std::string& to, const std::string& reason,
                       const std::string& file, std::size_t line) {
  ++occurrences_;
  const std::string key = vocabulary_kind_name(kind) + '\x1f' + from + '\x1f' + to + '\x1f' + reason;
  const auto [it, inserted] = index_.try_emplace(key, changes_.size());
  if (inserted) changes_.push_back({kind, from, to, reason, file, line, 0});
  ++changes_[it->second].count;
}

std::vector<Diagnostic> ChangeLog::notes() const {
  std::vector<Diagnostic> notes;
  for (const auto& change : changes_) {
    std::string message = vocabulary_kind_name(change.kind) + " label '" + change.from + "' " + change.reason +
                          " to '" + change.to + "'";
    if (change.count > 1) message += " (" + std::to_string(change.count) + " times)";
    notes.push_back({change.file, change.line, 0, Severity::note, std::move(message)});
  }
  return notes;
}

void normalise_unit(FunctionalUnit& unit, const std::string& file, ChangeLog& log) {
  for_each_label(unit, [&](LabelUse use) {
    const bool starred = use.kind == LabelKind::motion && !use.label.empty() && use.label.back() == '*';
    if (!starred && is_normal(use.label)) return;
    std::string fixed = normalised_label(use.label);
    if (use.kind == LabelKind::motion && fixed.size() > 1 && fixed.back() == '*') {
      fixed = std::string(rtrim(std::string_view(fixed).substr(0, fixed.size() - 1)));
      unit.motion.composite = true;
    }
    if (fixed == use.label) return;
    log.record(use.kind, use.label, fixed, "normalised", file, use.line);
    use.label = std::move(fixed);
  });
}

const std::map<std::string, std::string>& LabelRules::map(LabelKind kind) const {
  switch (kind) {
    case LabelKind::object: return objects;
    case LabelKind::state: return states;
    case LabelKind::motion: return motions;
  }
  return objects;
}

namespace {

void report(std::vector<Diagnostic>& diagnostics, const std::string& path, const YAML::Mark& mark,
            Severity severity, std::string message) {
  diagnostics.push_back({path, static_cast<std::size_t>(mark.line + 1), static_cast<std::size_t>(mark.column + 1),
                         severity, std::move(message)});
}

void read_rule_map(const YAML::Node& node, const std::string& path, const std::string& section,
                   std::map<std::string, std::string>& rules, std::vector<Diagnostic>& diagnostics) {
  if (node.IsNull()) return;
  if (!node.IsMap()) {
    report(diagnostics, path, node.Mark(), Severity::error,
           "'" + section + "' must map labels to their canonical label ('tongs: tong')");
    return;
  }
  for (const auto& pair : node) {
    if (!pair.first.IsScalar() || !pair.second.IsScalar()) {
      report(diagnostics, path, pair.first.Mark(), Severity::error, "each entry of '" + section + "' must be 'label: canonical label'");
      continue;
    }
    const auto fault = field_fault(pair.first.Scalar()) ? field_fault(pair.first.Scalar()) : field_fault(pair.second.Scalar());
    if (fault) {
      report(diagnostics, path, pair.first.Mark(), Severity::error, "the entry " + *fault);
      continue;
    }
    // Scalars are read as text, so 'on: off' stays two words and never becomes booleans.
    const std::string from = normalised_label(pair.first.Scalar());
    const std::string to = normalised_label(pair.second.Scalar());
    if (rules.count(from)) {
      report(diagnostics, path, pair.first.Mark(), Severity::error, "duplicate key '" + from + "' in '" + section + "'");
      continue;
    }
    if (from == to) {
      report(diagnostics, path, pair.first.Mark(), Severity::warning, "'" + from + "' is mapped to itself");
      continue;
    }
    rules.emplace(from, to);
  }
  for (const auto& pair : node) {
    if (!pair.second.IsScalar()) continue;
    const std::string to = normalised_label(pair.second.Scalar());
    if (rules.count(to)) {
      report(diagnostics, path, pair.second.Mark(), Severity::warning,
             "'" + to + "' is itself mapped to '" + rules.at(to) + "'; rules are applied once, not in chains");
    }
  }
}

}  // namespace

LabelRules read_label_rules(const std::string& path, std::vector<Diagnostic>& diagnostics) {
  LabelRules rules;
  rules.file = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.push_back({path, 0, 0, Severity::error, "cannot open the file"});
    return rules;
  }
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(in);
  } catch (const YAML::DeepRecursion& e) {
    report(diagnostics, path, e.mark, Severity::error, "invalid YAML: nested too deep; the file holds three flat maps");
    return rules;
  } catch (const YAML::Exception& e) {
    report(diagnostics, path, e.mark, Severity::error, "invalid YAML: " + e.msg);
    return rules;
  }
  if (documents.size() > 1) {
    report(diagnostics, path, documents[1].Mark(), Severity::error,
           "a second YAML document starts here ('---'); the file holds one");
    return rules;
  }
  if (documents.empty() || documents[0].IsNull()) return rules;
  const YAML::Node& document = documents[0];
  if (!document.IsMap()) {
    report(diagnostics, path, document.Mark(), Severity::error, "expected the maps 'objects', 'states' and 'motions'");
    return rules;
  }
  std::set<std::string> seen;
  for (const auto& section : document) {
    const std::string name = section.first.IsScalar() ? section.first.Scalar() : "";
    if (!seen.insert(name).second) {
      report(diagnostics, path, section.first.Mark(), Severity::error, "duplicate key '" + name + "'");
      continue;
    }
    if (name == "objects") {
      read_rule_map(section.second, path, name, rules.objects, diagnostics);
    } else if (name == "states") {
      read_rule_map(section.second, path, name, rules.states, diagnostics);
    } else if (name == "motions") {
      read_rule_map(section.second, path, name, rules.motions, diagnostics);
    } else {
      const std::string guess = closest_match(name, {"objects", "states", "motions"});
      report(diagnostics, path, section.first.Mark(), Severity::error,
             "unknown key '" + name + "'" + (guess.empty() ? "; expected objects, states or motions" : "; did you mean '" + guess + "'?"));
    }
  }
  return rules;
}

void apply_rules(FunctionalUnit& unit, const LabelRules& rules, const std::string& file, ChangeLog& log) {
  if (rules.empty()) return;
  for_each_label(unit, [&](LabelUse use) {
    const auto& map = rules.map(use.kind);
    const auto it = map.find(use.label);
    if (it == map.end()) return;
    log.record(use.kind, use.label, it->second, "reconciled (" + rules.file + ")", file, use.line);
    use.label = it->second;
    if (use.id) use.id->reset();
  });
}

}  // namespace foon::merge
