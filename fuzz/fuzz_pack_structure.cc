// libFuzzer target: a valid pack changed the way a forger who knows its layout would
// change it. The input is a list of changes, 8 bytes each: which section (1 byte), which
// 32-bit word of it (3 bytes), and the new value (4 bytes), kept small (an index in range
// for the tea pack) unless the section byte's top bit is set. The checksum is made again
// after the changes, so that only the reader's checks of content stand between the forged
// pack and the searches. Invariant: a pack that passes them survives every search,
// every method, with its tree checked and written (tests/support/pack_forgery.h).
#include <cstdint>
#include <string>
#include <vector>

#include "foon/formats/pack/pack.h"
#include "tests/support/pack_forgery.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string valid = foon::forgery::valid_pack();
  static const auto sections = foon::forgery::sections(valid);
  static const std::vector<foon::forgery::SectionSpan> spans = [] {
    std::vector<foon::forgery::SectionSpan> list;
    for (const auto& [id, span] : sections) {
      if (span.count * span.element_size >= 4) list.push_back(span);
    }
    return list;
  }();
  std::string bytes = valid;
  for (std::size_t at = 0; at + 8 <= size; at += 8) {
    const foon::forgery::SectionSpan& span = spans[(data[at] & 0x7F) % spans.size()];
    const std::size_t word =
        (data[at + 1] | data[at + 2] << 8 | data[at + 3] << 16) % (span.count * span.element_size / 4);
    std::uint32_t value = data[at + 4] | data[at + 5] << 8 | data[at + 6] << 16 | std::uint32_t{data[at + 7]} << 24;
    if ((data[at] & 0x80) == 0) value %= 40;  // in range: the tea pack has fewer than 40 of each part
    foon::forgery::write32(bytes, span.offset + 4 * word, value);
  }
  foon::seal_pack(bytes);
  const foon::ReadResult read =
      foon::read_pack(foon::FileBytes::from_string(bytes), "forged.foonpack", foon::ObjectModel::assignment);
  if (foon::count_errors(read.diagnostics) == 0) foon::forgery::use_every_way(read.foon);
  return 0;
}
