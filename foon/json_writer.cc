#include <nlohmann/json.hpp>

#include "foon/identity.h"
#include "foon/label_check.h"
#include "foon/writers.h"

namespace foon {

namespace {

using nlohmann::ordered_json;

ordered_json object_json(const ObjectNode& node) {
  ordered_json object;
  if (node.id) object["object_id"] = *node.id;
  object["object_label"] = node.label;
  if (node.motion_flag) object["object_in_motion"] = *node.motion_flag;
  if (!node.marker.empty()) object["marker"] = node.marker;
  ordered_json states = ordered_json::array();
  for (const auto& state : node.states) {
    ordered_json s;
    if (state.id) s["state_id"] = *state.id;
    s["state_label"] = state.label;
    if (state.related_object) s["relative_object"] = *state.related_object;
    if (state.ingredients) s["ingredients"] = *state.ingredients;
    states.push_back(std::move(s));
  }
  object["object_states"] = std::move(states);
  return object;
}

ordered_json motion_json(const MotionNode& node) {
  ordered_json motion;
  if (node.id) motion["motion_id"] = *node.id;
  motion["motion_label"] = node.label;
  if (node.composite) motion["composite"] = true;
  if (!node.time_fields.empty()) motion["time_fields"] = node.time_fields;
  if (!node.actor.empty()) motion["actor"] = node.actor;
  if (!node.success_rate.empty()) motion["success_rate"] = node.success_rate;
  return motion;
}

ordered_json side_json(const std::vector<ObjectNode>& nodes) {
  ordered_json side = ordered_json::array();
  for (const auto& node : nodes) side.push_back(object_json(node));
  return side;
}

ordered_json assignment_json(const ObjectNode& node) {
  const auto object = to_assignment_object(node);
  ordered_json entry;
  entry["label"] = object.label;
  entry["states"] = object.states;
  entry["ingredients"] = object.ingredients;
  entry["container"] = object.container ? ordered_json(*object.container) : ordered_json(nullptr);
  return entry;
}

/// The dump of a value that stands `depth` levels down in a document dumped with this
/// indent: what a whole-document dump would write there (strings in a dump never hold a
/// raw newline, so every line break is a line of the dump).
/// (The first line's margin is left out when the caller wrote a key there.)
void append_nested(std::string& out, const ordered_json& value, int indent, int depth, bool first_margin = true) {
  const std::string dumped = value.dump(indent, ' ', false, ordered_json::error_handler_t::replace);
  const std::string margin(static_cast<std::size_t>(indent * depth), ' ');
  if (first_margin) out += margin;
  for (const char c : dumped) {
    out += c;
    if (c == '\n') out += margin;
  }
}

ordered_json unit_json(const FunctionalUnit& unit) {
  ordered_json entry;
  if (!unit.comments_before.empty()) entry["comments_before"] = unit.comments_before;
  entry["input_nodes"] = side_json(unit.inputs);
  entry["motion_node"] = motion_json(unit.motion);
  entry["output_nodes"] = side_json(unit.outputs);
  ordered_json sources = ordered_json::array();
  for (const auto& source : unit.sources) {
    sources.push_back({{"file", source.file}, {"line", source.line}, {"video", source.video}});
  }
  entry["sources"] = std::move(sources);
  return entry;
}

ordered_json lab_unit_json(const FunctionalUnit& unit) {
  ordered_json entry;
  entry["input_nodes"] = ordered_json::array();
  for (const auto& input : unit.inputs) entry["input_nodes"].push_back(assignment_json(input));
  entry["motion_node"] = unit.motion.label;
  entry["output_nodes"] = ordered_json::array();
  for (const auto& output : unit.outputs) entry["output_nodes"].push_back(assignment_json(output));
  return entry;
}

}  // namespace

constexpr std::size_t chunk = 1 << 20;  // bytes sent to the sink at a time

// Both writers dump one unit at a time, as a whole-document dump would lay it out: a
// document of 10^6 units held as one JSON value would take several GiB.

void write_json(const Foon& foon, const Sink& sink) {
  check_labels(foon);
  constexpr int indent = 2;
  std::string out = "{\n";
  const auto member = [&](const char* key, const ordered_json& value, bool last) {
    out += "  \"" + std::string(key) + "\": ";
    append_nested(out, value, indent, 1, false);
    out += last ? "\n" : ",\n";
  };
  if (!foon.header_comments.empty()) member("header_comments", foon.header_comments, false);
  out += "  \"functional_units\": [";
  for (std::size_t i = 0; i < foon.unit_count(); ++i) {
    out += i == 0 ? "\n" : ",\n";
    append_nested(out, unit_json(foon.unit(i)), indent, 2);
    if (out.size() >= chunk) {
      sink(out);
      out.clear();
    }
  }
  out += foon.unit_count() == 0 ? "]" : "\n  ]";
  if (!foon.trailing_comments.empty()) {
    out += ",\n";
    member("trailing_comments", foon.trailing_comments, true);
  } else {
    out += "\n";
  }
  out += "}\n";
  sink(out);
}

void write_json_lab(const Foon& foon, const Sink& sink) {
  check_labels(foon);
  constexpr int indent = 4;
  if (foon.unit_count() == 0) return sink("[]\n");
  std::string out = "[";
  for (std::size_t i = 0; i < foon.unit_count(); ++i) {
    out += i == 0 ? "\n" : ",\n";
    append_nested(out, lab_unit_json(foon.unit(i)), indent, 1);
    if (out.size() >= chunk) {
      sink(out);
      out.clear();
    }
  }
  out += "\n]\n";
  sink(out);
}

std::string write_json(const Foon& foon) {
  std::string out;
  write_json(foon, [&](std::string_view piece) { out += piece; });
  return out;
}

std::string write_json_lab(const Foon& foon) {
  std::string out;
  write_json_lab(foon, [&](std::string_view piece) { out += piece; });
  return out;
}

}  // namespace foon
