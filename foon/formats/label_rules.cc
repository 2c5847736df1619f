#include "foon/formats/label_rules.h"

#include <set>

#include "foon/formats/label_rule.h"
#include "foon/formats/yaml_tree.h"
#include "foon/util/file_bytes.h"
#include "foon/util/text_util.h"

namespace foon {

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

const std::map<std::string, std::string>& LabelRules::map(VocabularyKind kind) const {
  switch (kind) {
    case VocabularyKind::object:
      return objects;
    case VocabularyKind::state:
      return states;
    case VocabularyKind::motion:
      return motions;
  }
  return objects;
}

namespace {

void report(std::vector<Diagnostic>& diagnostics, const std::string& path, const YamlNode& node, Severity severity,
            std::string message) {
  diagnostics.push_back({path, node.line, node.column, severity, std::move(message)});
}

void read_rule_map(const YamlNode& node, const std::string& path, const std::string& section,
                   std::map<std::string, std::string>& rules, std::vector<Diagnostic>& diagnostics) {
  if (node.is_null()) return;
  if (!node.is_map()) {
    report(diagnostics, path, node, Severity::error,
           "'" + section + "' must map labels to their canonical label ('tongs: tong')");
    return;
  }
  for (const auto& [key, value] : node.pairs) {
    if (!key.is_scalar() || !value.is_scalar()) {
      report(diagnostics, path, key, Severity::error,
             "each entry of '" + section + "' must be 'label: canonical label'");
      continue;
    }
    auto fault = field_fault(key.scalar);
    if (!fault) fault = field_fault(value.scalar);
    if (fault) {
      report(diagnostics, path, key, Severity::error, "the entry " + *fault);
      continue;
    }
    // Scalars are read as text, so 'on: off' stays two words and never becomes booleans.
    const std::string from = normalised_label(key.scalar);
    const std::string to = normalised_label(value.scalar);
    if (rules.count(from)) {
      report(diagnostics, path, key, Severity::error, "duplicate key '" + from + "' in '" + section + "'");
      continue;
    }
    if (from == to) {
      report(diagnostics, path, key, Severity::warning, "'" + from + "' is mapped to itself");
      continue;
    }
    rules.emplace(from, to);
  }
  for (const auto& [key, value] : node.pairs) {
    if (!value.is_scalar()) continue;
    const std::string to = normalised_label(value.scalar);
    if (rules.count(to)) {
      report(diagnostics, path, value, Severity::warning,
             "'" + to + "' is itself mapped to '" + rules.at(to) + "'; rules are applied once, not in chains");
    }
  }
}

}  // namespace

LabelRules read_label_rules(const std::string& path, std::vector<Diagnostic>& diagnostics) {
  LabelRules rules;
  rules.file = path;
  std::string error;
  const auto bytes = FileBytes::open(path, error, FileBytes::most_small);
  if (!bytes) {
    diagnostics.push_back({path, 0, 0, Severity::error, error});
    return rules;
  }
  const auto parsed = parse_yaml(bytes->view());
  if (const auto* problem = std::get_if<YamlError>(&parsed)) {
    diagnostics.push_back({path, problem->line, problem->column, Severity::error, problem->sentence()});
    return rules;
  }
  const YamlNode& document = std::get<YamlNode>(parsed);
  if (document.is_null()) return rules;
  if (!document.is_map()) {
    report(diagnostics, path, document, Severity::error, "expected the maps 'objects', 'states' and 'motions'");
    return rules;
  }
  std::set<std::string> seen;
  for (const auto& [key, value] : document.pairs) {
    const std::string name = key.is_scalar() ? key.scalar : "";
    if (!seen.insert(name).second) {
      report(diagnostics, path, key, Severity::error, "duplicate key '" + name + "'");
      continue;
    }
    if (name == "objects") {
      read_rule_map(value, path, name, rules.objects, diagnostics);
    } else if (name == "states") {
      read_rule_map(value, path, name, rules.states, diagnostics);
    } else if (name == "motions") {
      read_rule_map(value, path, name, rules.motions, diagnostics);
    } else {
      const std::string guess = closest_match(name, {"objects", "states", "motions"});
      report(diagnostics, path, key, Severity::error,
             "unknown key '" + name + "'" +
                 (guess.empty() ? "; expected objects, states or motions" : "; did you mean '" + guess + "'?"));
    }
  }
  return rules;
}

}  // namespace foon
