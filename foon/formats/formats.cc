#include "foon/formats/formats.h"

#include <algorithm>
#include <filesystem>

#include "foon/formats/pack/pack.h"
#include "foon/util/file_bytes.h"
#include "foon/util/text_util.h"

namespace foon {

const std::vector<FormatInfo>& formats() {
  static const std::vector<FormatInfo> table = {
      {Format::idless, "idless", ".txt", true},          {Format::lab, "lab", ".txt", false},
      {Format::assignment, "assignment", ".txt", false}, {Format::json, "json", ".json", true},
      {Format::json_lab, "json-lab", ".json", false},    {Format::dot, "dot", ".dot", true},
      {Format::pack, "pack", ".foonpack", true},         {Format::clips, "clips", ".csv", true},
  };
  return table;
}

const FormatInfo& format_info(Format format) {
  for (const auto& info : formats()) {
    if (info.format == format) return info;
  }
  return formats().front();
}

std::optional<Format> parse_format(std::string_view name) {
  for (const auto& info : formats()) {
    if (name == info.name) return info.format;
  }
  return std::nullopt;
}

std::string format_name(Format format) {
  return format_info(format).name;
}

Format format_for_path(std::string_view path) {
  for (const auto& info : formats()) {
    const std::string_view extension = info.extension;
    if (info.picked_by_extension && info.format != Format::idless && path.size() >= extension.size() &&
        path.substr(path.size() - extension.size()) == extension) {
      return info.format;
    }
  }
  return Format::idless;
}

ReadResult read_file(const std::string& path, ObjectModel model, const ProgressReport& progress, Indexing indexing) {
  const std::string shown = path == "-" ? "<stdin>" : path;
  std::string error;
  const auto bytes = FileBytes::open(path, error);
  if (!bytes) {
    ReadResult failed{Foon(model), Format::idless, {}};
    failed.diagnostics.push_back({shown, 0, 0, Severity::error, error});
    return failed;
  }
  ReadResult read = [&] {
    if (is_pack(bytes->view())) return read_pack(bytes, shown, model, indexing);
    bytes->read_ahead();
    std::string_view text = bytes->view();
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    const auto first = trim(text);
    if (!first.empty() && (first.front() == '[' || first.front() == '{')) {
      return read_json(text, shown, model, indexing);
    }
    return read_text(text, shown, model, progress, indexing);
  }();
  // Truncated while mapped, under a program that survives it (file_bytes.h): what was
  // read is not the file, whatever the reader made of it.
  if (bytes->truncated()) {
    read = ReadResult{Foon(model), Format::idless, {}};
    read.diagnostics.push_back({shown, 0, 0, Severity::error, std::string(FileBytes::changed_while_read)});
  }
  return read;
}

ObjectModel own_object_model(const Foon& foon) {
  const auto lab_node = [&](const NodeRecord& node) {
    if (node.id != no_id || node.motion_flag >= 0 || node.marker != no_label) return true;
    const auto states = foon.states(node);
    return std::any_of(states.begin(), states.end(), [](const StateRecord& state) { return state.id != no_id; });
  };
  for (std::uint32_t node = 0; node < foon.node_count(); ++node) {
    if (lab_node(foon.node(node))) return ObjectModel::level3;
  }
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    const MotionRecord& motion = foon.motion(unit);
    if (motion.id != no_id || motion.time_count > 0 || motion.composite || motion.actor != no_label ||
        motion.success_rate != no_label) {
      return ObjectModel::level3;
    }
  }
  return ObjectModel::assignment;
}

ReadResult read_file_in_own_model(const std::string& path, const ProgressReport& progress) {
  // Read as the lab's first: a large pack is the lab's more often than the course's, and
  // its index is used as it lies when it is in level 3.
  ReadResult read = read_file(path, ObjectModel::level3, progress, Indexing::skip);
  const ObjectModel model = own_object_model(read.foon);
  // A pack's index in that model, if it has one, is read again from its file; standard
  // input or a FIFO can be read once only, and is indexed here instead.
  std::error_code error;
  if (model != read.foon.model() && read.format == Format::pack && path != "-" &&
      std::filesystem::is_regular_file(path, error)) {
    return read_file(path, model, progress);
  }
  read.foon.set_model(model);
  if (!read.foon.indexed()) read.foon.build_index();
  return read;
}

}  // namespace foon
