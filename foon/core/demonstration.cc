// A unit's sources read as demonstrations.

#include "foon/core/demonstration.h"

#include <algorithm>
#include <charconv>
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
  std::unordered_map<std::size_t, double> last_start;  // by video rank
  std::vector<SeenKey> keys;
  keys.reserve(units.size());
  for (std::size_t place = 0; place < units.size(); ++place) {
    const std::size_t unit = units[place];
    const auto sources = foon.sources(unit);
    const DemonstrationRecord seen =
        sources.empty() ? seen_at_times_of(foon.motion(unit)) : foon.demonstration(unit, 0);
    // A video not known: the file it was read from stands for it, as in demonstration_of.
    const LabelId video = seen.video != no_label || sources.empty() ? seen.video : sources[0].file;
    const std::size_t rank = video_rank.emplace(video, video_rank.size()).first->second;
    std::vector<std::string> fields;
    for (std::uint8_t t = 0; t < seen.time_count && t < 2; ++t) fields.emplace_back(foon.text(seen.times[t]));
    // A start not known is taken as the last one known before it in the same video.
    const auto start = times_of(fields).start_s;
    double& last = last_start.try_emplace(rank, 0.0).first->second;
    if (start) last = *start;
    keys.push_back({rank, last, place});
  }
  return keys;
}

std::vector<std::size_t> in_seen_order(const Foon& foon, std::vector<std::size_t> units) {
  const auto keys = seen_keys(foon, units);
  std::vector<std::size_t> order(units.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  for (auto& at : order) at = units[at];
  return order;
}

}  // namespace foon
