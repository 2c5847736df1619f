#include "foon/util/file_bytes.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <iterator>

namespace foon {

namespace {

/// Reads fd to its end.
bool read_to_end(int fd, std::string& content) {
  std::size_t done = 0;
  content.resize(1 << 16);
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
  if (S_ISREG(info.st_mode) && info.st_size > 0) {
    const auto size = static_cast<std::size_t>(info.st_size);
    // Populated at once: every byte is read (parsed, or checked and checksummed), and one
    // call costs less than a page fault every few pages.
    void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (map != MAP_FAILED) {
      ::madvise(map, size, MADV_SEQUENTIAL);
      ::close(fd);
      bytes->map_ = map;
      bytes->size_ = size;
      return bytes;
    }
  }
  const bool read = read_to_end(fd, bytes->copy_);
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

FileBytes::~FileBytes() {
  if (map_) ::munmap(map_, size_);
}

}  // namespace foon
