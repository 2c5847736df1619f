#pragma once
/// The bytes of an input file. A regular file up to map_threshold bytes is read into
/// memory, so that a file changed while it is read cannot change what is read; a larger
/// one is mapped into memory and read in place (a pack file is then used as it lies).
/// Anything else (standard input, a pipe, a device) is read to its end, up to a limit: an
/// endless input (/dev/zero) is refused, not read until memory runs out.
///
/// A mapped file must not be changed in place while it is read (our writers never do: they
/// replace a file by renaming a new one over it). If it is truncated, the program ends
/// with "error: FILE: the file changed while it was read" and exit status 3 instead of a
/// SIGBUS; if its bytes are rewritten in place, what is read is undefined, as for git's
/// packs. That diagnostic is a program's choice, not the library's: it needs
/// report_truncated_mappings() called once at start (the tools do, in cli/run_tool.cc);
/// without it a truncated mapping gives the process its SIGBUS, as any mapping would.

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <string_view>

namespace foon {

/// Installs the SIGBUS handler that turns a mapped input truncated under the reader into
/// the diagnostic above and exit status 3. For programs (the tools); a library user, such
/// as the Python module, keeps its own handlers.
void report_truncated_mappings();

/// For a library user that must not end the process (the Python module): a mapped input
/// truncated under the reader reads as zeros from there on and is marked truncated(), and
/// read_file reports "the file changed while it was read" instead of what it read. A SIGBUS
/// anywhere else goes to the handler there was before. Called before each read, it puts
/// itself back if another handler has taken its place since.
void recover_from_truncated_mappings();

class FileBytes {
 public:
  /// Regular files up to this size are read, larger ones mapped.
  static constexpr std::size_t map_threshold = std::size_t{64} << 20;
  /// The most read from standard input, a pipe or a device (1 GiB): a larger FOON is given
  /// as a regular file, which is mapped whatever its size.
  static constexpr std::size_t most_read = std::size_t{1} << 30;
  /// The most a small input may hold, a regular file or not (64 MiB): kitchens, goals,
  /// rates, utensils, reconciliation files, vocabulary indexes and annotations, which are
  /// parsed whole into trees.
  static constexpr std::size_t most_small = std::size_t{64} << 20;
  static constexpr std::size_t no_limit = std::numeric_limits<std::size_t>::max();
  /// What a mapped file truncated under its reader is said to be.
  static constexpr std::string_view changed_while_read =
      "the file changed while it was read (it was truncated; replace a file by renaming a new one over it)";

  /// The file's bytes, or null with the reason in error. "-" is standard input. limit: the
  /// most bytes the input may hold (a regular file's size is checked before it is read or
  /// mapped); what is read from a stream never holds more than most_read.
  static std::shared_ptr<const FileBytes> open(const std::string& path, std::string& error,
                                               std::size_t limit = no_limit);
  /// As open, for a regular file (or a symbolic link to one) only: anything else (a FIFO,
  /// a device, a socket, a folder) is refused, never read ("is a FIFO, not a regular
  /// file"). For what reads files a folder holds, or reads a file again and again (the
  /// review server), where a FIFO put in a file's place would block it forever: the file is
  /// looked at before it is opened, and opened without waiting for a writer, so that one
  /// put there in between is refused too.
  static std::shared_ptr<const FileBytes> open_regular(const std::string& path, std::string& error,
                                                       std::size_t limit = no_limit);
  /// Bytes already in memory (a test's, a fuzzer's).
  static std::shared_ptr<const FileBytes> from_string(std::string bytes);
  ~FileBytes();
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;

  std::string_view view() const { return map_ ? std::string_view(static_cast<const char*>(map_), size_) : copy_; }
  /// For a reader about to read every byte of a mapped file: the system reads it ahead.
  void read_ahead() const;
  /// Whether the file was truncated while mapped (recover_from_truncated_mappings): what
  /// was read of it is not the file's.
  bool truncated() const;

 private:
  FileBytes() = default;
  static std::shared_ptr<const FileBytes> open_file(const std::string& path, std::string& error, std::size_t limit,
                                                    bool regular_only);
  void* map_ = nullptr;
  std::size_t size_ = 0;
  int slot_ = -1;  // its entry in the table of mappings the SIGBUS handler reads
  std::string copy_;
};

}  // namespace foon
