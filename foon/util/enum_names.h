#pragma once
/// An enum's names written once, as a table: the name of a value, and the value of a name,
/// from the same rows (instead of a switch each way that could come to disagree).
///
///   constexpr EnumNames<Severity, 3> severity_names{
///       {{{Severity::note, "note"}, {Severity::warning, "warning"}, {Severity::error, "error"}}}, "error"};
///   severity_names.name(Severity::note) == "note"; severity_names.value("error") == Severity::error

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace foon {

template <class Enum>
struct EnumName {
  Enum value;
  const char* name;
};

template <class Enum, std::size_t N>
struct EnumNames {
  std::array<EnumName<Enum>, N> rows;
  /// The name of a value no row has (one cast from a number no value has).
  const char* unknown = "";

  constexpr const char* name(Enum value) const {
    for (const auto& row : rows) {
      if (row.value == value) return row.name;
    }
    return unknown;
  }
  /// The value of a name, if a row has it.
  constexpr std::optional<Enum> value(std::string_view name) const {
    for (const auto& row : rows) {
      if (name == row.name) return row.value;
    }
    return std::nullopt;
  }
};

}  // namespace foon
