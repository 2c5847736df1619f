#pragma once
/// The fast path of reading a JSON kitchen or goals file. The full reader (kitchen.cc)
/// parses into nlohmann's DOM and maps every value to its line, so that any problem is
/// reported where it is; most of a course query's reading time went there, for files that
/// turn out valid. This reads the plain case in one pass, with no DOM and no positions:
/// a list of objects of the known keys, strings of printable ASCII without escapes. For
/// anything else (an escape, a number, an unknown or repeated key, a fault in a label,
/// bad syntax) it gives up, and the full reader runs and says what and where.

#include <optional>
#include <string_view>
#include <vector>

#include "foon/formats/kitchen.h"

namespace foon::detail {

/// The entries, as the full reader would give them for this text; nullopt when the text is
/// not plain. goals: an entry may say "any": true or false.
std::optional<std::vector<ListedGoal>> read_plain_object_list(std::string_view text, bool goals);

}  // namespace foon::detail
