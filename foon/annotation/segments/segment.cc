// Which reader a segments file needs, and what its parts share.

#include "foon/annotation/segments/segment.h"

#include "foon/annotation/segments/segment_readers.h"
#include "foon/formats/yaml_writer.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

std::string excerpt(std::string_view text) {
  constexpr std::size_t longest = 80;
  if (text.size() <= longest) return yaml_comment_text(std::string(text));
  // Cut before a character, not inside one: a UTF-8 continuation byte is 10xxxxxx.
  std::size_t cut = longest;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return yaml_comment_text(std::string(text.substr(0, cut))) + "...";
}

bool is_plain_video_id(std::string_view id) {
  return !id.empty() && id.size() <= 200 &&
         id.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") ==
             std::string_view::npos;
}

std::string video_id_of_source(std::string_view source) {
  source = trim(source);
  // A URL's query or fragment is no part of its file's name.
  source = source.substr(0, source.find_first_of("?#"));
  const auto slash = source.find_last_of("/\\");
  std::string_view name = slash == std::string_view::npos ? source : source.substr(slash + 1);
  if (const auto dot = name.rfind('.'); dot != std::string_view::npos && dot > 0) name = name.substr(0, dot);
  return is_plain_video_id(name) ? std::string(name) : std::string();
}

std::string seconds_text_of_milliseconds(long long milliseconds) {
  std::string text = std::to_string(milliseconds / 1000);
  const long long rest = milliseconds % 1000;
  if (rest != 0) {
    std::string fraction = std::to_string(rest + 1000).substr(1);  // three digits
    while (fraction.back() == '0') fraction.pop_back();
    text += "." + fraction;
  }
  return text;
}

SegmentsRead read_segments(std::string_view text, const std::string& file, const SegmentOptions& options) {
  std::size_t first = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  while (first < text.size() &&
         (text[first] == ' ' || text[first] == '\n' || text[first] == '\r' || text[first] == '\t')) {
    ++first;
  }
  if (first < text.size() && text[first] == '{') return read_via_project(text, file);
  // The first line: EPIC-KITCHENS' header names its columns; ELAN's rows hold times.
  const std::string_view rest = text.substr(first);
  const std::string_view line = rest.substr(0, rest.find('\n'));
  if (line.find("video_id") != std::string_view::npos && line.find(',') != std::string_view::npos) {
    return read_epic_csv(text, file);
  }
  // ELAN's header lines ("#..." media lines, a line of column names) come before its rows.
  std::size_t at = first;
  for (int lines = 0; at < text.size() && lines < 20; ++lines) {
    const std::size_t end = text.find('\n', at);
    const std::string_view row = text.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at);
    if (looks_like_elan_row(row)) return read_elan_text(text, file, options);
    if (end == std::string_view::npos) break;
    at = end + 1;
  }
  SegmentsRead unknown;
  unknown.diagnostics.push_back(
      {file, 1, 1, Severity::error,
       "not a segments file foon-annotate reads: an EPIC-KITCHENS CSV (a header naming video_id, "
       "start_timestamp, stop_timestamp), an ELAN tab-delimited export (rows of times and a text) or a VIA 3 "
       "project (JSON)"});
  return unknown;
}

}  // namespace foon::annotate
