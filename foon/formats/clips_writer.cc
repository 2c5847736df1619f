// The clips of a FOON: every demonstration of every unit as a row of CSV (RFC 4180), the
// table a learner from demonstration starts from.

#include <string>

#include "foon/core/demonstration.h"
#include "foon/formats/writers.h"
#include "foon/util/text_util.h"

namespace foon {

namespace {

/// A field as RFC 4180 writes it: quoted, its quotes doubled, when it holds a comma, a
/// quote or a line break (a label may hold commas and quotes; a file name, anything). For
/// a spreadsheet, a ' before a cell that would be read as a formula (OWASP's list).
std::string csv_field(std::string_view bytes, bool spreadsheet_safe) {
  std::string text(bytes);
  if (spreadsheet_safe && !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos) {
    text.insert(0, 1, '\'');
  }
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string objects_text(const std::vector<ObjectNode>& objects) {
  std::vector<std::string> described;
  described.reserve(objects.size());
  for (const auto& object : objects) described.push_back(describe(object));
  return join(described, "; ");
}

void append_row(std::string& out, const std::vector<std::string>& fields, bool spreadsheet_safe) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += csv_field(fields[i], spreadsheet_safe);
  }
  out += "\r\n";
}

std::string optional_text(const std::optional<std::string>& text) {
  return text.value_or("");
}

std::string optional_seconds(const std::optional<double>& seconds) {
  return seconds ? seconds_text(*seconds) : "";
}

}  // namespace

std::string write_clips(const Foon& foon, const std::vector<std::size_t>& units, std::string_view numbered,
                        bool spreadsheet_safe) {
  std::string out;
  append_row(out,
             {std::string(numbered), "motion", "inputs", "outputs", "video", "video_id", "start", "end", "start_s",
              "end_s", "at"},
             spreadsheet_safe);
  for (std::size_t n = 0; n < units.size(); ++n) {
    const FunctionalUnit unit = foon.unit(units[n]);
    const std::string number = std::to_string(n + 1), inputs = objects_text(unit.inputs),
                      outputs = objects_text(unit.outputs);
    for (const Demonstration& seen : demonstrations_of(unit)) {
      append_row(out,
                 {number, unit.motion.label, inputs, outputs, seen.video, seen.video_id, optional_text(seen.start),
                  optional_text(seen.end), optional_seconds(seen.start_s), optional_seconds(seen.end_s), seen.at()},
                 spreadsheet_safe);
    }
  }
  return out;
}

void write_clips(const Foon& foon, const Sink& sink, bool spreadsheet_safe) {
  std::vector<std::size_t> every_unit(foon.unit_count());
  for (std::size_t unit = 0; unit < every_unit.size(); ++unit) every_unit[unit] = unit;
  sink(write_clips(foon, every_unit, "unit", spreadsheet_safe));
}

}  // namespace foon
