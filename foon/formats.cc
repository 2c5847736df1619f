#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "foon/formats.h"
#include "foon/text_util.h"

namespace foon {

std::optional<Format> parse_format(std::string_view name) {
  if (name == "lab") return Format::lab;
  if (name == "idless") return Format::idless;
  if (name == "assignment") return Format::assignment;
  if (name == "json") return Format::json;
  if (name == "json-lab") return Format::json_lab;
  if (name == "dot") return Format::dot;
  return std::nullopt;
}

std::string format_name(Format format) {
  switch (format) {
    case Format::lab: return "lab";
    case Format::idless: return "idless";
    case Format::assignment: return "assignment";
    case Format::json: return "json";
    case Format::json_lab: return "json-lab";
    case Format::dot: return "dot";
  }
  return "idless";
}

ReadResult read_file(const std::string& path, ObjectModel model) {
  std::string content;
  const std::string shown = path == "-" ? "<stdin>" : path;
  if (path == "-") {
    content.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  } else if (std::filesystem::is_directory(path)) {
    ReadResult failed{Foon(model), Format::idless, {}};
    failed.diagnostics.push_back({shown, 0, 0, Severity::error, "is a folder; name the files in it (" + shown + "/*.txt)"});
    return failed;
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      ReadResult failed{Foon(model), Format::idless, {}};
      failed.diagnostics.push_back({shown, 0, 0, Severity::error, "cannot open the file"});
      return failed;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    content = std::move(buffer).str();
  }
  std::string_view text = content;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const auto first = trim(text);
  if (!first.empty() && (first.front() == '[' || first.front() == '{')) {
    return read_json(text, shown, model);
  }
  return read_text(text, shown, model);
}

}  // namespace foon
