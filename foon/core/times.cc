// A motion's time fields as a start and an end.

#include "foon/core/times.h"

#include <cstdlib>

#include "foon/util/text_util.h"

namespace foon {

namespace {

bool all_digits(std::string_view text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
}

}  // namespace

std::optional<double> parse_time(std::string_view text) {
  std::string_view whole = text;
  double fraction = 0;
  if (const auto dot = text.find('.'); dot != std::string_view::npos) {
    const auto digits = text.substr(dot + 1);
    if (!all_digits(digits)) return std::nullopt;
    fraction = std::strtod(("0." + std::string(digits)).c_str(), nullptr);  // never throws: 1e-400 is 0
    whole = text.substr(0, dot);
  }
  const auto parts = split(whole, ':');
  for (const auto& part : parts) {
    if (!all_digits(part)) return std::nullopt;
  }
  // Seconds alone: at most 9 digits (31 years); more is not a time in a video.
  if (parts.size() == 1)
    return parts[0].size() <= 9 ? std::optional<double>(std::stod(parts[0]) + fraction) : std::nullopt;
  if (parts.size() == 2 && parts[0].size() <= 2 && parts[1].size() == 2 && std::stoi(parts[1]) < 60) {
    return std::stoi(parts[0]) * 60.0 + std::stoi(parts[1]) + fraction;
  }
  if (parts.size() == 3 && parts[1].size() == 2 && parts[2].size() == 2 && std::stoi(parts[1]) < 60 &&
      std::stoi(parts[2]) < 60 && parts[0].size() <= 3) {
    return std::stoi(parts[0]) * 3600.0 + std::stoi(parts[1]) * 60.0 + std::stoi(parts[2]) + fraction;
  }
  return std::nullopt;
}

bool is_assumed_time(std::string_view text) {
  return to_lower(trim(text)).rfind("assumed", 0) == 0;
}

Times times_of(const std::vector<std::string>& fields) {
  Times times;
  std::vector<std::string> parts;
  if (fields.size() == 2) {
    parts = fields;
  } else if (fields.size() == 1) {
    std::string inside = fields[0];
    if (!inside.empty() && inside.front() == '<') inside.erase(0, 1);
    if (!inside.empty() && inside.back() == '>') inside.pop_back();
    parts = split(inside, inside.find(',') != std::string::npos ? ',' : '-');
  }
  if (parts.size() == 1 && is_assumed_time(parts[0])) return times;
  if (parts.size() != 2) {
    times.valid = parts.empty();
    return times;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    if (is_assumed_time(parts[i])) continue;
    const auto seconds = parse_time(parts[i]);
    if (!seconds) {
      times.valid = false;
      break;
    }
    (i == 0 ? times.start : times.end) = parts[i];
    (i == 0 ? times.start_s : times.end_s) = seconds;
  }
  // "4:21:50" beside "4:24" is minutes, seconds and hundredths, not hours: read as a
  // time it would end before it starts.
  if (times.valid && times.start_s && times.end_s && *times.end_s < *times.start_s) times.valid = false;
  if (!times.valid) {  // nothing made up from fields that are not a start and an end
    times = Times{};
    times.valid = false;
  }
  return times;
}

}  // namespace foon
