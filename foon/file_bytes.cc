#include "foon/file_bytes.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <iterator>
#include <memory>
#include <vector>

namespace foon {

namespace {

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

std::shared_ptr<const FileBytes> FileBytes::open(const std::string& path, std::string& error, std::size_t limit) {
  std::shared_ptr<FileBytes> bytes(new FileBytes());
  const std::size_t read_limit = std::min(limit, most_read);
  if (path == "-") {
    const Read read = read_to_end(0, bytes->copy_, read_limit);
    if (read != Read::whole) {
      error = read == Read::too_large ? "standard input " + too_large(read_limit)
                                      : std::string("cannot read standard input: ") + std::strerror(errno);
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
    // A folder of FOONs is a merge's likely mistake; of anything else, just a mistake.
    error = limit == no_limit ? "is a folder; name the files in it (" + path + "/*.txt)" : "is a folder, not a file";
    return nullptr;
  }
  if (S_ISREG(info.st_mode) && static_cast<std::size_t>(info.st_size) > limit) {
    ::close(fd);
    error = "the file " + too_large(limit);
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
  const Read read = read_to_end(fd, bytes->copy_, read_limit);
  const int saved = errno;
  ::close(fd);
  if (read != Read::whole) {
    error = read == Read::too_large ? "the file " + too_large(read_limit)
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

FileBytes::~FileBytes() {
  if (map_) ::munmap(map_, size_);
}

}  // namespace foon
