// libFuzzer target: the pack reader. The input's checksum is made right before it is
// read (a fuzzer cannot find one by chance), so that the checks behind it are what is
// fuzzed. Invariant: a pack that reads writes back as a pack that reads as the same FOON
// (compared as JSON, which holds whatever a pack does; FOON text may refuse some of it,
// a ',' inside an ingredient say, with a WriteError).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "foon/formats/pack/pack.h"
#include "foon/formats/writers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  foon::seal_pack(bytes);
  const foon::ReadResult first =
      foon::read_pack(foon::FileBytes::from_string(bytes), "fuzz.foonpack", foon::ObjectModel::assignment);
  if (foon::count_errors(first.diagnostics) > 0) return 0;
  // Everything a tool asks of a FOON, from the mapped arrays.
  for (std::size_t object = 0; object < first.foon.object_count(); ++object) {
    (void)first.foon.producers(object);
    (void)first.foon.consumers(object);
    (void)first.foon.object(object);
  }
  const std::string text = foon::write_foon(first.foon, foon::Format::json);
  try {
    (void)foon::write_foon(first.foon, foon::Format::lab);
  } catch (const foon::WriteError&) {
  }
  std::string again;
  foon::write_pack(first.foon, [&](std::string_view piece) { again += piece; });
  const foon::ReadResult second =
      foon::read_pack(foon::FileBytes::from_string(again), "again.foonpack", foon::ObjectModel::assignment);
  if (foon::count_errors(second.diagnostics) > 0 || foon::write_foon(second.foon, foon::Format::json) != text)
    std::abort();
  return 0;
}
