#pragma once
/// Writing outputs so that a failure never leaves a half-written or damaged file.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace foon {

/// An output written piece by piece into a temporary file beside its path, and put in
/// place by commit(): flushed to disk, then renamed over the path. Destroyed without a
/// commit (an exception, a failed write), the temporary file is removed and the path is
/// untouched. Failures throw WriteError. A path of "-" writes to standard output.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  /// sync: flush to disk first (false: the caller syncs many files at once; see
  /// write_files_atomically).
  void commit(bool sync = true);
  /// Closes the temporary file, flushed or not, without renaming it yet.
  void close(bool sync);
  /// Renames the closed temporary file over the path.
  void rename();

 private:
  void abandon();
  std::string path_, temporary_;
  int fd_ = -1;
  std::size_t pending_ = static_cast<std::size_t>(-1);  // its slot for the signal handler
  bool done_ = false;
};

/// Writes several outputs so that each is replaced whole or not at all, with one flush to
/// disk for them all: every file is written to its temporary file, the file system is
/// synced once, then every temporary file is renamed over its path. (A sync a file costs
/// a journal commit each.)
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

/// Writes content to a temporary file beside path, flushes it to disk, then renames it
/// over path. On any failure the temporary file is removed, path is untouched, and
/// WriteError is thrown. A path of "-" writes to standard output.
void write_file_atomically(const std::string& path, const std::string& content);

/// Makes a folder and its parents; throws WriteError when it cannot.
void make_folders(const std::string& folder);

}  // namespace foon
