#include "foon/formats/formats.h"

#include "foon/formats/pack/pack.h"
#include "foon/util/file_bytes.h"
#include "foon/util/text_util.h"

namespace foon {

std::optional<Format> parse_format(std::string_view name) {
  if (name == "lab") return Format::lab;
  if (name == "idless") return Format::idless;
  if (name == "assignment") return Format::assignment;
  if (name == "json") return Format::json;
  if (name == "json-lab") return Format::json_lab;
  if (name == "dot") return Format::dot;
  if (name == "pack") return Format::pack;
  return std::nullopt;
}

std::string format_name(Format format) {
  switch (format) {
    case Format::lab:
      return "lab";
    case Format::idless:
      return "idless";
    case Format::assignment:
      return "assignment";
    case Format::json:
      return "json";
    case Format::json_lab:
      return "json-lab";
    case Format::dot:
      return "dot";
    case Format::pack:
      return "pack";
  }
  return "idless";
}

ReadResult read_file(const std::string& path, ObjectModel model, const ProgressReport& progress) {
  const std::string shown = path == "-" ? "<stdin>" : path;
  std::string error;
  const auto bytes = FileBytes::open(path, error);
  if (!bytes) {
    ReadResult failed{Foon(model), Format::idless, {}};
    failed.diagnostics.push_back({shown, 0, 0, Severity::error, error});
    return failed;
  }
  if (is_pack(bytes->view())) return read_pack(bytes, shown, model);
  bytes->read_ahead();
  std::string_view text = bytes->view();
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const auto first = trim(text);
  if (!first.empty() && (first.front() == '[' || first.front() == '{')) {
    return read_json(text, shown, model);
  }
  return read_text(text, shown, model, progress);
}

}  // namespace foon
