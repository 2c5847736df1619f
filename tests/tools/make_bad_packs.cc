// Writes the bad-input corpus's pack files into OUT/pack/: a small valid pack, damaged
// in one way each. Packs are binary and made by this toolchain, so they are made at test
// time rather than kept.   make_bad_packs OUT
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>

#include "foon/formats/formats.h"
#include "foon/formats/pack/pack.h"
#include "tests/support/pack_forgery.h"

namespace {

constexpr const char* small_foon =
    "# Source:\thttps://example.org/tea\n//\n"
    "O\twater\t0\nS\tcold\nS\tin\t[kettle]\nO\tstove\t0\nS\ton\nM\tboil\t<0:01,0:05>\nO\twater\t0\nS\thot\nS\tin\t["
    "kettle]\n//\n"
    "O\twater\t0\nS\thot\nS\tin\t[kettle]\nO\tcup\t0\nS\tcontains\t{tea bag}\nM\tpour\t<0:06,0:09>\n"
    "O\ttea\t0\nS\tbrewed\nS\tin\t[cup]\n//\n";

// Offsets in the layout of docs/pack-format.md.
constexpr std::size_t version_at = 8, table_at = 64, entry_size = 24;

std::uint64_t read64(const std::string& bytes, std::size_t at) {
  std::uint64_t value;
  std::memcpy(&value, bytes.data() + at, sizeof value);
  return value;
}
void write32(std::string& bytes, std::size_t at, std::uint32_t value) {
  std::memcpy(bytes.data() + at, &value, sizeof value);
}

/// Where section `id` starts, from the section table.
std::size_t section_offset(const std::string& bytes, std::uint32_t id) {
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 12, sizeof count);
  for (std::uint32_t i = 0; i < count; ++i) {
    std::uint32_t entry_id;
    std::memcpy(&entry_id, bytes.data() + table_at + i * entry_size, sizeof entry_id);
    if (entry_id == id) return read64(bytes, table_at + i * entry_size + 8);
  }
  std::cerr << "no section " << id << "\n";
  std::exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_bad_packs OUT\n";
    return 2;
  }
  const std::filesystem::path out = std::filesystem::path(argv[1]) / "pack";
  std::filesystem::create_directories(out);
  const foon::ReadResult read = foon::read_text(small_foon, "tea.txt", foon::ObjectModel::assignment);
  std::string valid;
  foon::write_pack(read.foon, [&](std::string_view piece) { valid += piece; });
  const auto write = [&](const std::string& name, const std::function<void(std::string&)>& damage) {
    std::string bytes = valid;
    damage(bytes);
    std::ofstream(out / name, std::ios::binary) << bytes;
  };
  write("truncated-header.foonpack", [](std::string& b) { b.resize(40); });
  write("truncated.foonpack", [](std::string& b) { b.resize(b.size() / 2); });
  write("flipped-byte.foonpack", [](std::string& b) { b[b.size() - 20] = static_cast<char>(b[b.size() - 20] ^ 0x10); });
  write("future-version.foonpack", [](std::string& b) { write32(b, version_at, 99); });
  // Hostile: damaged behind a valid checksum, so that only the checks of content see it.
  write("unit-node-out-of-bounds.foonpack", [](std::string& b) {
    write32(b, section_offset(b, 9), 1000000);  // the first unit's first node
    foon::seal_pack(b);
  });
  write("label-end-out-of-bounds.foonpack", [](std::string& b) {
    write32(b, section_offset(b, 2), 0xFFFFFFF0u);  // where the first label ends
    foon::seal_pack(b);
  });
  write("section-out-of-bounds.foonpack", [](std::string& b) {
    write32(b, table_at + 8, 0x7FFFFFF8u);  // the first section's offset
    foon::seal_pack(b);
  });
  write("label-with-newline.foonpack", [](std::string& b) {
    b[section_offset(b, 1) + 2] = '\n';  // inside the first label
    foon::seal_pack(b);
  });
  write("empty.foonpack", [](std::string& b) { b.assign("FOONPACK"); });
  // Forged to hang or crash a reader that trusted the index (each once did).
  const auto each_slot = [](std::string& b, std::uint32_t section, std::size_t width, std::uint64_t empty_becomes) {
    const foon::forgery::SectionSpan span = foon::forgery::sections(b).at(section);
    for (std::size_t i = 0; i < span.count; ++i) {
      const std::size_t slot = span.offset + i * width;
      std::uint64_t entry = 0;
      std::memcpy(&entry, b.data() + slot, width);
      if (entry == 0) std::memcpy(b.data() + slot, &empty_becomes, width);
    }
    foon::seal_pack(b);
  };
  write("label-table-full.foonpack", [&](std::string& b) { each_slot(b, 3, 4, 1); });
  // The index is checked when it is used: in the reader's model (foon-merge's level3).
  std::string level3;
  foon::write_pack(foon::read_text(small_foon, "tea.txt").foon, [&](std::string_view piece) { level3 += piece; });
  const auto write_level3 = [&](const std::string& name, const std::function<void(std::string&)>& damage) {
    std::string bytes = level3;
    damage(bytes);
    std::ofstream(out / name, std::ios::binary) << bytes;
  };
  write_level3("object-table-full.foonpack", [&](std::string& b) { each_slot(b, 23, 8, 0xDEADBEEF00000001ull); });
  write_level3("consumer-of-another-object.foonpack", [](std::string& b) {
    write32(b, section_offset(b, 30), 1);  // the first object's first consumer: unit 0 becomes unit 1
    foon::seal_pack(b);
  });
  write("reserved-header-bytes.foonpack", [](std::string& b) { b[60] = 7; });
  return 0;
}
