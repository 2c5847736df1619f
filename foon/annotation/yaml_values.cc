#include "foon/annotation/yaml_values.h"

#include <algorithm>

#include "foon/formats/label_rule.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

std::string describe_kind(const YamlNode& node) {
  if (node.is_map()) return "a map";
  if (node.is_sequence()) return "a list";
  if (node.is_null()) return "nothing";
  return "'" + node.scalar + "'";
}

void YamlValues::report(const YamlNode& node, Severity severity, std::string message) {
  diagnostics_.push_back({file_, node.line, node.column, severity, std::move(message)});
}

std::map<std::string, YamlNode> YamlValues::check_keys(const YamlNode& map, const std::vector<std::string>& known,
                                                       const std::string& what) {
  std::map<std::string, YamlNode> values;
  for (const auto& pair : map.pairs) {
    const std::string key = pair.first.is_scalar() ? pair.first.scalar : "";
    if (!pair.first.is_scalar()) {
      error(pair.first, "a key of " + what + " must be a word");
      continue;
    }
    if (values.count(key)) {
      std::string message = "duplicate key '" + key;
      message += "' in " + what;
      error(pair.first, message);
      continue;
    }
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      const std::string guess = closest_match(key, known);
      std::string message = "unknown key '" + key;
      message += "' in " + what;
      message += guess.empty() ? "; expected " + join(known, ", ") : "; did you mean '" + guess + "'?";
      error(pair.first, message);
      continue;
    }
    values.emplace(key, pair.second);
  }
  return values;
}

std::optional<std::string> YamlValues::text(const YamlNode& node, const std::string& what, bool tabs_allowed) {
  if (!node.is_scalar() || trim(node.scalar).empty()) {
    error(node, what + " must be a word or words, not " + describe_kind(node));
    return std::nullopt;
  }
  if (!fits_a_field(node, what, tabs_allowed)) return std::nullopt;
  return node.scalar;
}

std::vector<std::string> YamlValues::texts(const YamlNode& node, const std::string& each, const std::string& whole,
                                           bool tabs_allowed) {
  std::vector<std::string> kept;
  if (node.is_sequence()) {
    for (const auto& item : node.items) {
      if (auto one = text(item, each, tabs_allowed)) kept.push_back(std::move(*one));
    }
  } else if (auto one = text(node, whole, tabs_allowed)) {
    kept.push_back(std::move(*one));
  }
  return kept;
}

bool YamlValues::fits_a_field(const YamlNode& node, const std::string& what, bool tabs_allowed) {
  const auto fault = field_fault(node.scalar, tabs_allowed);
  if (fault) error(node, what + " " + *fault);
  return !fault;
}

std::optional<std::string> YamlValues::name_or_blank(const YamlNode& node, const std::string& what) {
  if (!node.is_scalar()) {
    error(node, what + " must be a word or words, not " + describe_kind(node));
    return std::nullopt;
  }
  if (!fits_a_field(node, what)) return std::nullopt;
  if (trim(node.scalar).empty()) report(node, Severity::warning, what + " is blank and not kept");
  return node.scalar;
}

std::optional<bool> YamlValues::flag(const YamlNode& node, const std::string& what) {
  if (node.is_scalar() && (node.scalar == "true" || node.scalar == "false")) return node.scalar == "true";
  error(node, what + " must be true or false, not " + describe_kind(node));
  return std::nullopt;
}

}  // namespace foon::annotate
