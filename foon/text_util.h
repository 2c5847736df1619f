#pragma once
/// Small string helpers shared by the readers, writers and the merger.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace foon {

std::string_view rtrim(std::string_view text);
std::string_view trim(std::string_view text);
std::string to_lower(std::string_view text);
/// Trims and turns every run of blanks inside into one space.
std::string collapse_blanks(std::string_view text);
/// Splits on every separator; "a,,b" gives three parts, "" gives one empty part.
std::vector<std::string> split(std::string_view text, char separator);
std::string join(const std::vector<std::string>& parts, std::string_view separator);

/// Where a line stops being text: the first byte that is not valid UTF-8 or is a control
/// character other than tab, with a sentence saying what it is. A FOON file or label is
/// text; bytes like these mean a binary or mis-encoded file, and would make invalid JSON.
struct TextFault {
  std::size_t offset;
  std::string what;
};
std::optional<TextFault> find_text_fault(std::string_view line);

/// "0x0F": a byte, for messages.
std::string hex_byte(unsigned char byte);

/// Why a value read from JSON or YAML cannot be one field of a FOON text line, as the end
/// of a sentence ("holds a tab"), or nullopt when it can. Escapes ("\t", "\u0000") let
/// those formats hold what a FOON line cannot.
/// A comment line may hold tabs ("# Source:\t<url>"): pass tabs_allowed for one.
std::optional<std::string> field_fault(std::string_view value, bool tabs_allowed = false);

/// Levenshtein distance, giving up (returning limit + 1) once it exceeds limit.
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit);

/// The closest of candidates to word within a small edit distance, for "did you mean".
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace foon
