// A unit's sources read as demonstrations.

#include "foon/core/demonstration.h"

#include <algorithm>
#include <charconv>
#include <optional>
#include <tuple>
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
  struct Seen {
    std::size_t rank;
    std::optional<double> start;
    LabelId file;
    std::uint64_t line;
  };
  std::unordered_map<LabelId, std::size_t> video_rank;
  std::vector<Seen> seen;
  seen.reserve(units.size());
  for (const std::size_t unit : units) {
    const auto sources = foon.sources(unit);
    const DemonstrationRecord first =
        sources.empty() ? seen_at_times_of(foon.motion(unit)) : foon.demonstration(unit, 0);
    // A video not known: the file it was read from stands for it, as in demonstration_of.
    const LabelId video = first.video != no_label || sources.empty() ? first.video : sources[0].file;
    std::vector<std::string> fields;
    for (std::uint8_t t = 0; t < first.time_count && t < 2; ++t) fields.emplace_back(foon.text(first.times[t]));
    seen.push_back({video_rank.emplace(video, video_rank.size()).first->second, times_of(fields).start_s,
                    sources.empty() ? no_label : sources[0].file, sources.empty() ? 0 : sources[0].line});
  }
  // A start not known is taken as the last one known before it in its video's file (not
  // in the list, whose order is a search's): so every method's tree is put in one order.
  std::vector<std::size_t> written(units.size());
  for (std::size_t i = 0; i < written.size(); ++i) written[i] = i;
  std::sort(written.begin(), written.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(seen[a].rank, seen[a].file, seen[a].line, a) <
           std::tie(seen[b].rank, seen[b].file, seen[b].line, b);
  });
  // The line breaks a tie only once the video has shown a time: a FOON that knows no
  // times (the course's) keeps the list's order.
  std::vector<SeenKey> keys(units.size());
  double last = 0;
  bool timed = false;
  for (std::size_t k = 0; k < written.size(); ++k) {
    const Seen& one = seen[written[k]];
    if (k == 0 || seen[written[k - 1]].rank != one.rank) {
      last = 0;
      timed = false;
    }
    if (one.start) {
      last = *one.start;
      timed = true;
    }
    keys[written[k]] = {one.rank, last, timed ? one.line : 0, written[k]};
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
