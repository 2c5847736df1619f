#include "foon/util/file_bytes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace foon {
namespace {

std::string scratch_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))).string();
}

TEST(FileBytes, ASmallFileIsReadSoThatChangingItLaterChangesNothing) {
  const std::string path = scratch_file("small");
  std::ofstream(path, std::ios::binary) << "FOONPACK and the rest";
  std::string error;
  const auto bytes = FileBytes::open(path, error);
  ASSERT_TRUE(bytes) << error;
  std::filesystem::resize_file(path, 0);
  EXPECT_EQ(bytes->view(), "FOONPACK and the rest");
  std::filesystem::remove(path);
}

TEST(FileBytes, ALargeFileTruncatedWhileItIsReadEndsTheProgramWithADiagnostic) {
  // A mapped file cut short under the reader: a SIGBUS, which ends the program with the
  // bad-input status and says which file changed, once a program asks for it (the tools do).
  report_truncated_mappings();
  const std::string path = scratch_file("large");
  std::ofstream(path, std::ios::binary) << "FOONPACK";
  std::filesystem::resize_file(path, FileBytes::map_threshold + 4096);  // sparse: made at once
  std::string error;
  const auto bytes = FileBytes::open(path, error);
  ASSERT_TRUE(bytes) << error;
  EXPECT_EQ(bytes->view().substr(0, 8), "FOONPACK");
  std::filesystem::resize_file(path, 0);
  const auto read_a_byte = [&] {
    const volatile char byte = bytes->view()[FileBytes::map_threshold];
    (void)byte;
  };
  EXPECT_EXIT(read_a_byte(), ::testing::ExitedWithCode(3),
              ": error: " + path + ": the file changed while it was read \\(it was truncated");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace foon
