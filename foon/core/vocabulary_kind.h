#pragma once
/// What a label names: an object, a state or a motion, as the lab's three vocabulary index
/// files and a merge's census of labels count them apart.

#include <cstdint>
#include <string>

#include "foon/util/enum_names.h"

namespace foon {

/// Its numbers are a pack file's (the label census's kind): never renumber them.
enum class VocabularyKind : std::uint32_t { object = 0, state = 1, motion = 2 };

inline constexpr EnumNames<VocabularyKind, 3> vocabulary_kinds{
    {{{VocabularyKind::object, "object"}, {VocabularyKind::state, "state"}, {VocabularyKind::motion, "motion"}}},
    "object"};

/// "object", "state", "motion".
inline std::string vocabulary_kind_name(VocabularyKind kind) {
  return vocabulary_kinds.name(kind);
}

}  // namespace foon
