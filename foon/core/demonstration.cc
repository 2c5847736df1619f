// A unit's sources read as demonstrations.

#include "foon/core/demonstration.h"

#include <charconv>
#include <limits>
#include <unordered_map>

#include "foon/core/foon.h"
#include "foon/core/times.h"
#include "foon/util/text_util.h"

namespace foon {

std::string Demonstration::at() const {
  return line == 0 ? file : file + ":" + std::to_string(line);
}

std::pair<std::string, std::size_t> file_and_line_of(const std::string& at) {
  const auto colon = at.rfind(':');
  const std::string digits = colon == std::string::npos ? "" : at.substr(colon + 1);
  const bool has_line =
      !digits.empty() && digits.size() < 10 && digits.find_first_not_of("0123456789") == std::string::npos;
  if (!has_line) return {at, 0};
  return {at.substr(0, colon), std::stoul(digits)};
}

Demonstration demonstration_of(const Provenance& source) {
  Demonstration seen;
  seen.video = source.video_source.empty() ? source.file : source.video_source;
  seen.video_known = !source.video_source.empty();
  seen.video_id = source.video;
  seen.file = source.file;
  seen.line = source.line;
  seen.time_fields = source.time_fields;
  const Times times = times_of(source.time_fields);
  seen.start = times.start;
  seen.end = times.end;
  seen.start_s = times.start_s;
  seen.end_s = times.end_s;
  seen.times_valid = times.valid;
  return seen;
}

std::vector<Demonstration> demonstrations_of(const FunctionalUnit& unit) {
  std::vector<Demonstration> seen;
  seen.reserve(unit.sources.size());
  for (const auto& source : unit.sources) seen.push_back(demonstration_of(source));
  return seen;
}

std::string_view video_source_of(const std::vector<std::string>& header_comments) {
  constexpr std::string_view tag = "# Source:";
  std::string_view video;
  std::size_t count = 0;
  for (const std::string& line : header_comments) {
    if (std::string_view(line).substr(0, tag.size()) != tag) continue;
    // "# Source:\tURL", and sometimes more fields after another tab: the URL is the first.
    video = trim(std::string_view(line).substr(tag.size()));
    video = trim(video.substr(0, video.find('\t')));
    ++count;
  }
  return count == 1 ? video : std::string_view();
}

std::string seconds_text(double seconds) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, seconds).ptr;  // the shortest that reads back
  return {text, end};
}

std::string time_span_text(const Demonstration& demonstration) {
  if (!demonstration.start && !demonstration.end) return "?";
  return demonstration.start.value_or("?") + "\u2013" + demonstration.end.value_or("?");
}

std::vector<SeenKey> seen_keys(const Foon& foon, const std::vector<std::size_t>& units) {
  std::unordered_map<LabelId, std::size_t> video_rank;
  std::vector<SeenKey> keys;
  keys.reserve(units.size());
  for (std::size_t place = 0; place < units.size(); ++place) {
    const std::size_t unit = units[place];
    const DemonstrationRecord seen =
        foon.sources(unit).empty() ? seen_at_times_of(foon.motion(unit)) : foon.demonstration(unit, 0);
    const std::size_t rank = video_rank.emplace(seen.video, video_rank.size()).first->second;
    std::vector<std::string> fields;
    for (std::uint8_t t = 0; t < seen.time_count && t < 2; ++t) fields.emplace_back(foon.text(seen.times[t]));
    const auto start = times_of(fields).start_s;
    keys.push_back({rank, start.value_or(std::numeric_limits<double>::infinity()), place});
  }
  return keys;
}

}  // namespace foon
