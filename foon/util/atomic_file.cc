#include "foon/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "foon/util/diagnostics.h"

namespace foon {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what, int error_number) {
  throw WriteError("cannot write " + path + ": " + what + ": " + std::strerror(error_number));
}

/// The temporary files being written, for the signal handler: a tool stopped by Ctrl-C
/// or `kill` while writing removes them, as it does on any other failure. (SIGKILL cannot
/// be caught: then a temporary file stays, and the output is still untouched.)
constexpr std::size_t max_pending = 256;
char pending_temporary[max_pending][4096] = {};
volatile std::sig_atomic_t pending_in_use[max_pending] = {};

extern "C" void remove_temporary_and_stop(int signal_number) {
  for (std::size_t i = 0; i < max_pending; ++i) {
    if (pending_in_use[i]) ::unlink(pending_temporary[i]);  // async-signal-safe
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

/// Registers a temporary file for the handler; the slot, or max_pending when none is free.
std::size_t register_temporary(const std::string& temporary) {
  static const bool installed = [] {
    for (const int signal_number : {SIGINT, SIGTERM, SIGHUP, SIGQUIT})
      std::signal(signal_number, remove_temporary_and_stop);
    return true;
  }();
  (void)installed;
  if (temporary.size() >= sizeof pending_temporary[0]) return max_pending;
  for (std::size_t i = 0; i < max_pending; ++i) {
    if (pending_in_use[i]) continue;
    std::memcpy(pending_temporary[i], temporary.c_str(), temporary.size() + 1);
    pending_in_use[i] = 1;
    return i;
  }
  return max_pending;
}

void unregister_temporary(std::size_t slot) {
  if (slot < max_pending) pending_in_use[slot] = 0;
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_ == "-") return;
  temporary_ = path_ + ".tmp.XXXXXX";
  fd_ = ::mkstemp(temporary_.data());
  if (fd_ < 0) fail(path_, "cannot create a temporary file beside it", errno);
  pending_ = register_temporary(temporary_);
}

AtomicFile::~AtomicFile() {
  if (!done_) abandon();
}

void AtomicFile::abandon() {
  done_ = true;
  if (path_ == "-") return;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(temporary_.c_str());
  unregister_temporary(pending_);
  pending_ = max_pending;
}

void AtomicFile::write(std::string_view bytes) {
  if (path_ == "-") {
    std::cout << bytes;
    if (!std::cout) throw WriteError("cannot write to standard output");
    return;
  }
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      abandon();
      fail(path_, "write", saved);
    }
    written += static_cast<std::size_t>(n);
  }
}

void AtomicFile::close(bool sync) {
  if (path_ == "-") {
    std::cout.flush();
    if (!std::cout) throw WriteError("cannot write to standard output");
    return;
  }
  if ((sync && ::fsync(fd_) != 0) || ::fchmod(fd_, 0644) != 0) {
    const int saved = errno;
    abandon();
    fail(path_, "flush", saved);
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int saved = errno;
    abandon();
    fail(path_, "close", saved);
  }
}

void AtomicFile::rename() {
  done_ = true;
  if (path_ == "-") return;
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const int saved = errno;
    ::unlink(temporary_.c_str());
    unregister_temporary(pending_);
    pending_ = max_pending;
    fail(path_, "rename", saved);
  }
  unregister_temporary(pending_);
  pending_ = max_pending;
}

void AtomicFile::commit(bool sync) {
  close(sync);
  rename();
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  file.write(content);
  file.commit();
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& all) {
  // In groups, so that the signal handler knows every temporary file that exists.
  if (all.size() > max_pending / 2) {
    for (std::size_t begin = 0; begin < all.size(); begin += max_pending / 2) {
      const auto end = all.begin() + static_cast<std::ptrdiff_t>(std::min(all.size(), begin + max_pending / 2));
      write_files_atomically({all.begin() + static_cast<std::ptrdiff_t>(begin), end});
    }
    return;
  }
  const auto& files = all;
  std::vector<std::unique_ptr<AtomicFile>> open;
  for (const auto& [path, content] : files) {
    open.push_back(std::make_unique<AtomicFile>(path));
    open.back()->write(content);
    open.back()->close(false);
  }
  if (!open.empty() && files.front().first != "-") {
    // One sync for the set: syncfs on the file system of the first file (all of them
    // are written into one folder by the tools), else a sync of everything.
    const std::string& first = files.front().first;
    const std::string folder = first.find('/') == std::string::npos ? "." : first.substr(0, first.rfind('/') + 1);
    const int fd = ::open(folder.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::syncfs(fd) != 0) ::sync();
    if (fd >= 0) ::close(fd);
  }
  for (auto& file : open) file->rename();
}

void make_folders(const std::string& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw WriteError("cannot make the folder " + folder + ": " + error.message());
}

}  // namespace foon
