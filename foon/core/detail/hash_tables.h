#pragma once
/// The open-addressing hash tables of a compact FOON (its nodes, motions and objects), and
/// the checks on its sizes: shared by foon.cc (building) and index.cc (objects).

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "foon/core/column.h"
#include "foon/core/label_table.h"
#include "foon/core/records.h"

namespace foon::detail {

inline std::uint32_t checked_index(std::size_t value) {
  if (value >= none) throw std::length_error("a FOON may hold at most 4 billion of each part");
  return static_cast<std::uint32_t>(value);
}

inline std::uint64_t hash_of(const std::vector<std::uint32_t>& words) {
  return stable_hash(words.data(), words.size() * sizeof(std::uint32_t));
}

/// Open addressing, each slot the high half of the entry's hash and its index + 1 (0:
/// empty), so that most entries that only share a slot are passed over without reading
/// them. Finds the slot of an entry equal to what `same` looks for, or the empty slot
/// where it goes.
inline std::uint64_t slot_entry(std::uint64_t hash, std::size_t index) {
  return (hash & 0xFFFFFFFF00000000ull) | static_cast<std::uint32_t>(index + 1);
}

template <class Same>
inline std::size_t probe(const Column<std::uint64_t>& slots, std::uint64_t hash, Same same) {
  const std::size_t mask = slots.size() - 1;
  const std::uint64_t tag = hash & 0xFFFFFFFF00000000ull;
  std::size_t slot = hash & mask;
  for (;; slot = (slot + 1) & mask) {
    const std::uint64_t entry = slots[slot];
    if (entry == 0) return slot;
    if ((entry & 0xFFFFFFFF00000000ull) == tag && same(static_cast<std::uint32_t>(entry) - 1)) return slot;
  }
}

inline std::uint32_t index_in(std::uint64_t entry) {
  return static_cast<std::uint32_t>(entry) - 1;
}

/// Makes a table for entries (or a larger one) and puts every entry back, by its hash.
template <class Hash>
inline void regrow(Column<std::uint64_t>& slots, std::size_t entries, Hash hash) {
  std::size_t capacity = 64;
  while (capacity < (entries + 1) * 2) capacity *= 2;
  Array<std::uint64_t> table(capacity, 0);
  for (std::size_t i = 0; i < entries; ++i) {
    const std::uint64_t h = hash(i);
    std::size_t slot = h & (capacity - 1);
    while (table[slot] != 0) slot = (slot + 1) & (capacity - 1);
    table[slot] = slot_entry(h, i);
  }
  slots.mutate() = std::move(table);
}

inline bool needs_growth(const Column<std::uint64_t>& slots, std::size_t entries) {
  return (entries + 1) * 2 > slots.size();
}

}  // namespace foon::detail
