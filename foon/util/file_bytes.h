#pragma once
/// The bytes of an input file: a regular file is mapped into memory (no copy; a pack file
/// is then used in place), anything else (standard input, a pipe) is read to its end.

#include <memory>
#include <string>
#include <string_view>

namespace foon {

class FileBytes {
 public:
  /// The file's bytes, or null with the reason in error. "-" is standard input.
  static std::shared_ptr<const FileBytes> open(const std::string& path, std::string& error);
  /// Bytes already in memory (a test's, a fuzzer's).
  static std::shared_ptr<const FileBytes> from_string(std::string bytes);
  ~FileBytes();
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;

  std::string_view view() const { return map_ ? std::string_view(static_cast<const char*>(map_), size_) : copy_; }

 private:
  FileBytes() = default;
  void* map_ = nullptr;
  std::size_t size_ = 0;
  std::string copy_;
};

}  // namespace foon
