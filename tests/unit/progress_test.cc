// The progress line of long runs: what it says, and that it stays silent when told to.

#include "foon/util/progress.h"

#include <gtest/gtest.h>

namespace foon {
namespace {

TEST(Progress, SaysFilesUnitsAndRate) {
  const Progress progress("foon-merge", "files", 5000, false);
  EXPECT_EQ(progress.line(1200, 48000, 4.0), "foon-merge: 1,200/5,000 files (24%), 48,000 units, 300 files/s");
  EXPECT_EQ(progress.line(0, 0, 0), "foon-merge: 0/5,000 files (0%), 0 units");
}

TEST(Progress, SaysMegabytesForAFileBeingRead) {
  const Progress progress("foon-retrieve", "bytes", 3 << 20, false);
  EXPECT_EQ(progress.line(3 << 19, 1234567, 0.5), "foon-retrieve: reading 1.5/3.0 MB (50%), 1,234,567 units, 3.0 MB/s");
}

TEST(Progress, DrawsNothingWhenDisabled) {
  Progress progress("foon-merge", "files", 2, false);
  EXPECT_FALSE(progress.report());  // the callers then pay nothing
  testing::internal::CaptureStderr();
  progress.update(1, 1);
  progress.update(2, 2);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace foon
