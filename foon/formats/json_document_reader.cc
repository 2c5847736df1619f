// This library's JSON shape, {"functional_units": [...]}: each unit, its objects and
// motion, and the demonstrations that say where and when it was seen.

#include <tuple>

#include "foon/core/demonstration.h"
#include "foon/core/times.h"
#include "foon/formats/detail/json_reader.h"
#include "foon/formats/label_rule.h"
#include "foon/util/text_util.h"

namespace foon::detail {

void JsonReader::read_document(const json& document) {
  check_keys(document, "", {"functional_units", "source", "header_comments", "trailing_comments"});
  result_.foon.header_comments = strings_at(document, "header_comments", "", true);
  // FGA lists the videos in "source"; this toolchain keeps them as "# Source:" comments.
  if (!document.contains("header_comments")) {
    for (const auto& video : strings_at(document, "source", "", false)) {
      result_.foon.header_comments.push_back("# Source:\t" + std::string(trim(video)));
    }
  }
  result_.foon.trailing_comments = strings_at(document, "trailing_comments", "", true);
  const auto& units = document["functional_units"];
  if (!units.is_array()) {
    error("/functional_units", "\"functional_units\" must be a list");
    return;
  }
  for (std::size_t i = 0; i < units.size(); ++i) {
    const std::string pointer = "/functional_units/" + std::to_string(i);
    if (!require_object(units[i], pointer, "a functional unit")) continue;
    read_unit(units[i], pointer);
  }
}

void JsonReader::read_unit(const json& entry, const std::string& pointer) {
  check_keys(entry, pointer,
             {"input_nodes", "motion_node", "output_nodes", "sources", "demonstrations", "comments_before"});
  FunctionalUnit unit;
  bool ok = read_side(entry, "input_nodes", pointer, unit.inputs, &JsonReader::read_object);
  ok = read_side(entry, "output_nodes", pointer, unit.outputs, &JsonReader::read_object) && ok;
  if (!entry.contains("motion_node")) {
    error(pointer, "missing \"motion_node\"");
    ok = false;
  } else if (auto motion = read_motion(entry["motion_node"], pointer + "/motion_node")) {
    unit.motion = std::move(*motion);
  } else {
    ok = false;
  }
  unit.comments_before = strings_at(entry, "comments_before", pointer, true);
  if (entry.contains("sources") && entry["sources"].is_array()) {
    for (std::size_t i = 0; i < entry["sources"].size(); ++i) {
      const auto& source = entry["sources"][i];
      const std::string at = pointer + "/sources/" + std::to_string(i);
      if (!require_object(source, at, "a source")) continue;
      Provenance provenance;
      provenance.file = string_at(source, "file", at, false).value_or("");
      provenance.line = static_cast<std::size_t>(id_at(source, "line", at).value_or(0));
      provenance.video = string_at(source, "video", at, false).value_or("");
      unit.sources.push_back(std::move(provenance));
    }
  }
  if (entry.contains("demonstrations")) {
    ok = read_demonstrations(entry["demonstrations"], pointer + "/demonstrations", unit) && ok;
  }
  // A unit that names no source (or was built with none) is read where it stands.
  if (!entry.contains("demonstrations") || unit.sources.empty()) {
    if (unit.sources.empty()) unit.sources.push_back({file_, locator_->find(pointer).line, video_});
    seen_at_own_times(unit);
  }
  if (ok) result_.foon.add_unit(unit);
}

void JsonReader::seen_at_own_times(FunctionalUnit& unit) {
  unit.sources.front().video_source = video_source_of(result_.foon.header_comments);
  unit.sources.front().time_fields = unit.motion.time_fields;
}

bool JsonReader::read_demonstrations(const json& list, const std::string& pointer, FunctionalUnit& unit) {
  if (!list.is_array()) {
    error(pointer, "\"demonstrations\" must be a list");
    return false;
  }
  const bool sources_given = !unit.sources.empty();
  const auto count = [](std::size_t n, const char* what) { return counted(n, what); };
  if (sources_given && list.size() != unit.sources.size()) {
    error(pointer, "the unit has " + count(unit.sources.size(), "source") + " and " +
                       count(list.size(), "demonstration") + ": there is one demonstration a source");
    return false;
  }
  bool ok = true;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = pointer + "/" + std::to_string(i);
    if (!require_object(list[i], at, "a demonstration")) {
      ok = false;
      continue;
    }
    const json& seen = list[i];
    check_keys(seen, at, {"video", "video_id", "start", "end", "start_s", "end_s", "at", "time_fields"});
    if (!sources_given) unit.sources.push_back(source_from_demonstration(seen, at));
    if (i >= unit.sources.size()) continue;
    Provenance& source = unit.sources[i];
    // The writer names the file read when no video is known: read back, that is no video.
    source.video_source = string_at(seen, "video", at, false).value_or("");
    if (source.video_source == source.file) source.video_source.clear();
    if (seen.contains("time_fields")) {
      source.time_fields = strings_at(seen, "time_fields", at);
      if (source.time_fields.size() > 2) {
        error(at + "/time_fields", "a demonstration has at most two time fields");
        ok = false;
      }
      continue;
    }
    const auto start = time_at(seen, "start", at), end = time_at(seen, "end", at);
    if (start || end) source.time_fields = {start.value_or("Assumed"), end.value_or("Assumed")};
  }
  return ok;
}

