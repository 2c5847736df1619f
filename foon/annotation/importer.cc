#include "foon/annotation/importer.h"

#include <optional>
#include <set>

#include "foon/annotation/annotation.h"
#include "foon/core/times.h"
#include "foon/formats/label_check.h"
#include "foon/formats/yaml_writer.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

const std::set<std::string> relation_words = {"in",   "on",     "with", "under",     "attached to", "below",
                                              "over", "inside", "from", "on top of", "next to"};

void write_state(YamlWriter& yaml, const State& state) {
  if (state.ingredients) {
    const auto write_list = [&] {
      yaml.begin_list(/*flow=*/true);
      for (const auto& ingredient : *state.ingredients) yaml.text(ingredient);
      yaml.end_list();
    };
    yaml.begin_map(/*flow=*/true);
    yaml.text(state.label);
    // A relation with ingredients ("on {salt}") takes the long form; see annotation.h.
    if (relation_words.count(state.label)) {
      yaml.begin_map(/*flow=*/true);
      yaml.text("ingredients");
      write_list();
      yaml.end_map();
    } else {
      write_list();
    }
    yaml.end_map();
  } else if (state.related_object) {
    yaml.begin_map(/*flow=*/true);
    yaml.text(state.label);
    // "contains [x]" (one related object) takes the long form: the short form of contains is a list.
    if (state.label == "contains") {
      yaml.begin_map(/*flow=*/true);
      yaml.text("object");
      yaml.text(*state.related_object);
      yaml.end_map();
    } else {
      yaml.text(*state.related_object);
    }
    yaml.end_map();
  } else {
    yaml.text(state.label);
  }
}

void write_object(YamlWriter& yaml, const ObjectNode& object) {
  yaml.begin_map();
  yaml.text("object");
  yaml.text(object.label);
  for (const auto& [flag, set] : {std::pair{"in_motion", object.in_motion()}, std::pair{"goal", object.is_goal()}}) {
    if (!set) continue;
    yaml.text(flag);
    yaml.plain("true");
  }
  if (!object.states.empty()) {
    yaml.text("states");
    yaml.begin_list(/*flow=*/true);
    for (const auto& state : object.states) write_state(yaml, state);
    yaml.end_list();
  }
  yaml.end_map();
}

/// A comment line's text: without the '#' and the blanks around it.
std::string comment_text(const std::string& comment) {
  return std::string(trim(std::string_view(comment).substr(comment.empty() ? 0 : 1)));
}

void write_notes(YamlWriter& yaml, const std::vector<std::string>& notes) {
  if (notes.empty()) return;
  yaml.text("notes");
  yaml.begin_list();
  for (const auto& note : notes) yaml.text(note);
  yaml.end_list();
}

void write_video(YamlWriter& yaml, const Foon& subgraph, const std::string& video_id) {
  std::vector<std::string> sources, notes;
  std::string title;
  for (const auto& comment : subgraph.header_comments) {
    const std::string text = comment_text(comment);
    if (text.rfind("Source:", 0) == 0) {
      sources.emplace_back(trim(text.substr(7)));
    } else if (text.rfind("Title:", 0) == 0 && title.empty() && !trim(text.substr(6)).empty()) {
      title = trim(text.substr(6));
    } else if (!text.empty()) {
      notes.push_back(text);
    }
  }
  yaml.text("video");
  yaml.begin_map();
  yaml.text("id");
  yaml.text(video_id);
  if (!title.empty()) {
    yaml.text("title");
    yaml.text(title);
  }
  if (!sources.empty()) {
    yaml.text("source");
    if (sources.size() > 1) yaml.begin_list();
    for (const auto& source : sources) yaml.text(source);
    if (sources.size() > 1) yaml.end_list();
  }
  write_notes(yaml, notes);
  yaml.end_map();
}

}  // namespace

std::string to_annotation_yaml(const Foon& subgraph, const std::string& video_id, const std::string& file,
                               std::vector<Diagnostic>& diagnostics) {
  check_labels(subgraph);
  check_composite_markers(subgraph, "an annotation");
  YamlWriter yaml;
  yaml.begin_map();
  write_video(yaml, subgraph, video_id);
  yaml.text("units");
  yaml.begin_list();
  for (const auto& unit : subgraph.all_units()) {
    yaml.begin_map();
    yaml.text("motion");
    yaml.text(unit.motion.label + (unit.motion.composite ? "*" : ""));
    const Times times = times_of(unit.motion.time_fields);
    if (times.start) {
      yaml.text("start");
      yaml.text(*times.start);
    }
    if (times.end) {
      yaml.text("end");
      yaml.text(*times.end);
    }
    if (!unit.motion.actor.empty()) {
      yaml.text("actor");
      yaml.text(unit.motion.actor);
    }
    if (!unit.motion.success_rate.empty()) {
      yaml.text("success_rate");
      yaml.plain(unit.motion.success_rate);
    }
    std::vector<std::string> notes;
    for (const auto& comment : unit.comments_before) {
      if (const std::string text = comment_text(comment); !text.empty()) notes.push_back(text);
    }
    if (!times.valid) {
      const std::string written = join(unit.motion.time_fields, " ");
      notes.push_back("time as written: " + written);
      const std::size_t line = unit.sources.empty() ? 0 : unit.sources.front().line;
      diagnostics.push_back({file, unit.motion.line ? unit.motion.line : line, 0, Severity::warning,
                             "the time '" + written +
                                 "' is not an annotation time (or ends before it starts); it is kept in the "
                                 "unit's notes"});
    }
    write_notes(yaml, notes);
    for (const auto& [side, objects] : {std::pair{"inputs", &unit.inputs}, std::pair{"outputs", &unit.outputs}}) {
      yaml.text(side);
      yaml.begin_list(/*flow=*/objects->empty());
      for (const auto& object : *objects) write_object(yaml, object);
      yaml.end_list();
      if (objects->empty()) {
        diagnostics.push_back({file, unit.motion.line, 0, Severity::warning,
                               std::string("this unit has no ") + side + "; an annotation needs at least one"});
      }
    }
    yaml.end_map();
  }
  yaml.end_list();
  yaml.end_map();
  // The editor's modeline and where it came from: comments, before the document.
  return "# yaml-language-server: $schema=../schemas/annotation.schema.json\n# Imported from " +
         yaml_comment_text(file) + " by foon-annotate --import.\n" + yaml.finish();
}

}  // namespace foon::annotate
