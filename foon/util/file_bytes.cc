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
#include <cstring>
#include <iterator>
#include <mutex>

namespace foon {

namespace {

// ---- The mapped files, and what a SIGBUS on one of them means ----

/// A file mapped now: where, and its name for the message. Read by the signal handler.
struct Mapping {
  std::atomic<const char*> begin{nullptr};
  std::size_t size = 0;
  char name[256] = {};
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

/// A SIGBUS in a mapped file: it was truncated under the reader. The program ends with a
/// diagnostic and the bad-input status; a SIGBUS elsewhere keeps its default action.
void on_bus_error(int, siginfo_t* info, void*) {
  const char* at = static_cast<const char*>(info->si_addr);
  for (const Mapping& mapping : mappings) {
    const char* begin = mapping.begin.load();
    if (begin == nullptr || at < begin || at >= begin + mapping.size) continue;
    write_all(program_invocation_short_name);
    write_all(": error: ");
    write_all(mapping.name);
    write_all(
        ": the file changed while it was read (it was truncated; replace a file by renaming a new one over it)\n");
    ::_exit(3);
  }
  std::signal(SIGBUS, SIG_DFL);
  std::raise(SIGBUS);
}

void guard(const void* map, std::size_t size, const std::string& path) {
  static std::once_flag installed;
  std::call_once(installed, [] {
    struct sigaction action {};
    action.sa_sigaction = on_bus_error;
    action.sa_flags = SA_SIGINFO;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGBUS, &action, nullptr);
  });
  const std::lock_guard<std::mutex> lock(mappings_lock);
  for (Mapping& mapping : mappings) {
    if (mapping.begin.load() != nullptr) continue;
    mapping.size = size;
    std::strncpy(mapping.name, path.c_str(), sizeof mapping.name - 1);
    mapping.begin.store(static_cast<const char*>(map));
    return;
  }
  // More than 64 files mapped at once: this one has no message, only the signal.
}

void unguard(const void* map) {
  const std::lock_guard<std::mutex> lock(mappings_lock);
  for (Mapping& mapping : mappings) {
    if (mapping.begin.load() == map) mapping.begin.store(nullptr);
  }
}

/// Reads fd to its end; `expected`: its size, when known.
bool read_to_end(int fd, std::string& content, std::size_t expected = 0) {
  std::size_t done = 0;
  content.resize(std::max<std::size_t>(expected + 1, 1 << 16));
  while (true) {
    if (done == content.size()) content.resize(content.size() * 2);
    const ssize_t got = ::read(fd, content.data() + done, content.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      content.resize(done);
      return got == 0;
    }
    done += static_cast<std::size_t>(got);
  }
}

}  // namespace

std::shared_ptr<const FileBytes> FileBytes::open(const std::string& path, std::string& error) {
  std::shared_ptr<FileBytes> bytes(new FileBytes());
  if (path == "-") {
    if (!read_to_end(0, bytes->copy_)) {
      error = std::string("cannot read standard input: ") + std::strerror(errno);
      return nullptr;
    }
    return bytes;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = "cannot open the file";
    return nullptr;
  }
  struct stat info {};
  if (::fstat(fd, &info) == 0 && S_ISDIR(info.st_mode)) {
    ::close(fd);
    error = "is a folder; name the files in it (" + path + "/*.txt)";
    return nullptr;
  }
  if (S_ISREG(info.st_mode) && static_cast<std::size_t>(info.st_size) > read_limit) {
    // Mapped, not read ahead yet: a reader checks what it can (a pack's size in its
    // header) before it reads every byte (read_ahead).
    const auto size = static_cast<std::size_t>(info.st_size);
    void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (map != MAP_FAILED) {
      ::close(fd);
      bytes->map_ = map;
      bytes->size_ = size;
      guard(map, size, path);
      return bytes;
    }
  }
  const bool read = read_to_end(fd, bytes->copy_, S_ISREG(info.st_mode) ? static_cast<std::size_t>(info.st_size) : 0);
  ::close(fd);
  if (!read) {
    error = std::string("cannot read the file: ") + std::strerror(errno);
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
