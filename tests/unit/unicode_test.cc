// Unicode's normal form C, in which labels are compared (foon/util/unicode.h).

#include "foon/util/unicode.h"

#include <gtest/gtest.h>

namespace foon {
namespace {

TEST(Nfc, ComposesWhatCanBeComposed) {
  EXPECT_EQ(nfc("cafe\xCC\x81"), "caf\xC3\xA9");                         // e + U+0301 -> U+00E9
  EXPECT_EQ(nfc("\xE2\x84\xAB"), "\xC3\x85");                            // the angstrom sign U+212B -> U+00C5
  EXPECT_EQ(nfc("\xE1\x84\x80\xE1\x85\xA1 bowl"), "\xEA\xB0\x80 bowl");  // jamo U+1100 U+1161 -> U+AC00
  EXPECT_EQ(nfc("caf\xC3\xA9"), "caf\xC3\xA9");                          // composed already
}

TEST(Nfc, LeavesAsciiAndWhatIsNotUtf8AsTheyAre) {
  EXPECT_EQ(nfc("sweet potato"), "sweet potato");
  EXPECT_EQ(nfc(""), "");
  EXPECT_EQ(nfc("e\xCC\x81\xFF"), "e\xCC\x81\xFF");  // not UTF-8: bytes are bytes
  EXPECT_TRUE(same_in_nfc("cafe\xCC\x81", "caf\xC3\xA9"));
  EXPECT_FALSE(same_in_nfc("cafe", "caf\xC3\xA9"));
}

}  // namespace
}  // namespace foon
