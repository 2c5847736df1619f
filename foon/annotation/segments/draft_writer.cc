// The drafts of a run: the segments of each video in time order, written as annotations.

#include <algorithm>

#include "foon/annotation/segments/detail/draft_unit.h"
#include "foon/annotation/segments/drafts.h"
#include "foon/formats/yaml_writer.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

using detail::DraftObject;
using detail::DraftState;
using detail::DraftUnit;

void write_state(YamlWriter& yaml, const DraftState& state) {
  if (state.object.empty() && state.contents.empty()) {
    yaml.text(state.word);
    return;
  }
  yaml.begin_map(/*flow=*/true);
  yaml.text(state.word);
  if (!state.contents.empty()) {
    yaml.begin_list(/*flow=*/true);
    for (const auto& content : state.contents) yaml.text(content);
    yaml.end_list();
  } else {
    yaml.text(state.object);
  }
  yaml.end_map();
}

void write_objects(YamlWriter& yaml, const char* side, const std::vector<DraftObject>& objects) {
  yaml.text(side);
  yaml.begin_list();
  for (const auto& object : objects) {
    yaml.begin_map();
    yaml.text("object");
    yaml.text(object.label);
    if (object.in_motion) {
      yaml.text("in_motion");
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
  yaml.end_list();
}

void write_unit(YamlWriter& yaml, const DraftUnit& unit) {
  yaml.begin_map();
  yaml.text("motion");
  yaml.text(unit.motion);
  yaml.text("start");
  yaml.text(unit.start);
  yaml.text("end");
  yaml.text(unit.end);
  if (!unit.note.empty()) {
    yaml.text("notes");
    yaml.text(unit.note);
  }
  if (!unit.todo.empty()) {
    yaml.text("todo");
    yaml.begin_list(/*flow=*/true);
    for (const auto& item : unit.todo) yaml.text(item);
    yaml.end_list();
  }
  write_objects(yaml, "inputs", unit.inputs);
  write_objects(yaml, "outputs", unit.outputs);
  yaml.end_map();
}

/// A file's name as a note or a comment may hold it: its last part, every character no
/// FOON field may hold shown as '?'.
std::string shown_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return yaml_comment_text(slash == std::string::npos ? path : path.substr(slash + 1));
}

struct VideoSegments {
  std::vector<DraftUnit> units;
  std::vector<std::string> files;  ///< the files its segments came from
  std::size_t segments = 0;
  std::string source;
};

Draft write_draft(const std::string& video, VideoSegments& segments, const DraftOptions& options) {
  // In time order; among equal starts, in the order of the files and their rows.
  std::stable_sort(segments.units.begin(), segments.units.end(), [](const DraftUnit& a, const DraftUnit& b) {
    return std::tie(a.start_s, a.file, a.order) < std::tie(b.start_s, b.file, b.order);
  });
  Draft draft;
  draft.video = video;
  draft.units = segments.units.size();
  YamlWriter yaml;
  yaml.begin_map();
  yaml.text("video");
  yaml.begin_map();
  yaml.text("id");
  yaml.text(video);
  yaml.text("draft");
  yaml.plain("true");
  if (!segments.source.empty()) {
    yaml.text("source");
    yaml.text(segments.source);
  }
  yaml.text("notes");
  yaml.text("made from " + std::to_string(segments.segments) + (segments.segments == 1 ? " segment" : " segments") +
            " of " + join(segments.files, ", ") + " by foon-annotate --segments");
  yaml.end_map();
  yaml.text("units");
  yaml.begin_list();
  for (const auto& unit : segments.units) {
    if (!unit.todo.empty()) ++draft.to_complete;
    write_unit(yaml, unit);
  }
  yaml.end_list();
  yaml.end_map();
  draft.text = "# yaml-language-server: $schema=" + yaml_comment_text(options.schema) +
               "\n# A draft: each unit is a segment, its motion and objects from the verbs and nouns maps. Complete "
               "what each\n# unit's todo names and remove the todo; then remove 'draft: true'. foon-annotate --check "
               "says what is left.\n" +
               yaml.finish();
  return draft;
}

std::string counted(std::size_t count, const char* one, const char* many) {
  return std::to_string(count) + " " + (count == 1 ? one : many);
}

std::string words_list(const std::vector<UnknownWord>& words) {
  std::vector<std::string> parts;
  parts.reserve(words.size());
  for (const auto& word : words) {
    parts.push_back("'" + yaml_comment_text(word.word) + "'" +
                    (word.uses > 1 ? " (" + std::to_string(word.uses) + ")" : ""));
  }
  return join(parts, ", ");
}

}  // namespace

DraftsMade make_drafts(const std::vector<SegmentsFile>& files, const SegmentMaps& maps, const DraftOptions& options) {
  DraftsMade made;
  std::map<std::string, VideoSegments> videos;
  for (std::size_t f = 0; f < files.size(); ++f) {
    const SegmentsRead& read = *files[f].read;
    const std::string name = shown_name(files[f].name);
    for (const auto& segment : read.segments) {
      ++made.segments;
      VideoSegments& video = videos[segment.video];
      ++video.segments;
      if (video.files.empty() || video.files.back() != name) video.files.push_back(name);
      if (video.source.empty()) {
        if (const auto source = read.video_sources.find(segment.video); source != read.video_sources.end()) {
          video.source = source->second;
        }
      }
      if (auto unit = detail::draft_unit(segment, read.release, maps, made)) {
        unit->file = f;
        video.units.push_back(std::move(*unit));
      }
    }
  }
  for (auto& [video, segments] : videos) {
    if (segments.units.empty()) {
      made.videos_all_skipped.push_back(video);
      continue;
    }
    made.units += segments.units.size();
    made.drafts.push_back(write_draft(video, segments, options));
  }
  return made;
}

std::vector<std::string> drafts_report(const DraftsMade& made) {
  std::vector<std::string> lines;
  std::size_t to_complete = 0;
  for (const auto& draft : made.drafts) to_complete += draft.to_complete;
  lines.push_back(counted(made.drafts.size(), "draft", "drafts") + " of " + counted(made.units, "unit", "units") +
                  " from " + counted(made.segments, "segment", "segments") + "; " +
                  counted(to_complete, "unit", "units") + " to complete");
  if (made.skipped_total > 0) {
    std::vector<std::pair<std::string, std::size_t>> skipped(made.skipped.begin(), made.skipped.end());
    std::stable_sort(skipped.begin(), skipped.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::vector<std::string> parts;
    parts.reserve(skipped.size());
    for (const auto& [verb, count] : skipped)
      parts.push_back(yaml_comment_text(verb) + " (" + std::to_string(count) + ")");
    lines.push_back(counted(made.skipped_total, "segment", "segments") +
                    " skipped, as the verbs map's skip list says (a FOON does not want them): " + join(parts, ", "));
  }
  if (made.without_objects > 0) {
    lines.push_back(counted(made.without_objects, "segment", "segments") + " skipped: they name no object");
  }
  for (const auto& video : made.videos_all_skipped) {
    lines.push_back("no draft of " + yaml_comment_text(video) + ": every one of its segments was skipped");
  }
  if (!made.unknown_verbs.empty()) {
    lines.push_back("verbs the verbs map lacks, kept as written as the motion (todo: motion): " +
                    words_list(made.unknown_verbs));
  }
  if (!made.unknown_nouns.empty()) {
    lines.push_back("nouns the nouns map lacks, kept as written (todo: objects): " + words_list(made.unknown_nouns));
  }
  return lines;
}

}  // namespace foon::annotate
