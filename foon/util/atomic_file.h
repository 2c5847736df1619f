#pragma once
/// Writing outputs so that a failure never leaves a half-written or damaged file.
///
/// An output that is a regular file (or does not exist yet) is replaced whole: written to
/// a temporary file beside it, then renamed over it, keeping the permissions of the file
/// it replaces (a new one gets 0666 less the umask, as any new file). A symbolic link is
/// followed and the file it names is replaced, so the link stays a link. One of the
/// process's own descriptors (/dev/stdout, /dev/fd/N, /proc/self/fd/N, or a link to one)
/// is written into as the shell set it up (appending to a log, say). An output that exists
/// and is not a regular file (a character device such as /dev/null, a FIFO) is written
/// into, as cp does, and never replaced; a folder or a block device (a disk) is refused.
/// "-" is standard output.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace foon {

/// Installs handlers for SIGINT, SIGTERM, SIGHUP and SIGQUIT that remove the temporary
/// files of outputs being written, then end the program as the signal would. For programs
/// (the tools call it at start); a library user, such as the Python module, keeps its own
/// handlers, and an interrupted write may then leave a temporary file beside its output.
void remove_temporaries_on_signals();

/// Whether the output is written into in place (standard output, a device, a FIFO)
/// rather than replaced by a rename: such an output cannot be left as it was once a byte
/// is written to it.
bool written_in_place(const std::string& path);

/// An output written piece by piece into a temporary file beside its path, and put in
/// place by commit(): flushed to disk, then renamed over the path. Destroyed without a
/// commit (an exception, a failed write), the temporary file is removed and the path is
/// untouched. Failures throw WriteError. An output written in place (see above) is
/// written as the pieces come.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  /// sync: flush to disk first (false: the caller syncs many files at once; see
  /// OutputSet).
  void commit(bool sync = true);
  /// Closes the temporary file, flushed or not, without renaming it yet.
  void close(bool sync);
  /// Renames the closed temporary file over the path.
  void rename();
  /// The temporary file ("" for an output written in place).
  const std::string& temporary() const { return temporary_; }

 private:
  void abandon();
  std::string path_;    // as given, for messages
  std::string target_;  // the file replaced: the path, its symbolic links followed
  std::string temporary_;
  int fd_ = -1;
  int mode_ = -1;  // the permissions of the file replaced, which the new one keeps; -1: a new file
  bool to_stdout_ = false;
  bool in_place_ = false;
  std::atomic<int>* pending_ = nullptr;  // its slot for the signal handler
  bool done_ = false;
};

/// Every output of one run, replaced all together or not at all. commit() writes each
/// output that is replaced to its temporary file, then the outputs written in place, and
/// only when every one is written whole syncs the temporary files to disk (once for them
/// all: a sync a file costs a journal commit each) and renames each over its path. On any
/// failure before the renames nothing is replaced and the temporary files are removed.
class OutputSet {
 public:
  using Sink = std::function<void(std::string_view)>;
  /// Writes an output's bytes, a piece at a time, to the sink it is given.
  using Writer = std::function<void(const Sink&)>;

  void add(std::string path, Writer writer);
  void add(std::string path, std::string content);
  bool empty() const { return outputs_.empty(); }
  void commit();

 private:
  std::vector<std::pair<std::string, Writer>> outputs_;
};

/// The files of one run (path, content) written together: see OutputSet.
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

/// Writes a file that must not exist yet, and never replaces one, even one made a moment
/// before (it is written beside, then linked to its name, which fails if the name is
/// taken). False, with nothing written, when the path exists; WriteError on a failure.
bool write_new_file(const std::string& path, const std::string& content);

/// Writes files that must not exist yet, all of them or none, and never replaces one: each
/// is written beside its name, the file systems are synced once, then each is linked to
/// its name; when a name is taken (even a moment before), those linked already are
/// removed again. The path found taken (none made), or nullopt when every file was made;
/// WriteError on a failure (none made).
std::optional<std::string> write_new_files(const std::vector<std::pair<std::string, std::string>>& files);

/// Writes content to a temporary file beside path, flushes it to disk, then renames it
/// over path. On any failure the temporary file is removed, path is untouched, and
/// WriteError is thrown. A path of "-" writes to standard output.
void write_file_atomically(const std::string& path, const std::string& content);

/// Makes a folder and its parents; throws WriteError when it cannot.
void make_folders(const std::string& folder);

}  // namespace foon
