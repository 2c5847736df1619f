#include "foon/util/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "foon/util/diagnostics.h"

namespace foon {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::filesystem::path fresh_folder() {
  const auto folder = std::filesystem::temp_directory_path() / ("foon-atomic-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

TEST(WriteFileAtomically, ReplacesTheFileWhole) {
  const auto path = (fresh_folder() / "out.txt").string();
  write_file_atomically(path, "old\n");
  write_file_atomically(path, "new\n");
  EXPECT_EQ(read_all(path), "new\n");
}

// A name as long as a folder holds (255 bytes, a UTF-8 character across the cut) is
// written: its temporary file's name is cut short, not refused as too long.
TEST(WriteFileAtomically, ANameOfTheLongestLengthIsWritten) {
  const auto folder = fresh_folder();
  std::string name(243, 'a');
  name += "\xC3\xA9" + std::string(10, 'b');  // é at bytes 243-244, where 255 - 11 cuts
  ASSERT_EQ(name.size(), 255u);
  const auto path = (folder / name).string();
  write_file_atomically(path, "old\n");
  write_file_atomically(path, "new\n");
  EXPECT_EQ(read_all(path), "new\n");
  EXPECT_TRUE(write_new_file((folder / (name.substr(0, 254) + "c")).string(), "x"));
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) entries += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(entries, 2u);  // no temporary file left
}

TEST(WriteFilesAtomically, ReplacesEveryFileWithOneSyncForAll) {
  const auto folder = fresh_folder();
  std::vector<std::pair<std::string, std::string>> files;
  for (int i = 0; i < 300; ++i)
    files.emplace_back((folder / ("tree-" + std::to_string(i) + ".txt")).string(), std::to_string(i));
  write_file_atomically(files[7].first, "old\n");
  write_files_atomically(files);  // more than the signal handler's slots: written in groups
  for (const auto& [path, content] : files) EXPECT_EQ(read_all(path), content);
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) entries += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(entries, 300u);  // no temporary file left
}

TEST(WriteFilesAtomically, OneFileThatCannotBeWrittenLeavesEveryOtherAsItWas) {
  const auto folder = fresh_folder();
  const std::string first = (folder / "a.txt").string();
  write_file_atomically(first, "old\n");
  EXPECT_THROW(write_files_atomically({{first, "new\n"}, {(folder / "missing" / "b.txt").string(), "b"}}), WriteError);
  EXPECT_EQ(read_all(first), "old\n");
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) entries += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(entries, 1u);
}

// A full disk, simulated with a file size limit in a child process: the write fails, the
// old output stays as it was, and no temporary file is left behind.
TEST(WriteFileAtomically, AFailedWriteLeavesTheOldFileIntact) {
  const auto folder = fresh_folder();
  const auto path = (folder / "universal.txt").string();
  write_file_atomically(path, "the good universal FOON\n");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{100, 100};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_file_atomically(path, std::string(10000, 'x'));
    } catch (const WriteError&) {
      ::_exit(42);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 42) << "the write should have failed";
  EXPECT_EQ(read_all(path), "the good universal FOON\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++files;
  EXPECT_EQ(files, 1u);
}

TEST(WriteFileAtomically, AMissingFolderIsAWriteError) {
  EXPECT_THROW(write_file_atomically("/nonexistent-folder/out.txt", "x"), WriteError);
}

}  // namespace
}  // namespace foon
