#include "foon/util/file_bytes.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <memory>
#include <mutex>
#include <vector>

#include "foon/util/diagnostics.h"

namespace foon {

namespace {

// ---- The mapped files, and what a SIGBUS on one of them means ----

/// A file mapped now: where, and its name for the message. Read by the signal handler.
struct Mapping {
  std::atomic<const char*> begin{nullptr};
  std::size_t size = 0;
  char name[256] = {};
  std::atomic<int> truncated{0};  ///< recovering: the rest was mapped as zeros
};
std::array<Mapping, 64> mappings;
std::mutex mappings_lock;  // for those who change the table, not for the handler

void write_all(const char* text) {
  for (std::size_t left = std::strlen(text); left > 0;) {
    const ssize_t wrote = ::write(2, text, left);
    if (wrote <= 0) return;
    text += wrote;
    left -= static_cast<std::size_t>(wrote);
  }
}

/// recover_from_truncated_mappings(): a SIGBUS in a mapped file is survived, not fatal;
/// the handler that was there before it, for a SIGBUS elsewhere.
std::atomic<bool> recovering{false};
struct sigaction before_recovering {};

/// A SIGBUS in a mapped file: it was truncated under the reader. A program ends with a
/// diagnostic and the bad-input status; a library user that recovers gets zeros for the
/// rest of the mapping, and the mapping is marked (the reader reports it). A SIGBUS
/// elsewhere keeps its default action, or the handler there was before.
void on_bus_error(int signal_number, siginfo_t* info, void*) {
  const char* at = static_cast<const char*>(info->si_addr);
  for (Mapping& mapping : mappings) {
    const char* begin = mapping.begin.load();
    if (begin == nullptr || at < begin || at >= begin + mapping.size) continue;
    if (recovering.load()) {
      // Anonymous pages (zeros) over the rest, from the faulting page on: the read that
      // faulted is done again and goes on. mmap is a system call, safe here.
      const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
      const auto from = reinterpret_cast<std::uintptr_t>(at) & ~(page - 1);
      const auto end = reinterpret_cast<std::uintptr_t>(begin) + mapping.size;
      // NOLINTNEXTLINE(performance-no-int-to-ptr): the page's address, for mmap
      if (::mmap(reinterpret_cast<void*>(from), end - from, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1,
                 0) != MAP_FAILED) {
        mapping.truncated.store(1);
        return;
      }
    }
    write_all(program_invocation_short_name);
    write_all(": error: ");
    write_all(mapping.name);
    write_all(": ");
    write_all(FileBytes::changed_while_read.data());  // a literal: it ends in a null byte
    write_all("\n");
    ::_exit(exit_code::bad_input);
  }
  if (recovering.load() && info->si_code > 0) {
    // A fault: put back what was there, and return. The fault comes again and that acts
    // (a core dump, Python's faulthandler).
    ::sigaction(SIGBUS, &before_recovering, nullptr);
    return;
  }
  // Sent, not a fault (or passed on by a handler that acted already): it ends the process.
  static_cast<void>(signal_number);
  std::signal(SIGBUS, SIG_DFL);
  std::raise(SIGBUS);
}

/// The mapping's slot, or -1 when there is none.
int guard(const void* map, std::size_t size, const std::string& path) {
  const std::lock_guard<std::mutex> lock(mappings_lock);
  for (std::size_t slot = 0; slot < mappings.size(); ++slot) {
    Mapping& mapping = mappings[slot];
    if (mapping.begin.load() != nullptr) continue;
    mapping.size = size;
    std::strncpy(mapping.name, path.c_str(), sizeof mapping.name - 1);
    mapping.truncated.store(0);
    mapping.begin.store(static_cast<const char*>(map));
    return static_cast<int>(slot);
  }
  // More than 64 files mapped at once: this one has no message, only the signal.
  return -1;
}

void unguard(const void* map) {
  const std::lock_guard<std::mutex> lock(mappings_lock);
  for (Mapping& mapping : mappings) {
    if (mapping.begin.load() == map) mapping.begin.store(nullptr);
  }
}

/// "64 MiB", "1 GiB".
std::string size_text(std::size_t bytes) {
  return bytes >= (std::size_t{1} << 30) ? std::to_string(bytes >> 30) + " GiB" : std::to_string(bytes >> 20) + " MiB";
}

/// Why an input of more than limit bytes is refused.
std::string too_large(std::size_t limit) {
  return limit == FileBytes::most_read ? "holds more than " + size_text(limit) +
                                             ", the most read from standard input, a pipe or a device (a "
                                             "larger FOON can be given as a file)"
                                       : "holds more than " + size_text(limit) + ", the most this input may hold";
}

/// Why open_regular refuses a file of this type.
std::string not_regular(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO, not a regular file";
  if (S_ISCHR(mode)) return "is a character device, not a regular file";
  if (S_ISBLK(mode)) return "is a block device, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

enum class Read { whole, failed, too_large };

/// Reads fd to its end, or up to limit bytes and one more (then too_large). The bytes are
/// read into blocks, not a string grown as they come: a growing string would write each
/// byte several times (zeroed, then copied at each doubling).
Read read_to_end(int fd, std::string& content, std::size_t limit) {
  constexpr std::size_t block_size = std::size_t{1} << 24;
  std::vector<std::unique_ptr<char[]>> blocks;
  std::size_t total = 0, in_last = block_size;
  while (true) {
    if (in_last == block_size) {
      if (total > limit) return Read::too_large;
      blocks.emplace_back(new char[block_size]);  // not zeroed: every byte used is read into
      in_last = 0;
    }
    const ssize_t got = ::read(fd, blocks.back().get() + in_last, block_size - in_last);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return Read::failed;
    if (got == 0) break;
    in_last += static_cast<std::size_t>(got);
    total += static_cast<std::size_t>(got);
  }
  if (total > limit) return Read::too_large;
  content.clear();
  content.reserve(total);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    content.append(blocks[i].get(), i + 1 == blocks.size() ? in_last : block_size);
  }
  return Read::whole;
}

}  // namespace

void report_truncated_mappings() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    struct sigaction action {};
    action.sa_sigaction = on_bus_error;
    action.sa_flags = SA_SIGINFO;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGBUS, &action, nullptr);
  });
}

