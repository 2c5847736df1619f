#pragma once
/// Packs forged on purpose: a small valid pack, its sections found from its table, values
/// changed behind a valid checksum; and everything a tool asks of a FOON that reads, so
/// that a forged pack that passes the reader's checks is shown to be safe to use. Shared
/// by the pack tests, tests/tools/make_bad_packs.cc and the structural pack fuzzer.

#include <cstdint>
#include <map>
#include <string>

#include "foon/core/foon.h"

namespace foon::forgery {

/// A small pack in the assignment model, index and all: the tea FOON (3 units).
std::string valid_pack();

/// Where a section lies: its first byte, the size of an element, how many there are.
struct SectionSpan {
  std::size_t offset = 0;
  std::uint32_t element_size = 0;
  std::size_t count = 0;
};
/// The sections of a pack, by id, from its section table (docs/pack-format.md).
std::map<std::uint32_t, SectionSpan> sections(const std::string& pack);

std::uint32_t read32(const std::string& bytes, std::size_t at);
std::uint64_t read64(const std::string& bytes, std::size_t at);
void write32(std::string& bytes, std::size_t at, std::uint32_t value);
void write64(std::string& bytes, std::size_t at, std::uint64_t value);

/// Every method of foon-retrieve on every object as the goal, from the kitchen of the
/// objects no unit makes, with the tree checked and written; a goal and kitchen item the
/// FOON lacks looked up. What a FOON that read must survive (a writer may refuse a label,
/// with a WriteError, as the tools report it; nothing else may go wrong).
void use_every_way(const Foon& foon);

}  // namespace foon::forgery