Provenance JsonReader::source_from_demonstration(const json& seen, const std::string& pointer) {
  Provenance source{file_, locator_->find(pointer).line, video_};
  if (const auto id = string_at(seen, "video_id", pointer, false)) source.video = *id;
  if (const auto written = string_at(seen, "at", pointer, false)) {
    std::tie(source.file, source.line) = file_and_line_of(*written);
  }
  return source;
}

std::optional<std::string> JsonReader::time_at(const json& seen, const char* key, const std::string& pointer) {
  auto time = string_at(seen, key, pointer, false);
  if (time && !parse_time(*time)) {
    error(pointer + "/" + key, "\"" + *time + "\" is not a time: write m:ss, mm:ss, h:mm:ss or seconds, or null");
    return std::nullopt;
  }
  return time;
}

std::optional<ObjectNode> JsonReader::read_object(const json& value, const std::string& pointer) {
  auto head = read_node_head<ObjectNode>(value, pointer, "an object node",
                                         {"object_id", "object_label", "object_in_motion", "marker", "object_states",
                                          "ingredients", "has_portions", "id_assigned", "in_motion_assigned"},
                                         "object_label", "object_id");
  if (!head) return std::nullopt;
  ObjectNode object = std::move(*head);
  if (value.contains("object_in_motion")) {  // FGA writes "0" and "1", strings
    const auto& flag = value["object_in_motion"];
    const bool number = flag.is_number_integer() && (flag.get<long>() == 0 || flag.get<long>() == 1);
    const bool text = flag.is_string() && (flag.get<std::string>() == "0" || flag.get<std::string>() == "1");
    if (!number && !text) {
      error(pointer + "/object_in_motion", "\"object_in_motion\" must be 0 or 1 (or \"0\" or \"1\")");
      return std::nullopt;
    }
    object.motion_flag = number ? static_cast<int>(flag.get<long>()) : flag.get<std::string>()[0] - '0';
  }
  if (value.contains("has_portions")) {  // FGA's; "False" everywhere in its data, and not kept
    const auto& portions = value["has_portions"];
    const bool no = portions == json(false) || portions == json("False") || portions == json("false");
    const bool yes = portions == json(true) || portions == json("True") || portions == json("true");
    if (!no && !yes) {
      error(pointer + "/has_portions", "\"has_portions\" must be \"True\" or \"False\"");
      return std::nullopt;
    }
    if (yes) warn(pointer + "/has_portions", "\"has_portions\": this toolchain does not keep portions");
  }
  object.marker = string_at(value, "marker", pointer, false).value_or("");
  if (value.contains("object_states")) {
    const auto& states = value["object_states"];
    if (!states.is_array()) {
      error(pointer + "/object_states", "\"object_states\" must be a list");
      return std::nullopt;
    }
    for (std::size_t i = 0; i < states.size(); ++i) {
      const std::string at = pointer + "/object_states/" + std::to_string(i);
      if (!require_object(states[i], at, "a state")) return std::nullopt;
      check_keys(states[i], at, {"state_id", "state_label", "relative_object", "ingredients"});
      State state;
      state.line = locator_->find(at).line;
      const auto state_label = label_at(states[i], "state_label", at);
      if (!state_label) return std::nullopt;
      state.label = *state_label;
      state.id = id_at(states[i], "state_id", at);
      state.related_object = string_at(states[i], "relative_object", at, false);
      if (state.related_object && trim(*state.related_object).empty()) {
        warn(at + "/relative_object", "empty related object is not kept");
        state.related_object.reset();
      }
      if (states[i].contains("ingredients")) state.ingredients = ingredients_at(states[i], at);
      object.states.push_back(std::move(state));
    }
  }
  // FGA and FOON_API write an object's ingredients beside its states (this toolchain
  // writes each state's own as well, and then they are the ones read).
  const bool per_state = std::any_of(object.states.begin(), object.states.end(),
                                     [](const State& state) { return state.ingredients.has_value(); });
  if (value.contains("ingredients") && !per_state) attach_ingredients(object, ingredients_at(value, pointer));
  if (flag_at(value, "id_assigned", pointer)) {  // the input had no ids: ours were made up
    object.id.reset();
    for (auto& state : object.states) state.id.reset();
  }
  if (flag_at(value, "in_motion_assigned", pointer)) object.motion_flag.reset();
  return object;
}

