#include "foon/annotation/skeleton.h"

#include <algorithm>

#include "foon/formats/label_rule.h"
#include "foon/formats/yaml_writer.h"

namespace foon::annotate {

std::optional<std::string> new_video_problem(const NewVideo& video) {
  const bool plain_id = !video.id.empty() && std::all_of(video.id.begin(), video.id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
  if (!plain_id) {
    return "the video id '" + video.id + "' may hold only letters, digits, '-' and '_' (it names the output file)";
  }
  if (video.source.empty()) return "--new needs --source URL: where the video is";
  for (const auto& [what, text] : {std::pair<std::string, const std::string&>{"--source", video.source},
                                   {"--title", video.title},
                                   {"--schema", video.schema}}) {
    if (const auto fault = field_fault(text)) return what + " " + *fault;
  }
  return std::nullopt;
}

std::string skeleton_annotation(const NewVideo& video) {
  std::string out = "# yaml-language-server: $schema=" + video.schema + "\n";
  out += "video:\n  id: " + video.id + "\n";
  if (!video.title.empty()) out += "  title: " + yaml_scalar(video.title) + "\n";
  out += "  source: " + yaml_scalar(video.source) + "\n";
  out += R"(# One functional unit: a motion that turns its input objects into its output objects.
# Write one for each motion of the video, in the order they happen; foon-annotate --check
# says what is wrong, and an editor with the YAML extension completes keys and labels.
units:
  - motion: pick-and-place
    start: "0:00"
    end: "0:05"
)";
  if (video.with_rates) out += "    actor: robot\n    success_rate: 0.9\n";
  out += R"(    inputs:
      - object: onion
        in_motion: true
        states: [whole, {"on": table}]
      - object: cutting board
        states: [empty]
    outputs:
      - object: onion
        in_motion: true
        states: [whole, {"on": cutting board}]
      - object: cutting board
        goal: false
        states: [{contains: [onion]}]
)";
  return out;
}

}  // namespace foon::annotate
