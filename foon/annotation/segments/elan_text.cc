// ELAN's tab-delimited text export: one annotation a row.

#include <cmath>

#include "foon/annotation/segments/segment_readers.h"
#include "foon/core/times.h"
#include "foon/formats/label_rule.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

/// ELAN writes a time in up to three forms, always in this order: hh:mm:ss.ms
/// (00:01:02.370), ss.msec (62.37, with a '.' always: Java's Double.toString), msec (62370).
enum class TimeForm { none, clock, seconds, milliseconds };

TimeForm form_of(std::string_view field) {
  if (field.empty()) return TimeForm::none;
  if (field.find(':') != std::string_view::npos) return parse_time(field) ? TimeForm::clock : TimeForm::none;
  if (field.find_first_not_of("0123456789") == std::string_view::npos) {
    return field.size() <= 12 ? TimeForm::milliseconds : TimeForm::none;
  }
  const auto dot = field.find('.');
  if (dot != std::string_view::npos && dot > 0 && dot + 1 < field.size() &&
      field.find_first_not_of("0123456789.") == std::string_view::npos &&
      field.find('.', dot + 1) == std::string_view::npos && dot <= 9) {
    return TimeForm::seconds;
  }
  return TimeForm::none;
}

long long milliseconds_of(std::string_view field, TimeForm form) {
  if (form == TimeForm::milliseconds) return std::stoll(std::string(field));
  return std::llround(*parse_time(field) * 1000.0);
}

std::vector<std::string_view> fields_of(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::vector<std::string_view> fields;
  std::size_t at = 0;
  while (true) {
    const std::size_t tab = line.find('\t', at);
    fields.push_back(trim(line.substr(at, tab == std::string_view::npos ? std::string_view::npos : tab - at)));
    if (tab == std::string_view::npos) break;
    at = tab + 1;
  }
  return fields;
}

/// A row's times: its begin and end, each in the forms written.
struct RowTimes {
  std::string_view begin, end;  ///< in the first form written (the clock's, if it is there)
  TimeForm form = TimeForm::none;
  long long begin_ms = 0, end_ms = 0;
  std::size_t first = 0;  ///< the field the times start at
};

/// The times of a row: the fields before its last, in groups (begin, end, and maybe the
/// duration), each group the same forms in ELAN's order, each group's forms one time.
std::optional<RowTimes> row_times(const std::vector<std::string_view>& fields) {
  if (fields.size() < 3) return std::nullopt;
  const std::size_t last = fields.size() - 1;
  std::size_t run = last;
  while (run > 0 && form_of(fields[run - 1]) != TimeForm::none) --run;
  // A tier named "1" reads as a time: try the run from each of its fields.
  for (std::size_t start = run; start + 2 <= last; ++start) {
    std::vector<TimeForm> forms;
    for (std::size_t i = start; i < last; ++i) forms.push_back(form_of(fields[i]));
    std::size_t group = 1;
    while (group < forms.size() && forms[group] > forms[group - 1]) ++group;
    const std::size_t count = forms.size();
    if (count != 2 * group && count != 3 * group) continue;
    bool same_forms = true;
    for (std::size_t i = group; i < count && same_forms; ++i) same_forms = forms[i] == forms[i % group];
    if (!same_forms) continue;
    std::vector<long long> values;
    for (std::size_t i = 0; i < count; ++i) values.push_back(milliseconds_of(fields[start + i], forms[i]));
    bool consistent = true;
    for (std::size_t g = 0; g < count / group && consistent; ++g) {
      for (std::size_t i = 1; i < group && consistent; ++i) {
        consistent = std::llabs(values[g * group + i] - values[g * group]) <= 1;
      }
    }
    if (!consistent) continue;
    RowTimes times;
    times.first = start;
    times.form = forms[0];
    times.begin = fields[start];
    times.end = fields[start + group];
    times.begin_ms = values[0];
    times.end_ms = values[group];
    if (count == 3 * group && std::llabs(values[2 * group] - (times.end_ms - times.begin_ms)) > 1) continue;
    return times;
  }
  return std::nullopt;
}

