#include "foon/util/file_bytes.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "foon/formats/formats.h"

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

TEST(FileBytes, OpenRegularRefusesAFifoADeviceAndAFolderWithoutWaitingForAWriter) {
  const std::string fifo = scratch_file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string error;
  // No writer ever comes: open would wait forever, open_regular refuses it at once.
  EXPECT_EQ(FileBytes::open_regular(fifo, error), nullptr);
  EXPECT_EQ(error, "is a FIFO, not a regular file");
  EXPECT_EQ(FileBytes::open_regular("/dev/null", error), nullptr);
  EXPECT_EQ(error, "is a character device, not a regular file");
  EXPECT_EQ(FileBytes::open_regular(std::filesystem::temp_directory_path().string(), error), nullptr);
  EXPECT_EQ(error, "is a folder, not a file");
  EXPECT_EQ(FileBytes::open_regular(fifo + "-missing", error), nullptr);
  EXPECT_EQ(error, "cannot open the file");
  std::filesystem::remove(fifo);
  // A regular file, and a symbolic link to one, are read as open reads them.
  const std::string path = scratch_file("regular"), link = scratch_file("link");
  std::ofstream(path, std::ios::binary) << "video: {id: a}\n";
  std::filesystem::create_symlink(path, link);
  for (const auto& name : {path, link}) {
    const auto bytes = FileBytes::open_regular(name, error);
    ASSERT_TRUE(bytes) << error;
    EXPECT_EQ(bytes->view(), "video: {id: a}\n");
  }
  std::filesystem::remove(link);
  std::filesystem::remove(path);
}

// The same under a library user that must not end (the Python module): the read goes on
// over zeros, the bytes say they were truncated, and read_file reports the change instead
// of what it read. In a child process, since the handler it installs is the process's.
TEST(FileBytes, ALargeFileTruncatedWhileReadIsReportedToAProgramThatRecovers) {
  const std::string path = scratch_file("large-recovered");
  const auto make_file = [&] {
    {
      // Enough lines for the reader's progress (every 65,536 lines), whose report cuts the
      // file short mid-read; then a sparse hole, so that the file is mapped at once.
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      for (int i = 0; i < 70000; ++i) out << "# a comment line\n";
    }
    std::filesystem::resize_file(path, FileBytes::map_threshold + 4096);
  };
  const auto read_while_truncated = [&] {
    recover_from_truncated_mappings();
    make_file();
    std::string error;
    const auto bytes = FileBytes::open(path, error);
    if (!bytes) std::exit(10);
    std::filesystem::resize_file(path, 0);
    const volatile char byte = bytes->view()[FileBytes::map_threshold];
    if (byte != 0 || !bytes->truncated()) std::exit(11);
    make_file();
    bool cut = false;
    const ReadResult read = read_file(path, ObjectModel::level3, [&](std::size_t, std::size_t) {
      if (!cut) std::filesystem::resize_file(path, 0);
      cut = true;
    });
    const std::vector<Diagnostic> expected = {
        {path, 0, 0, Severity::error, std::string(FileBytes::changed_while_read)}};
    std::exit(cut && read.diagnostics == expected && read.foon.unit_count() == 0 ? 0 : 12);
  };
  EXPECT_EXIT(read_while_truncated(), ::testing::ExitedWithCode(0), "");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace foon
