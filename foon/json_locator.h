#pragma once
/// Finds where a value stands in a JSON text, by its JSON pointer ("/0/input_nodes/2"),
/// so that a diagnostic about the value's content can name its line and column.

#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>

#include "foon/diagnostics.h"

namespace foon {

struct TextPosition {
  std::size_t line = 1;    ///< 1-based
  std::size_t column = 1;  ///< 1-based, in bytes
};

/// The 1-based line and column of a byte offset.
TextPosition position_of_offset(std::string_view text, std::size_t offset);

/// nlohmann::json's parse error (its byte position and what()) as a diagnostic:
/// "invalid JSON: <the parser's sentence>" at the line and column of the byte.
Diagnostic json_syntax_error(std::string_view text, const std::string& file, std::size_t byte, const std::string& what);

class JsonLocator {
 public:
  /// text must be valid JSON (it is scanned without checks).
  explicit JsonLocator(std::string_view text);
  /// The position of the value at pointer; of the document when it is not found.
  TextPosition find(const std::string& pointer) const;

 private:
  void skip_blanks();
  void scan_value(const std::string& pointer, std::size_t depth);
  void skip_nested_value();

  static constexpr std::size_t max_depth = 64;
  std::string scan_string();

  std::string_view text_;
  std::size_t at_ = 0;
  std::unordered_map<std::string, std::size_t> offsets_;
};

}  // namespace foon
