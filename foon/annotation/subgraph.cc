// An annotation as the FOON subgraph of its video.

#include "foon/annotation/annotation.h"
#include "foon/annotation/draft_marks.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

Foon to_subgraph(const Annotation& annotation) {
  Foon foon;
  for (const auto& source : annotation.sources) foon.header_comments.push_back("# Source:\t" + source);
  if (!annotation.title.empty()) foon.header_comments.push_back("# Title:\t" + annotation.title);
  for (const auto& note : annotation.notes) foon.header_comments.push_back("# " + note);
  if (annotation.draft) foon.header_comments.push_back(draft_comment(annotation));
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
    // Its one demonstration: this video, these times, this line of the annotation.
    unit.sources.push_back({annotation.file, annotated.line, annotation.video_id,
                            annotation.sources.empty() ? "" : annotation.sources.front(), unit.motion.time_fields});
    for (const auto& note : annotated.notes) unit.comments_before.push_back("# " + note);
    foon.add_unit(unit);
  }
  foon.build_index();
  return foon;
}

}  // namespace foon::annotate
