#pragma once
/// Finds where a value stands in a JSON text, by its JSON pointer ("/0/input_nodes/2"),
/// so that a diagnostic about the value's content can name its line and column.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "foon/util/diagnostics.h"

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
  /// O(log lines): a reader asks for the line of every object it reads.
  TextPosition find(const std::string& pointer) const;

  /// A key written twice in one object: the JSON parser keeps the last value and says
  /// nothing, so the reader reports it.
  struct DuplicateKey {
    std::string key;
    TextPosition first, second;  ///< of the two values
  };
  const std::vector<DuplicateKey>& duplicate_keys() const { return duplicate_keys_; }

 private:
  void skip_blanks();
  /// Pointers are kept as their FNV-1a hashes, made as the scan goes down (a child's is
  /// its parent's carried on over "/key"): no string is built for any of the millions of
  /// values of a large file. Two pointers with one hash would only misplace a message.
  using PointerHash = std::uint64_t;
  static PointerHash extend(PointerHash hash, std::string_view more);
  void scan_value(PointerHash pointer, std::size_t depth);
  void skip_nested_value();

  static constexpr std::size_t max_depth = 64;
  std::string scan_string();

  std::string_view text_;
  std::size_t at_ = 0;
  TextPosition position(std::size_t offset) const;

  std::vector<std::pair<PointerHash, std::size_t>> offsets_;  // sorted by hash after the scan
  std::vector<std::size_t> line_starts_;                      // the offset of each line's first byte
  std::vector<DuplicateKey> duplicate_keys_;
};

/// One error for each key the locator saw written twice.
std::vector<Diagnostic> duplicate_key_errors(const JsonLocator& locator, const std::string& file);

}  // namespace foon
