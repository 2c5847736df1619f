#pragma once
/// The pack file: a binary snapshot of a compact FOON — its label table, its arrays, the
/// sources of every unit and the index (objects under a model, producers, consumers) —
/// that a tool maps into memory and uses as it is laid out, without parsing anything.
/// docs/pack-format.md gives the layout, so that another program can read it.
///
/// A pack is checked before it is used: its magic bytes, version, size, checksum (XXH3 of
/// everything after the header), the bounds of every section, every index it holds (a
/// label, a node, a unit, an object out of range), its hash tables (each entry once, with
/// a free slot) and its ranges (those of its units). A truncated, corrupted or hostile
/// pack gets a diagnostic, never a crash or a hang. The checksum makes accidental damage
/// certain to be seen; a pack made on purpose with a valid checksum that passes the checks
/// can only give wrong answers (docs/pack-format.md, "What a reader checks").

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "foon/formats/formats.h"
#include "foon/formats/writers.h"
#include "foon/util/file_bytes.h"

namespace foon {

/// The first eight bytes of every pack file.
inline constexpr std::string_view pack_magic = "FOONPACK";
inline constexpr std::uint32_t pack_version = 1;

/// Whether bytes start like a pack file.
inline bool is_pack(std::string_view bytes) {
  return bytes.substr(0, pack_magic.size()) == pack_magic;
}

/// Writes the FOON as a pack, with its index in the FOON's own model.
void write_pack(const Foon& foon, const Sink& sink);

/// Recomputes the checksum in a pack's header after its bytes were changed by hand (tests
/// and the fuzzer use it to reach the checks behind the checksum). Needs the header.
void seal_pack(std::string& bytes);

/// Reads a pack file's bytes (kept alive by the FOON, whose arrays are views into them).
/// The index is used when the pack's model is `model`; otherwise it is made again before
/// the FOON is returned (unless Indexing::skip).
ReadResult read_pack(std::shared_ptr<const FileBytes> bytes, const std::string& file, ObjectModel model,
                     Indexing indexing = Indexing::build);

}  // namespace foon
