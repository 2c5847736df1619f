#pragma once
/// The pack reader (pack.h's Pack::read), not part of the interface: pack_reader.cc maps a
/// pack's sections into a FOON, pack_checks.cc checks what it mapped before it is used.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "foon/formats/pack/detail/pack_layout.h"
#include "foon/formats/pack/pack.h"

namespace foon {

/// Checks a pack and, when it is sound, maps the FOON's arrays as views into it.
class Pack::Reader {
  using Header = pack_layout::Header;
  using Section = pack_layout::Section;
  using SectionEntry = pack_layout::SectionEntry;

 public:
  Reader(const FileBytes& file_bytes, const std::string& file, ReadResult& result)
      : file_bytes_(file_bytes), bytes_(file_bytes.view()), file_(file), result_(result), foon_(result.foon) {}

  bool load(ObjectModel model);
  /// What load() mapped and checked, for Foon::adopt.
  FoonArrays take_arrays() { return std::move(arrays_); }

 private:
  bool error(std::string message) {
    result_.diagnostics.push_back({file_, 0, 0, Severity::error, "pack file: " + std::move(message)});
    return false;
  }
  /// Nothing of a bad pack is kept.
  bool fail_clean() {
    result_.foon = Foon(result_.foon.model());
    arrays_ = {};
    return false;
  }

  // Mapping (pack_reader.cc): the header, the section table, then each part's sections.
  bool read_header();
  bool read_table();

  bool has_index() const { return sections_.count(pack_layout::node_objects) > 0; }

  /// The lowered spellings hold for any model.
  bool map_lowered();

  template <class T>
  bool map(Section id, Column<T>& column) {
    const auto found = sections_.find(id);
    if (found == sections_.end()) return error("section " + std::to_string(id) + " is missing");
    if (found->second.element_size != sizeof(T))
      return error("section " + std::to_string(id) + " has the wrong element size");
    column.view(reinterpret_cast<const T*>(bytes_.data() + found->second.offset), found->second.count);
    return true;
  }

  bool strings(Section bytes_id, Section ends_id, std::vector<std::string>& out);
  bool map_foon();
  bool map_tally();
  /// The label census (sections 40-42) copied out, each of its labels checked.
  bool map_census();
  bool map_demonstrations();

  std::uint64_t unit_count() const { return arrays_.units.size(); }

  static bool within(std::uint64_t begin, std::uint64_t count, std::uint64_t size) {
    return begin <= size && count <= size - begin;
  }

  bool map_index();

  // Checking (pack_checks.cc): every id, range and table entry of what was mapped.
  bool check_foon();
  /// begin holds count + 1 offsets, from 0, never decreasing, to size.
  bool check_offsets(const Column<std::uint32_t>& begin, std::uint64_t count, std::uint64_t size, const char* what);
  bool check_index();

  /// The ranges are what the units say (the searches rely on it): each unit's inputs and
  /// outputs are the distinct objects of its nodes in order, and the producers and
  /// consumers of each object are exactly the units that have it as an output or an input,
  /// in unit order. In place, without copying the ranges.
  bool check_ranges();

  const FileBytes& file_bytes_;
  std::string_view bytes_;
  const std::string& file_;
  ReadResult& result_;
  Foon& foon_;         ///< its comments, tally and census
  FoonArrays arrays_;  ///< the store and index mapped, for foon_ once checked
  Header header_{};
  std::map<std::uint32_t, SectionEntry> sections_;
};

}  // namespace foon
