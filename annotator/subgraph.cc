// Times, and an annotation as the FOON subgraph of its video.

#include <cstdlib>

#include "annotator/annotation.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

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

Foon to_subgraph(const Annotation& annotation) {
  Foon foon;
  for (const auto& source : annotation.sources) foon.header_comments.push_back("# Source:\t" + source);
  if (!annotation.title.empty()) foon.header_comments.push_back("# Title:\t" + annotation.title);
  for (const auto& note : annotation.notes) foon.header_comments.push_back("# " + note);
  for (const auto& annotated : annotation.units) {
    FunctionalUnit unit;
    for (const auto& input : annotated.inputs) unit.inputs.push_back(input.node);
    for (const auto& output : annotated.outputs) unit.outputs.push_back(output.node);
    unit.motion.label = annotated.motion;
    unit.motion.composite = annotated.composite;
    unit.motion.line = annotated.line;
    if (annotated.start.assumed() && annotated.end.assumed()) {
      unit.motion.time_fields = {"<Assumed>"};
    } else {
      const auto shown = [](const Time& time) { return time.assumed() ? std::string("Assumed") : time.text; };
      unit.motion.time_fields = {"<" + shown(annotated.start) + "," + shown(annotated.end) + ">"};
    }
    unit.motion.actor = annotated.actor;
    unit.motion.success_rate = annotated.success_rate;
    unit.sources.push_back({"", annotated.line, annotation.video_id});
    for (const auto& note : annotated.notes) unit.comments_before.push_back("# " + note);
    foon.add_unit(unit);
  }
  foon.build_index();
  return foon;
}

}  // namespace foon::annotate
