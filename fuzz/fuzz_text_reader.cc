// libFuzzer target: the FOON text reader, in every dialect. Invariant: a file read
// without an error writes back in its own dialect and reads again as the same units (at
// level 3, with the same times; lab output gives ids to nodes that had none, so ids are
// not compared; the assignment dialect keeps only its own model, which writes every
// relation as "in").
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "foon/formats/formats.h"
#include "foon/formats/writers.h"
#include "tests/support/string_keys.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const foon::ReadResult first = foon::read_text(text, "fuzz.txt");
  (void)first.foon.object_count();  // builds the graph and the index too
  if (foon::count_errors(first.diagnostics) > 0) return 0;
  const std::string written = foon::write_foon(first.foon, first.format);
  const foon::ReadResult second = foon::read_text(written, "again.txt");
  if (second.foon.unit_count() != first.foon.unit_count()) std::abort();
  const auto model =
      first.format == foon::Format::assignment ? foon::ObjectModel::assignment : foon::ObjectModel::level3;
  for (std::size_t i = 0; i < first.foon.unit_count(); ++i) {
    const auto& a = first.foon.unit(i);
    const auto& b = second.foon.unit(i);
    if (foon::reference::unit_key(a, model) != foon::reference::unit_key(b, model) ||
        a.motion.time_fields != b.motion.time_fields || a.motion.composite != b.motion.composite) {
      std::abort();
    }
  }
  return 0;
}
