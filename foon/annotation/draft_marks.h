#pragma once
/// The marks of a draft annotation, one that foon-annotate --segments made from segments
/// and a person is to complete: the video's `draft: true`, and each unit's `todo`, the
/// list of what the segment could not say (its input or output states, its container, a
/// motion or an object the maps did not know). A draft passes --check with a summary of
/// what each file still needs; it is converted, or merged, only when asked (--drafts).

#include <optional>
#include <string>
#include <vector>

#include "foon/annotation/annotation.h"
#include "foon/annotation/yaml_values.h"

namespace foon::annotate {

/// What a todo may name, in the order a summary lists them: "motion", "objects",
/// "input states", "output states", "container".
const std::vector<std::string>& todo_items();

/// 'draft' (true or false) of the video.
void read_draft_flag(YamlValues& values, const YamlNode& node, Annotation& annotation);
/// 'todo' of a unit: a list of todo_items(), each once.
void read_todo(YamlValues& values, const YamlNode& node, AnnotatedUnit& unit);
/// The errors of marks that disagree: a unit marked to complete in an annotation that is
/// no draft (it would be converted and merged as it is).
void check_draft_marks(YamlValues& values, const Annotation& annotation);

/// "a draft of 68 units: 41 need their input states, 30 their output states, 12 a
/// container", or, when no unit is marked, "a draft of 68 units, none marked to
/// complete: remove 'draft: true' to convert it".
std::string draft_summary(const Annotation& annotation);

/// The error of converting a draft without --drafts, at its 'draft' key; nullopt for an
/// annotation that is no draft.
std::optional<Diagnostic> draft_refusal(const Annotation& annotation);

/// The header comment of a draft's subgraph ("# Draft:\t41 of 68 units to complete").
std::string draft_comment(const Annotation& annotation);

}  // namespace foon::annotate
