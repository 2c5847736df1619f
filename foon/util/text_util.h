#pragma once
/// Small string helpers shared by the readers, writers and the merger.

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
/// "1 unit", "2 units": a count and its noun, an s added but for one.
inline std::string counted(std::size_t n, std::string_view noun) {
  return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

/// Levenshtein distance, giving up (returning limit + 1) once it exceeds limit.
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit);

/// The closest of candidates to word within a small edit distance, for "did you mean".
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

/// A plural label's singular by its spelling ("berries" → "berry", "tomatoes" → "tomato",
/// "tongs" → "tong"); "" when the label does not look plural.
std::string singular(const std::string& label);

}  // namespace foon
