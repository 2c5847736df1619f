#pragma once
/// The JSON of a unit's demonstrations, one shape for the FOON's JSON (json_writer.cc,
/// read back by json_reader.cc) and a task tree's (foon-retrieve --format json):
/// [{"video", "video_id", "start", "end", "start_s", "end_s", "at"}], null for a time not
/// known, and "time_fields" as written when they do not read as a start and an end.

#include <nlohmann/json.hpp>

#include "foon/core/demonstration.h"

namespace foon::detail {

inline nlohmann::ordered_json demonstration_json(const Demonstration& seen) {
  using nlohmann::ordered_json;
  const auto text = [](const std::optional<std::string>& t) { return t ? ordered_json(*t) : ordered_json(nullptr); };
  const auto number = [](const std::optional<double>& n) { return n ? ordered_json(*n) : ordered_json(nullptr); };
  ordered_json entry = {{"video", seen.video},   {"video_id", seen.video_id},       {"start", text(seen.start)},
                        {"end", text(seen.end)}, {"start_s", number(seen.start_s)}, {"end_s", number(seen.end_s)},
                        {"at", seen.at()}};
  if (!seen.times_valid) entry["time_fields"] = seen.time_fields;
  return entry;
}

inline nlohmann::ordered_json demonstrations_json(const FunctionalUnit& unit) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& seen : demonstrations_of(unit)) list.push_back(demonstration_json(seen));
  return list;
}

}  // namespace foon::detail
