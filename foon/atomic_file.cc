#include "foon/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "foon/diagnostics.h"

namespace foon {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what, int error_number) {
  throw WriteError("cannot write " + path + ": " + what + ": " + std::strerror(error_number));
}

void write_all(int fd, const std::string& content, const std::string& path, const std::string& temporary) {
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      ::close(fd);
      ::unlink(temporary.c_str());
      fail(path, "write", saved);
    }
    written += static_cast<std::size_t>(n);
  }
}

/// The temporary file being written, for the signal handler: a tool stopped by Ctrl-C or
/// `kill` while writing removes it, as it does on any other failure. (SIGKILL cannot be
/// caught: then the temporary file stays, and the output is still untouched.)
char pending_temporary[4096] = "";
volatile std::sig_atomic_t has_pending_temporary = 0;

extern "C" void remove_temporary_and_stop(int signal_number) {
  if (has_pending_temporary) ::unlink(pending_temporary);  // async-signal-safe
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

/// Registers a temporary file for the handler while it exists.
class PendingTemporary {
 public:
  explicit PendingTemporary(const std::string& temporary) {
    static const bool installed = [] {
      for (const int signal_number : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(signal_number, remove_temporary_and_stop);
      return true;
    }();
    (void)installed;
    if (temporary.size() < sizeof pending_temporary) {
      std::memcpy(pending_temporary, temporary.c_str(), temporary.size() + 1);
      has_pending_temporary = 1;
    }
  }
  ~PendingTemporary() { has_pending_temporary = 0; }
  PendingTemporary(const PendingTemporary&) = delete;
  PendingTemporary& operator=(const PendingTemporary&) = delete;
};

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  if (path == "-") {
    std::cout << content;
    std::cout.flush();
    if (!std::cout) throw WriteError("cannot write to standard output");
    return;
  }
  std::string temporary = path + ".tmp.XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) fail(path, "cannot create a temporary file beside it", errno);
  const PendingTemporary pending(temporary);
  write_all(fd, content, path, temporary);
  if (::fsync(fd) != 0 || ::fchmod(fd, 0644) != 0) {
    const int saved = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    fail(path, "flush", saved);
  }
  if (::close(fd) != 0) {
    const int saved = errno;
    ::unlink(temporary.c_str());
    fail(path, "close", saved);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(temporary.c_str());
    fail(path, "rename", saved);
  }
}

void make_folders(const std::string& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw WriteError("cannot make the folder " + folder + ": " + error.message());
}

}  // namespace foon
