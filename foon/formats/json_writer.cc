#include <nlohmann/json.hpp>

#include "foon/core/identity.h"
#include "foon/formats/detail/demonstration_json.h"
#include "foon/formats/label_check.h"
#include "foon/formats/vocabulary.h"
#include "foon/formats/writers.h"
#include "foon/util/text_util.h"

namespace foon {

namespace {

using nlohmann::ordered_json;

/// Ids for the nodes that have none: FGA and FOON_view need one on every node.
struct IdSource {
  Vocabulary own;
  const Vocabulary* vocabulary;
  long of(VocabularyKind kind, const std::string& label) const { return written_id(*vocabulary, kind, label); }
};

// The object and motion of FGA's JSON (FOON_graph_analyser's _saveFOON_json, which the
// lab's viewer reads too): ids everywhere, ingredients per object, "0"/"1" and
// "True"/"False" as strings, times as start_time and end_time. What this toolchain keeps
// beyond it goes in keys those tools do not read, so that the file reads back as it was:
// each state's own ingredients, "id_assigned" and "in_motion_assigned" where the input had
// no id or motion flag, the time fields as written, the marker.
ordered_json object_json(const ObjectNode& node, const IdSource& ids) {
  ordered_json object;
  object["object_id"] = node.id ? *node.id : ids.of(VocabularyKind::object, node.label);
  object["object_label"] = node.label;
  ordered_json states = ordered_json::array();
  std::vector<std::string> ingredients;
  for (const auto& state : node.states) {
    ordered_json s;
    s["state_id"] = state.id ? *state.id : ids.of(VocabularyKind::state, state.label);
    s["state_label"] = state.label;
    if (state.related_object) s["relative_object"] = *state.related_object;
    if (state.ingredients) {
      s["ingredients"] = *state.ingredients;
      ingredients.insert(ingredients.end(), state.ingredients->begin(), state.ingredients->end());
    }
    states.push_back(std::move(s));
  }
  object["object_states"] = std::move(states);
  object["ingredients"] = ingredients;
  object["object_in_motion"] = node.motion_flag.value_or(0) == 1 ? "1" : "0";
  object["has_portions"] = "False";
  if (!node.marker.empty()) object["marker"] = node.marker;
  if (!node.id) object["id_assigned"] = true;
  if (!node.motion_flag) object["in_motion_assigned"] = true;
  return object;
}

ordered_json motion_json(const MotionNode& node, const IdSource& ids) {
  ordered_json motion;
  // FGA writes a composite unit's '*' as part of the label.
  const std::string label = node.label + (node.composite ? "*" : "");
  motion["motion_id"] = node.id ? *node.id : ids.of(VocabularyKind::motion, label);
  motion["motion_label"] = label;
  const auto [start, end] = motion_start_and_end(node);
  motion["start_time"] = start;
  motion["end_time"] = end;
  if (!node.actor.empty()) motion["robot_type"] = node.actor;
  if (!node.success_rate.empty()) motion["weight_success"] = node.success_rate;
  if (node.time_fields.size() != 2) motion["time_fields"] = node.time_fields;
  // A label that ends in '*' without being composite says so, or it would read as one.
  if (!node.composite && node.label.size() > 1 && node.label.back() == '*') motion["composite"] = false;
  if (!node.id) motion["id_assigned"] = true;
  return motion;
}

ordered_json side_json(const std::vector<ObjectNode>& nodes, const IdSource& ids) {
  ordered_json side = ordered_json::array();
  for (const auto& node : nodes) side.push_back(object_json(node, ids));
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

ordered_json unit_json(const FunctionalUnit& unit, const IdSource& ids) {
  ordered_json entry;
  entry["input_nodes"] = side_json(unit.inputs, ids);
  entry["motion_node"] = motion_json(unit.motion, ids);
  entry["output_nodes"] = side_json(unit.outputs, ids);
  if (!unit.comments_before.empty()) entry["comments_before"] = unit.comments_before;
  ordered_json sources = ordered_json::array();
  for (const auto& source : unit.sources) {
    sources.push_back({{"file", source.file}, {"line", source.line}, {"video", source.video}});
  }
  entry["sources"] = std::move(sources);
  entry["demonstrations"] = detail::demonstrations_json(unit);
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

void write_json(const Foon& foon, const WriteOptions& options, const Sink& sink) {
  check_labels(foon);
  IdSource ids;
  if (!options.vocabulary) assign_ids(foon, Format::json, ids.own);
  ids.vocabulary = options.vocabulary ? options.vocabulary : &ids.own;
  constexpr int indent = 2;
  std::string out = "{\n";
  const auto member = [&](const char* key, const ordered_json& value, bool last) {
    out += "  \"" + std::string(key) + "\": ";
    append_nested(out, value, indent, 1, false);
    out += last ? "\n" : ",\n";
  };
  out += "  \"functional_units\": [";
  for (std::size_t i = 0; i < foon.unit_count(); ++i) {
    out += i == 0 ? "\n" : ",\n";
    append_nested(out, unit_json(foon.unit(i), ids), indent, 2);
    if (out.size() >= chunk) {
      sink(out);
      out.clear();
    }
  }
  out += foon.unit_count() == 0 ? "]" : "\n  ]";
  // FGA's list of the videos, from the "# Source:" comments; the comments themselves too.
  std::vector<std::string> videos;
  for (const auto& comment : foon.header_comments) {
    const std::string_view text = trim(std::string_view(comment).substr(comment.empty() ? 0 : 1));
    if (text.rfind("Source:", 0) == 0) videos.emplace_back(trim(text.substr(7)));
  }
  out += ",\n";
  member("source", videos, foon.header_comments.empty() && foon.trailing_comments.empty());
  if (!foon.header_comments.empty()) member("header_comments", foon.header_comments, foon.trailing_comments.empty());
  if (!foon.trailing_comments.empty()) member("trailing_comments", foon.trailing_comments, true);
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

std::string write_json(const Foon& foon, const WriteOptions& options) {
  std::string out;
  write_json(foon, options, [&](std::string_view piece) { out += piece; });
  return out;
}

std::string write_json_lab(const Foon& foon) {
  std::string out;
  write_json_lab(foon, [&](std::string_view piece) { out += piece; });
  return out;
}

}  // namespace foon