std::optional<MotionNode> JsonReader::read_motion(const json& value, const std::string& pointer) {
  auto head =
      read_node_head<MotionNode>(value, pointer, "\"motion_node\"",
                                 {"motion_id", "motion_label", "composite", "time_fields", "start_time", "end_time",
                                  "actor", "success_rate", "robot_type", "weight_success", "id_assigned"},
                                 "motion_label", "motion_id");
  if (!head) return std::nullopt;
  MotionNode motion = std::move(*head);
  // FGA writes a composite unit's '*' as part of the label, as FOON text does.
  const bool starred = motion.label.size() > 1 && motion.label.back() == '*';
  motion.composite = value.contains("composite") ? flag_at(value, "composite", pointer) : starred;
  if (motion.composite && starred) motion.label.pop_back();
  if (flag_at(value, "id_assigned", pointer)) motion.id.reset();
  if (value.contains("time_fields")) {
    motion.time_fields = strings_at(value, "time_fields", pointer);
    if (motion.time_fields.size() > 2) {
      error(pointer + "/time_fields", "a motion has at most two time fields (a start and an end)");
      return std::nullopt;
    }
  } else {
    const auto start = string_at(value, "start_time", pointer, false);
    const auto end = string_at(value, "end_time", pointer, false);
    if (start || end) motion.time_fields = {start.value_or("Assumed"), end.value_or("Assumed")};
  }
  // FGA's weighted FOON names them robot_type and weight_success.
  motion.actor = string_at(value, value.contains("robot_type") ? "robot_type" : "actor", pointer, false).value_or("");
  for (const char* key : {"weight_success", "success_rate"}) {
    if (!value.contains(key)) continue;
    const auto& rate = value[key];
    if (rate.is_number()) {
      motion.success_rate = rate.dump();
    } else if (rate.is_string()) {
      motion.success_rate = rate.get<std::string>();
    } else {
      error(pointer + "/" + key, std::string("\"") + key + "\" must be a number");
      return std::nullopt;
    }
    break;
  }
  return motion;
}

bool JsonReader::read_side(const json& entry, const char* key, const std::string& pointer,
                           std::vector<ObjectNode>& side, ObjectReader read_one) {
  if (!entry.contains(key)) {
    error(pointer, std::string("missing \"") + key + "\"");
    return false;
  }
  const auto& list = entry[key];
  if (!list.is_array()) {
    error(pointer + "/" + key, std::string("\"") + key + "\" must be a list of objects");
    return false;
  }
  if (list.empty()) {
    report(pointer + "/" + key, Severity::warning,
           std::string("functional unit has no ") + (std::string_view(key) == "input_nodes" ? "input" : "output") +
               " object");
  }
  bool ok = true;
  for (std::size_t i = 0; i < list.size(); ++i) {
    auto object = (this->*read_one)(list[i], pointer + "/" + key + "/" + std::to_string(i));
    if (object) {
      side.push_back(std::move(*object));
    } else {
      ok = false;
    }
  }
  return ok;
}

}  // namespace foon::detail
