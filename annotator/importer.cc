#include "annotator/importer.h"

#include <optional>
#include <set>
#include <sstream>

#include "annotator/annotation.h"
#include "foon/label_check.h"
#include "foon/text_util.h"
#include "foon/yaml_scalar.h"

namespace foon::annotate {

namespace {

struct Times {
  std::string start, end;  ///< empty: assumed
  bool valid = true;
};

bool is_assumed(const std::string& text) {
  return to_lower(trim(text)).rfind("assumed", 0) == 0;
}

/// The start and end of a motion's time fields, as written.
Times times_of(const MotionNode& motion) {
  Times times;
  std::vector<std::string> parts;
  if (motion.time_fields.size() == 2) {
    parts = motion.time_fields;
  } else if (motion.time_fields.size() == 1) {
    std::string inside = motion.time_fields[0];
    if (!inside.empty() && inside.front() == '<') inside.erase(0, 1);
    if (!inside.empty() && inside.back() == '>') inside.pop_back();
    parts = split(inside, inside.find(',') != std::string::npos ? ',' : '-');
  }
  if (parts.size() == 1 && is_assumed(parts[0])) return times;
  if (parts.size() != 2) {
    times.valid = parts.empty();
    return times;
  }
  const std::pair<std::string*, std::string*> fields[] = {{&parts[0], &times.start}, {&parts[1], &times.end}};
  std::optional<double> seconds[2];
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& [part, into] = fields[i];
    if (is_assumed(*part)) continue;
    seconds[i] = parse_time(*part);
    if (!seconds[i]) times.valid = false;
    *into = *part;
  }
  // "4:21:50" beside "4:24" is minutes, seconds and hundredths, not hours: an annotation
  // would read it as ending before it starts.
  if (seconds[0] && seconds[1] && *seconds[1] < *seconds[0]) times.valid = false;
  return times;
}

const std::set<std::string> relation_words = {"in",   "on",     "with", "under",     "attached to", "below",
                                              "over", "inside", "from", "on top of", "next to"};

std::string state_yaml(const State& state) {
  if (state.ingredients) {
    std::vector<std::string> items;
    for (const auto& ingredient : *state.ingredients) items.push_back(yaml_scalar(ingredient));
    const std::string list = "[" + join(items, ", ") + "]";
    // A relation with ingredients ("on {salt}") takes the long form; see annotation.h.
    if (relation_words.count(state.label)) return "{" + yaml_scalar(state.label) + ": {ingredients: " + list + "}}";
    return "{" + yaml_scalar(state.label) + ": " + list + "}";
  }
  if (state.related_object) {
    // "contains [x]" (one related object) takes the long form: the short form of contains is a list.
    if (state.label == "contains") return "{contains: {object: " + yaml_scalar(*state.related_object) + "}}";
    return "{" + yaml_scalar(state.label) + ": " + yaml_scalar(*state.related_object) + "}";
  }
  return yaml_scalar(state.label);
}

void write_object(std::ostringstream& out, const ObjectNode& object) {
  out << "      - object: " << yaml_scalar(object.label) << "\n";
  if (object.in_motion()) out << "        in_motion: true\n";
  if (object.is_goal()) out << "        goal: true\n";
  if (!object.states.empty()) {
    std::vector<std::string> states;
    for (const auto& state : object.states) states.push_back(state_yaml(state));
    out << "        states: [" << join(states, ", ") << "]\n";
  }
}

}  // namespace

std::string to_annotation_yaml(const Foon& subgraph, const std::string& video_id, const std::string& file,
                               std::vector<Diagnostic>& diagnostics) {
  check_labels(subgraph);
  check_composite_markers(subgraph, "an annotation");
  std::ostringstream out;
  out << "# yaml-language-server: $schema=../schemas/annotation.schema.json\n"
      << "# Imported from " << file << " by foon-annotate --import.\n";
  std::vector<std::string> sources, other_comments;
  for (const auto& comment : subgraph.header_comments) {
    const std::string text(trim(std::string_view(comment).substr(1)));
    if (text.rfind("Source:", 0) == 0) {
      sources.push_back(std::string(trim(text.substr(7))));
    } else if (!text.empty()) {
      other_comments.push_back(text);
    }
  }
  for (const auto& comment : other_comments) out << "# " << comment << "\n";
  out << "video:\n  id: " << yaml_scalar(video_id) << "\n";
  if (sources.size() == 1) out << "  source: " << yaml_scalar(sources[0]) << "\n";
  if (sources.size() > 1) {
    out << "  source:\n";
    for (const auto& source : sources) out << "    - " << yaml_scalar(source) << "\n";
  }
  out << "units:\n";
  for (const auto& unit : subgraph.all_units()) {
    const Times times = times_of(unit.motion);
    if (!times.valid) {
      std::string written = join(unit.motion.time_fields, " ");
      out << "  # time as written: " << written << "\n";
      const std::size_t line = unit.sources.empty() ? 0 : unit.sources.front().line;
      diagnostics.push_back({file, unit.motion.line ? unit.motion.line : line, 0, Severity::warning,
                             "the time '" + written +
                                 "' is not an annotation time (or ends before it starts); "
                                 "it is kept in a comment"});
    }
    out << "  - motion: " << yaml_scalar(unit.motion.label + (unit.motion.composite ? "*" : "")) << "\n";
    if (times.valid && !times.start.empty()) out << "    start: \"" << times.start << "\"\n";
    if (times.valid && !times.end.empty()) out << "    end: \"" << times.end << "\"\n";
    if (!unit.motion.actor.empty()) out << "    actor: " << yaml_scalar(unit.motion.actor) << "\n";
    if (!unit.motion.success_rate.empty()) out << "    success_rate: " << unit.motion.success_rate << "\n";
    for (const auto& [side, objects] : {std::pair{"inputs", &unit.inputs}, std::pair{"outputs", &unit.outputs}}) {
      if (objects->empty()) {
        out << "    " << side << ": []\n";
        diagnostics.push_back({file, unit.motion.line, 0, Severity::warning,
                               std::string("this unit has no ") + side + "; an annotation needs at least one"});
        continue;
      }
      out << "    " << side << ":\n";
      for (const auto& object : *objects) write_object(out, object);
    }
  }
  return out.str();
}

}  // namespace foon::annotate
