// libFuzzer target: the JSON reader, both shapes. Invariants: what reads without an error
// is written in every format, or refused by a text format with a WriteError (FOON text
// cannot hold a ',' in an ingredient, say); our JSON always writes, and reads back as the
// same units.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "foon/formats/formats.h"
#include "foon/formats/writers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const foon::ReadResult result = foon::read_json(text, "fuzz.json");
  if (foon::count_errors(result.diagnostics) > 0) return 0;
  for (const auto format : {foon::Format::lab, foon::Format::idless, foon::Format::assignment, foon::Format::json_lab,
                            foon::Format::dot, foon::Format::pack}) {
    try {
      (void)foon::write_foon(result.foon, format);
    } catch (const foon::WriteError&) {
      if (format == foon::Format::json_lab || format == foon::Format::pack) std::abort();
    }
  }
  const foon::ReadResult again = foon::read_json(foon::write_foon(result.foon, foon::Format::json), "again.json");
  if (foon::count_errors(again.diagnostics) > 0 || again.foon.unit_count() != result.foon.unit_count()) std::abort();
  for (std::size_t i = 0; i < result.foon.unit_count(); ++i) {
    if (!again.foon.unit(i).same_content(result.foon.unit(i))) std::abort();
  }
  return 0;
}
