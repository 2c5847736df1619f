#include <nlohmann/json.hpp>

#include "foon/identity.h"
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

}  // namespace

std::string write_json(const Foon& foon) {
  ordered_json document;
  if (!foon.header_comments.empty()) document["header_comments"] = foon.header_comments;
  ordered_json units = ordered_json::array();
  for (const auto& unit : foon.units()) {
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
    units.push_back(std::move(entry));
  }
  document["functional_units"] = std::move(units);
  if (!foon.trailing_comments.empty()) document["trailing_comments"] = foon.trailing_comments;
  return document.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

std::string write_json_lab(const Foon& foon) {
  ordered_json units = ordered_json::array();
  for (const auto& unit : foon.units()) {
    ordered_json entry;
    entry["input_nodes"] = ordered_json::array();
    for (const auto& input : unit.inputs) entry["input_nodes"].push_back(assignment_json(input));
    entry["motion_node"] = unit.motion.label;
    entry["output_nodes"] = ordered_json::array();
    for (const auto& output : unit.outputs) entry["output_nodes"].push_back(assignment_json(output));
    units.push_back(std::move(entry));
  }
  return units.dump(4, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace foon
