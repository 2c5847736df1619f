#pragma once
/// Every distinct string of a FOON stored once: labels of objects, states, motions,
/// related objects and ingredients, times, markers, comments, file names. A FOON refers to
/// them by LabelId, so that comparing and hashing labels is comparing integers.

#include <cstdint>
#include <optional>
#include <string_view>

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

class LabelTable {
 public:
  /// The id of text, added when new.
  LabelId intern(std::string_view text);
  /// The id of text, if the table has it.
  std::optional<LabelId> find(std::string_view text) const;
  std::string_view operator[](LabelId id) const {
    const std::uint32_t begin = id == 0 ? 0 : ends_[id - 1];
    return {bytes_.data() + begin, ends_[id] - begin};
  }
  std::size_t size() const { return ends_.size(); }

  // The three arrays, for the pack file: the bytes of every label one after the other,
  // where each ends, and the open-addressing hash table (id + 1 in each slot, 0 empty).
  Column<char> bytes_;
  Column<std::uint32_t> ends_;
  Column<std::uint32_t> slots_;

 private:
  void grow();
};

}  // namespace foon
