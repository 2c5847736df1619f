#pragma once
/// Unicode normalisation, by ICU (Debian's libicu-dev; its NFC data is compiled into the
/// library, so nothing is loaded at run time). Labels are compared in normal form C, never
/// written in it: "café" typed as e and a combining accent (NFD), as U+00E9 (NFC), "Å" as
/// U+00C5 or the ångström sign U+212B, and a Hangul syllable or its jamo are one label to
/// every comparison, and each is written as it was read.

#include <string>
#include <string_view>

namespace foon {

/// The text in normal form C (canonical composition). Text that is not valid UTF-8 is
/// returned as it is, its bytes compared as bytes; ASCII is returned without a look-up.
std::string nfc(std::string_view text);

/// Whether two texts are the same once both are in normal form C.
bool same_in_nfc(std::string_view a, std::string_view b);

}  // namespace foon
