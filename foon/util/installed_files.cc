#include "foon/util/installed_files.h"

#include <filesystem>

namespace foon {

std::optional<std::string> installed_file(const std::string& relative) {
  std::error_code error;
  const auto program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return std::nullopt;
  const auto file = program.parent_path().parent_path() / "share" / "foon" / relative;
  if (!std::filesystem::is_regular_file(file, error)) return std::nullopt;
  return file.lexically_normal().string();
}

}  // namespace foon
