#pragma once
/// The bytes of an input file. A regular file up to read_limit bytes is read into memory,
/// so that a file changed while it is read cannot change what is read; a larger one is
/// mapped into memory and read in place (a pack file is then used as it lies). Anything
/// else (standard input, a pipe) is read to its end.
///
/// A mapped file must not be changed in place while it is read (our writers never do: they
/// replace a file by renaming a new one over it). If it is truncated, the program ends
/// with "error: FILE changed while it was read" and exit status 3 instead of a SIGBUS; if
/// its bytes are rewritten in place, what is read is undefined, as for git's packs.

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace foon {

class FileBytes {
 public:
  /// Files up to this size are read, larger ones mapped.
  static constexpr std::size_t read_limit = std::size_t{64} << 20;

  /// The file's bytes, or null with the reason in error. "-" is standard input.
  static std::shared_ptr<const FileBytes> open(const std::string& path, std::string& error);
  /// Bytes already in memory (a test's, a fuzzer's).
  static std::shared_ptr<const FileBytes> from_string(std::string bytes);
  ~FileBytes();
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;

  std::string_view view() const { return map_ ? std::string_view(static_cast<const char*>(map_), size_) : copy_; }
  /// For a reader about to read every byte of a mapped file: the system reads it ahead.
  void read_ahead() const;

 private:
  FileBytes() = default;
  void* map_ = nullptr;
  std::size_t size_ = 0;
  std::string copy_;
};

}  // namespace foon
