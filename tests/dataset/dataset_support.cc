#include "dataset_support.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace foon::testing {

std::string data_dir() {
  return std::filesystem::is_directory(FOON_DATA_DIR) ? std::string(FOON_DATA_DIR) : std::string();
}

bool dataset_required() {
  const char* required = std::getenv("FOON_REQUIRE_DATASET");
  return required != nullptr && std::string(required) == "1";
}

std::vector<std::string> files_in(const std::string& folder, const std::string& extension) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(data_dir() + "/" + folder)) {
    const std::string path = entry.path().string();
    if (entry.is_regular_file() && path.ends_with(extension)) files.push_back(path);
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string test_data(const std::string& name) {
  return std::string(FOON_TEST_DATA_DIR) + "/" + name;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace foon::testing
