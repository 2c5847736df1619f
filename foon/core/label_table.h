#pragma once
/// Every distinct string of a FOON stored once: labels of objects, states, motions,
/// related objects and ingredients, times, markers, comments, file names. A FOON refers to
/// them by LabelId, so that comparing and hashing labels is comparing integers.

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>

#include "foon/core/column.h"

namespace foon {

using LabelId = std::uint32_t;
/// No label at all (an absent related object), as opposed to the empty label "".
inline constexpr LabelId no_label = 0xFFFFFFFFu;

/// A stable 64-bit hash (XXH3): the same on every machine and build, so that hash tables
/// can be stored in a pack file.
std::uint64_t stable_hash(const void* data, std::size_t size);
inline std::uint64_t stable_hash(std::string_view text) {
  return stable_hash(text.data(), text.size());
}

/// A label table's three arrays, as a pack file holds them: the bytes of every label one
/// after the other, where each ends, and the open-addressing hash table (id + 1 in each
/// slot, 0 empty).
struct LabelArrays {
  Column<char> bytes;
  Column<std::uint32_t> ends;
  Column<std::uint32_t> slots;
};

class LabelTable {
 public:
  LabelTable() = default;
  /// The table of arrays a reader has checked (pack_checks.cc: each label ends in order
  /// within the bytes, and the hash table holds each once).
  explicit LabelTable(LabelArrays arrays) : arrays_(std::move(arrays)) {}

  /// The id of text, added when new.
  LabelId intern(std::string_view text);
  /// The id of text, if the table has it.
  std::optional<LabelId> find(std::string_view text) const;
  std::string_view operator[](LabelId id) const {
    const std::uint32_t begin = id == 0 ? 0 : arrays_.ends[id - 1];
    return {arrays_.bytes.data() + begin, arrays_.ends[id] - begin};
  }
  std::size_t size() const { return arrays_.ends.size(); }
  /// Gives back the room kept for growth (the hash table keeps its own).
  void shrink() {
    arrays_.bytes.shrink();
    arrays_.ends.shrink();
  }
  /// The arrays, for the pack writer.
  const LabelArrays& arrays() const { return arrays_; }

 private:
  void grow();

  LabelArrays arrays_;
};

}  // namespace foon
