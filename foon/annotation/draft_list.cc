#include "foon/annotation/draft_list.h"

#include <algorithm>
#include <filesystem>

#include "foon/annotation/annotation.h"
#include "foon/util/file_bytes.h"

namespace foon::annotate {
namespace {

const char* kind_of(const std::filesystem::file_status& status) {
  if (std::filesystem::is_fifo(status)) return "is a FIFO";
  if (std::filesystem::is_directory(status)) return "is a folder";
  if (std::filesystem::is_socket(status)) return "is a socket";
  return "is a device";
}

/// A folder's *.yaml in name order, what is not a regular file passed over (a broken
/// symbolic link is kept: reading it says its error).
void add_folder(const std::string& folder, std::vector<std::string>& files, std::vector<Diagnostic>& diagnostics) {
  std::error_code error;
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    if (entry.path().extension() == ".yaml") found.push_back(entry.path().string());
  }
  std::sort(found.begin(), found.end());
  for (const auto& file : found) {
    std::error_code type_error;
    const auto status = std::filesystem::status(file, type_error);
    if (!std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) {
      files.push_back(file);
    } else {
      diagnostics.push_back(
          {file, 0, 0, Severity::warning, std::string(kind_of(status)) + ", not a regular file; passed over"});
    }
  }
}

}  // namespace

std::vector<std::string> drafts_among(const std::vector<std::string>& paths, std::vector<Diagnostic>& diagnostics) {
  std::vector<std::string> files;
  for (const auto& given : paths) {
    std::error_code error;
    if (std::filesystem::is_directory(given, error)) {
      add_folder(given, files, diagnostics);
    } else {
      files.push_back(given);
    }
  }
  std::vector<std::string> drafts;
  for (const auto& file : files) {
    std::string error;
    const auto text = FileBytes::open_regular(file, error, FileBytes::most_small);
    if (!text) {
      diagnostics.push_back({file, 0, 0, Severity::error, error});
      continue;
    }
    if (text->view().find("draft") == std::string_view::npos) continue;
    const auto result = read_annotation(text->view(), file);
    if (result.annotation && result.annotation->draft) drafts.push_back(file);
  }
  return drafts;
}

}  // namespace foon::annotate
