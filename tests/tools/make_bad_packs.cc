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
  return 0;
}