/// A header line naming a file: "#P01_01.eaf", and the media line "#file:///P01_01.MP4 --
/// offset: 0", each maybe in quotes. The file or URL, or "" for another line.
std::string named_file(std::string_view line) {
  line = trim(line);
  if (line.size() >= 2 && line.front() == '"' && line.back() == '"') line = line.substr(1, line.size() - 2);
  if (line.empty() || line.front() != '#') return {};
  line.remove_prefix(1);
  if (const auto offset = line.find(" -- offset:"); offset != std::string_view::npos) line = line.substr(0, offset);
  return std::string(trim(line));
}

}  // namespace

bool looks_like_elan_row(std::string_view line) {
  return line.find('\t') != std::string_view::npos && row_times(fields_of(line)).has_value();
}

SegmentsRead read_elan_text(std::string_view text, const std::string& file, const SegmentOptions& options) {
  SegmentsRead result;
  result.format = "ELAN tab-delimited text";
  const auto error = [&](std::size_t line, std::size_t column, std::string message) {
    result.diagnostics.push_back({file, line, column, Severity::error, std::move(message)});
  };
  std::string video = options.source.empty() ? "" : video_id_of_source(options.source);
  if (!options.source.empty()) {
    if (video.empty()) {
      error(0, 0,
            "--source '" + excerpt(options.source) +
                "' names no video id (its file name, without the extension, may hold only letters, digits, "
                "'-' and '_')");
      return result;
    }
    result.video_sources[video] = options.source;
  }
  bool rows_begun = false;
  std::size_t line_number = 0;
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t end = text.find('\n', at);
    std::string_view line = text.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at);
    at = end == std::string_view::npos ? text.size() + 1 : end + 1;
    ++line_number;
    if (line_number == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    if (trim(line).empty()) continue;
    if (const std::string named = named_file(line); !named.empty()) {
      // The media file (or, in an export of several, each one's transcription) names the
      // video of the rows after it, unless --source named it.
      if (options.source.empty()) {
        video = video_id_of_source(named);
        if (video.empty()) {
          error(line_number, 1,
                "the media file '" + excerpt(named) +
                    "' names no video id (its name may hold only letters, digits, '-' and '_'): give --source");
        } else {
          result.video_sources[video] = named;
        }
      }
      continue;
    }
    const auto fields = fields_of(line);
    const auto times = row_times(fields);
    if (!times) {
      // Lines of column names may come before the rows; after them, a line must be a row.
      if (rows_begun) error(line_number, 1, "this line is no row of an ELAN export: a tier, times, then a text");
      continue;
    }
    rows_begun = true;
    if (video.empty()) {
      error(line_number, 1, "the ELAN export names no media file: give --source with the video's file or URL");
      return result;
    }
    Segment segment;
    segment.video = video;
    segment.line = line_number;
    segment.order = result.segments.size();
    if (times->form == TimeForm::milliseconds) {
      segment.start = seconds_text_of_milliseconds(times->begin_ms);
      segment.end = seconds_text_of_milliseconds(times->end_ms);
    } else {
      segment.start = std::string(times->begin);
      segment.end = std::string(times->end);
    }
    segment.start_s = static_cast<double>(times->begin_ms) / 1000.0;
    segment.end_s = static_cast<double>(times->end_ms) / 1000.0;
    if (times->end_ms < times->begin_ms) {
      error(line_number, 1, "this segment ends (" + segment.end + ") before it starts (" + segment.start + ")");
      continue;
    }
    const std::string_view annotation = fields.back();
    if (annotation.empty()) {
      error(line_number, 1, "this row has no text: no segment says what it is");
      continue;
    }
    if (annotation.size() > 65536) {
      error(line_number, 1, "a text of more than 65536 bytes, which no segment holds");
      continue;
    }
    if (const auto fault = field_fault(annotation)) {
      error(line_number, 1, "the text '" + excerpt(annotation) + "' " + *fault);
      continue;
    }
    segment.narration = std::string(annotation);
    result.segments.push_back(std::move(segment));
  }
  if (result.segments.empty() && result.diagnostics.empty()) error(1, 1, "the ELAN export holds no row");
  return result;
}

}  // namespace foon::annotate
