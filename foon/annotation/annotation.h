#pragma once
/// The YAML annotation of one cooking video, and its FOON subgraph.
///
/// The format (schemas/annotation.schema.json makes it exact):
///   video: {id, title?, source?, notes?, draft?}    source: a string or a list of strings
///   units: [{motion, start?, end?, actor?, success_rate?, notes?, todo?, inputs: [...], outputs: [...]}]
///   notes: a text or a list of texts, kept as the subgraph's comment lines
///   an object: {object, in_motion?, goal?, states?: [plain | {relation: object} | {state: [ingredients]}]}
///   ({contains: [salt]}, {greased: [butter]}); a relation word (in, on, with, ...) takes one
///   object, contains a list. FOON text also holds "on {salt}" and "contains [bowl]": their
///   long forms are {on: {ingredients: [salt]}} and {contains: {object: bowl}}.
/// Every key and state is kept as the text written: YAML 1.1's "on", "off", "yes" are
/// words here, never booleans.
/// A draft (draft: true, as foon-annotate --segments writes one) is an annotation still to
/// complete: each unit's todo lists what it lacks (draft_marks.h).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/annotation/known_labels.h"
#include "foon/core/foon.h"
#include "foon/core/times.h"
#include "foon/util/diagnostics.h"

namespace foon::annotate {

/// A time as written, and its seconds; assumed when not given.
struct Time {
  std::string text;  ///< "0:12", "1:02:03.5", "12" (seconds); empty: assumed
  double seconds = 0;
  std::size_t line = 0, column = 0;
  bool assumed() const { return text.empty(); }
};

struct AnnotatedObject {
  ObjectNode node;  ///< label, motion flag, goal marker, states
  std::size_t line = 0, column = 0;
};

struct AnnotatedUnit {
  std::string motion;      ///< without the composite marker
  bool composite = false;  ///< written "pour*", as in FOON text
  Time start, end;
  std::string actor;
  std::string success_rate;
  std::vector<AnnotatedObject> inputs, outputs;
  /// Free text kept with the unit: in the subgraph, comment lines before it ("# ...").
  std::vector<std::string> notes;
  /// A draft's unit: what is still to complete ("input states", "container"; draft_marks.h).
  std::vector<std::string> todo;
  std::size_t todo_line = 0, todo_column = 0;
  std::size_t line = 0, column = 0;
};

struct Annotation {
  std::string file;  ///< where it was read, as named to the reader: each unit's source
  std::string video_id;
  std::size_t video_id_line = 0, video_id_column = 0;  ///< where the id is written
  std::string title;
  std::vector<std::string> sources;
  /// Free text kept with the video: in the subgraph, comment lines after "# Source:".
  std::vector<std::string> notes;
  std::vector<AnnotatedUnit> units;
  /// draft: true: to complete before it is converted or merged (foon-annotate --drafts does).
  bool draft = false;
  std::size_t draft_line = 0, draft_column = 0;
};

struct AnnotationResult {
  std::optional<Annotation> annotation;  ///< none when there is an error
  std::vector<Diagnostic> diagnostics;
};

/// Reads and validates an annotation: every problem of the file in one pass. Its labels are
/// checked against `known` when it holds any (known_labels.h): a label that the others do
/// not use is a warning when it is near ones they use (naming them), else a note.
AnnotationResult read_annotation(std::string_view text, const std::string& file, const KnownLabels& known = {});

/// The checks across units (warnings): times that go backwards, objects whose states
/// differ from what an earlier unit left, units that change nothing.
std::vector<Diagnostic> check_sequence(const Annotation& annotation, const std::string& file);

/// The video's FOON subgraph: "# Source:" lines, then its units, times as "<start,end>".
Foon to_subgraph(const Annotation& annotation);

}  // namespace foon::annotate
