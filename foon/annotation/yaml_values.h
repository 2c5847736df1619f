#pragma once
/// Typed values out of a YAML tree (yaml_tree.h), for a format's reader: each problem is
/// a diagnostic at the line and column of the value concerned, and reading goes on, so
/// that one run reports every problem of a file.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foon/formats/yaml_tree.h"
#include "foon/util/diagnostics.h"

namespace foon::annotate {

/// "a map", "a list", "nothing" or the scalar quoted: what a message says was found.
std::string describe_kind(const YamlNode& node);

class YamlValues {
 public:
  explicit YamlValues(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  std::vector<Diagnostic>& diagnostics() { return diagnostics_; }

  void report(const YamlNode& node, Severity severity, std::string message);

  void error(const YamlNode& node, std::string message) { report(node, Severity::error, std::move(message)); }

  /// The map's values by key; reports duplicate keys (the tree keeps both; a map would keep one silently) and
  /// unknown keys, with the nearest known one.
  std::map<std::string, YamlNode> check_keys(const YamlNode& map, const std::vector<std::string>& known,
                                             const std::string& what);

  /// TABS_ALLOWED: for a text that becomes a comment line, where a tab may stand ("notes").
  std::optional<std::string> text(const YamlNode& node, const std::string& what, bool tabs_allowed = false);

  /// A text or a list of texts ('source', 'notes'): EACH names an item, WHOLE the one text.
  std::vector<std::string> texts(const YamlNode& node, const std::string& each, const std::string& whole,
                                 bool tabs_allowed = false);

  /// YAML escapes ("\t", "\x01") and block scalars can hold what a FOON line cannot.
  bool fits_a_field(const YamlNode& node, const std::string& what, bool tabs_allowed = false);

  /// An ingredient or a related object: a blank one is a warning, and not kept (callers
  /// leave it out), as FOON text's "{salt,,pepper}" and "on\t[]" are: no label is empty.
  std::optional<std::string> name_or_blank(const YamlNode& node, const std::string& what);

  std::optional<bool> flag(const YamlNode& node, const std::string& what);

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace foon::annotate
