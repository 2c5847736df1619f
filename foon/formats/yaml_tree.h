#pragma once
/// A YAML document as a small tree of nodes that know where they stand, read with libyaml.
///
/// Every YAML input (annotations, kitchens and goals, reconciliation files) is read with
/// libyaml's event parser. yaml-cpp 0.7, tried first, was several times slower on large
/// annotations, and its LoadAll never returns on the six bytes ", ]3]\n" (found by
/// fuzzing), while its Load drops every document after the first without a word. Every
/// scalar stays the text written (YAML 1.1's "on" and "yes" are words), and duplicate keys
/// are kept, so that a reader can report them.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace foon {

struct YamlPair;

struct YamlNode {
  enum class Kind { null, scalar, sequence, map };
  Kind kind = Kind::null;
  std::string scalar;                ///< the text of a scalar
  std::size_t line = 0, column = 0;  ///< 1-based
  std::vector<YamlNode> items;       ///< a sequence's
  std::vector<YamlPair> pairs;       ///< a map's, in order, duplicates kept

  bool is_map() const { return kind == Kind::map; }
  bool is_sequence() const { return kind == Kind::sequence; }
  bool is_scalar() const { return kind == Kind::scalar; }
  bool is_null() const { return kind == Kind::null; }
  /// Entries of a map or a sequence.
  std::size_t size() const;
};

/// A key and its value.
struct YamlPair {
  YamlNode first, second;
};

inline std::size_t YamlNode::size() const {
  return is_map() ? pairs.size() : items.size();
}

struct YamlError {
  std::string message;
  std::size_t line = 0, column = 0;  ///< 1-based
  bool syntax = true;                ///< false: valid YAML holding a character no FOON may hold
  /// The message as a diagnostic says it: "invalid YAML: ..." for a syntax error.
  std::string sentence() const { return syntax ? "invalid YAML: " + message : message; }
};

/// The one document of the text; an empty text is a null node. A second document, nesting
/// deeper than 64 levels, or aliases that expand it far past its size, are errors.
std::variant<YamlNode, YamlError> parse_yaml(std::string_view text);

}  // namespace foon