void recover_from_truncated_mappings() {
  const std::lock_guard<std::mutex> lock(mappings_lock);
  recovering.store(true);  // (over report_truncated_mappings(), whose handler this is too)
  struct sigaction current {};
  if (::sigaction(SIGBUS, nullptr, &current) == 0 && (current.sa_flags & SA_SIGINFO) != 0 &&
      current.sa_sigaction == on_bus_error) {
    return;
  }
  // Installed anew whenever another took its place (Python's faulthandler, enabled after
  // the module was imported): that one is then what a SIGBUS elsewhere goes to.
  struct sigaction action {};
  action.sa_sigaction = on_bus_error;
  action.sa_flags = SA_SIGINFO | SA_NODEFER;
  sigemptyset(&action.sa_mask);
  before_recovering = current;
  ::sigaction(SIGBUS, &action, nullptr);
}

bool FileBytes::truncated() const {
  return slot_ >= 0 && mappings[static_cast<std::size_t>(slot_)].truncated.load() != 0;
}

std::shared_ptr<const FileBytes> FileBytes::open(const std::string& path, std::string& error, std::size_t limit) {
  return open_file(path, error, limit, false);
}

std::shared_ptr<const FileBytes> FileBytes::open_regular(const std::string& path, std::string& error,
                                                         std::size_t limit) {
  return open_file(path, error, limit, true);
}

std::shared_ptr<const FileBytes> FileBytes::open_file(const std::string& path, std::string& error, std::size_t limit,
                                                      bool regular_only) {
  std::shared_ptr<FileBytes> bytes(new FileBytes());
  const std::size_t stream_limit = std::min(limit, most_read);
  if (regular_only) {
    // Looked at first: a device is never opened (opening one can act, a tape's rewinding).
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) {
      error = "cannot open the file";
      return nullptr;
    }
    if (!S_ISREG(info.st_mode)) {
      error = not_regular(info.st_mode);
      return nullptr;
    }
  } else if (path == "-") {
    const Read read = read_to_end(0, bytes->copy_, stream_limit);
    if (read != Read::whole) {
      error = read == Read::too_large ? "standard input " + too_large(stream_limit)
                                      : std::string("cannot read standard input: ") + std::strerror(errno);
      return nullptr;
    }
    return bytes;
  }
  // Regular files only: opened without waiting, so that a FIFO put in the file's place
  // since it was looked at does not block (for a regular file the flag changes nothing).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (regular_only ? O_NONBLOCK : 0));
  if (fd < 0) {
    error = "cannot open the file";
    return nullptr;
  }
  struct stat info {};
  if (::fstat(fd, &info) == 0 && S_ISDIR(info.st_mode)) {
    ::close(fd);
    // A folder of FOONs is a merge's likely mistake; of anything else, just a mistake.
    error = limit == no_limit ? "is a folder; name the files in it (" + path + "/*.txt)" : "is a folder, not a file";
    return nullptr;
  }
  if (regular_only && !S_ISREG(info.st_mode)) {
    ::close(fd);
    error = not_regular(info.st_mode);
    return nullptr;
  }
  const auto size = static_cast<std::size_t>(info.st_size);
  if (S_ISREG(info.st_mode) && size > limit) {
    ::close(fd);
    error = "the file " + too_large(limit);
    return nullptr;
  }
  if (S_ISREG(info.st_mode) && size > map_threshold) {
    // Mapped, not read ahead yet: a reader checks what it can (a pack's size in its
    // header) before it reads every byte (read_ahead).
    void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (map != MAP_FAILED) {
      ::close(fd);
      bytes->map_ = map;
      bytes->size_ = size;
      bytes->slot_ = guard(map, size, path);
      return bytes;
    }
  }
  const Read read = read_to_end(fd, bytes->copy_, S_ISREG(info.st_mode) ? limit : stream_limit);
  const int saved = errno;
  ::close(fd);
  if (read != Read::whole) {
    error = read == Read::too_large ? "the file " + too_large(stream_limit)
                                    : std::string("cannot read the file: ") + std::strerror(saved);
    return nullptr;
  }
  return bytes;
}

std::shared_ptr<const FileBytes> FileBytes::from_string(std::string bytes) {
  std::shared_ptr<FileBytes> result(new FileBytes());
  result->copy_ = std::move(bytes);
  return result;
}

void FileBytes::read_ahead() const {
  if (!map_) return;
    // Populated at once where the system can (Linux 5.14): every byte is about to be read,
    // and one call costs less than a page fault every few pages. Else read ahead.
#ifdef MADV_POPULATE_READ
  if (::madvise(map_, size_, MADV_POPULATE_READ) == 0) return;
#endif
  ::madvise(map_, size_, MADV_WILLNEED);
}

FileBytes::~FileBytes() {
  if (!map_) return;
  unguard(map_);
  ::munmap(map_, size_);
}

}  // namespace foon
