#include "foon/core/label_table.h"

#include <stdexcept>
#include <string>
// Inlined: most labels are a few bytes, and a call into the library would cost more than
// the hash.
#define XXH_INLINE_ALL
#include <xxhash.h>

namespace foon {

std::uint64_t stable_hash(const void* data, std::size_t size) {
  return XXH3_64bits(data, size);
}

std::optional<LabelId> LabelTable::find(std::string_view text) const {
  if (arrays_.slots.empty()) return std::nullopt;
  const std::size_t mask = arrays_.slots.size() - 1;
  std::size_t slot = stable_hash(text) & mask;
  // A table always has an empty slot (a pack's is checked for one); the bound is a second guard.
  for (std::size_t tried = 0; tried < arrays_.slots.size(); ++tried, slot = (slot + 1) & mask) {
    const std::uint32_t entry = arrays_.slots[slot];
    if (entry == 0) return std::nullopt;
    if ((*this)[entry - 1] == text) return entry - 1;
  }
  return std::nullopt;
}

LabelId LabelTable::intern(std::string_view text) {
  if (!arrays_.bytes.empty() && text.data() >= arrays_.bytes.begin() && text.data() < arrays_.bytes.end()) {
    return intern(std::string(text));  // a label of this table: copied, as the bytes may move
  }
  if ((size() + 1) * 2 > arrays_.slots.size()) grow();
  Array<std::uint32_t>& slots = arrays_.slots.mutate();
  const std::size_t mask = slots.size() - 1;
  std::size_t slot = stable_hash(text) & mask;
  for (;; slot = (slot + 1) & mask) {
    const std::uint32_t entry = slots[slot];
    if (entry == 0) break;
    if ((*this)[entry - 1] == text) return entry - 1;
  }
  Array<char>& bytes = arrays_.bytes.mutate();
  if (bytes.size() + text.size() > 0xFFFFFFFFu || size() >= 0xFFFFFFFEu) {
    throw std::length_error("a FOON's labels may hold at most 4 GiB");
  }
  bytes.insert(bytes.end(), text.begin(), text.end());
  arrays_.ends.push_back(static_cast<std::uint32_t>(bytes.size()));
  const auto id = static_cast<LabelId>(size() - 1);
  slots[slot] = id + 1;
  return id;
}

void LabelTable::grow() {
  std::size_t capacity = arrays_.slots.empty() ? 64 : arrays_.slots.size() * 2;
  Array<std::uint32_t> slots(capacity, 0);
  const std::size_t mask = capacity - 1;
  for (LabelId id = 0; id < size(); ++id) {
    std::size_t slot = stable_hash((*this)[id]) & mask;
    while (slots[slot] != 0) slot = (slot + 1) & mask;
    slots[slot] = id + 1;
  }
  arrays_.slots.mutate() = std::move(slots);
}

}  // namespace foon
