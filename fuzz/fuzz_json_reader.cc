// libFuzzer target: the JSON reader, both shapes; what reads without an error is written
// in every format.
#include <cstdint>
#include <string_view>

#include "foon/formats.h"
#include "foon/writers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const foon::ReadResult result = foon::read_json(text, "fuzz.json");
  if (foon::count_errors(result.diagnostics) > 0) return 0;
  for (const auto format : {foon::Format::lab, foon::Format::idless, foon::Format::assignment, foon::Format::json,
                            foon::Format::json_lab, foon::Format::dot}) {
    (void)foon::write_foon(result.foon, format);
  }
  return 0;
}
