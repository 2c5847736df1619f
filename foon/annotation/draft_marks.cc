// The marks of a draft annotation: read, checked, summed up.

#include "foon/annotation/draft_marks.h"

#include <algorithm>
#include <map>
#include <utility>

#include "foon/formats/draft_marker.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

const std::vector<std::string>& todo_items() {
  static const std::vector<std::string> items = {"motion", "objects", "input states", "output states", "container"};
  return items;
}

void read_draft_flag(YamlValues& values, const YamlNode& node, Annotation& annotation) {
  annotation.draft = values.flag(node, "'draft'").value_or(false);
  annotation.draft_line = node.line;
  annotation.draft_column = node.column;
}

void read_todo(YamlValues& values, const YamlNode& node, AnnotatedUnit& unit) {
  unit.todo_line = node.line;
  unit.todo_column = node.column;
  if (!node.is_sequence()) {
    values.error(node, "'todo' must be a list of what the unit still needs (" + join(todo_items(), ", ") + "), not " +
                           describe_kind(node));
    return;
  }
  for (const auto& item : node.items) {
    const auto text = values.text(item, "each item of 'todo'");
    if (!text) continue;
    if (std::find(todo_items().begin(), todo_items().end(), *text) == todo_items().end()) {
      const std::string guess = closest_match(*text, todo_items());
      values.error(item, "'todo' names '" + *text + "', which is none of " + join(todo_items(), ", ") +
                             (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
    } else if (std::find(unit.todo.begin(), unit.todo.end(), *text) != unit.todo.end()) {
      values.error(item, "'todo' names '" + *text + "' twice");
    } else {
      unit.todo.push_back(*text);
    }
  }
}

void check_draft_marks(YamlValues& values, const Annotation& annotation) {
  if (annotation.draft) return;
  for (const auto& unit : annotation.units) {
    if (unit.todo.empty()) continue;
    values.diagnostics().push_back({values.file(), unit.todo_line, unit.todo_column, Severity::error,
                                    "this unit is marked to complete (todo: " + join(unit.todo, ", ") +
                                        ") in an annotation that is no draft: complete it and remove 'todo', "
                                        "or mark the video 'draft: true'"});
  }
}

namespace {

/// How many units name each todo item, in todo_items() order.
std::vector<std::pair<std::string, std::size_t>> todo_counts(const Annotation& annotation) {
  std::map<std::string, std::size_t> counts;
  for (const auto& unit : annotation.units) {
    for (const auto& item : unit.todo) ++counts[item];
  }
  std::vector<std::pair<std::string, std::size_t>> ordered;
  for (const auto& item : todo_items()) {
    if (counts.count(item)) ordered.emplace_back(item, counts[item]);
  }
  return ordered;
}

std::string units_text(std::size_t count) {
  return std::to_string(count) + (count == 1 ? " unit" : " units");
}

}  // namespace

std::string draft_summary(const Annotation& annotation) {
  const auto counts = todo_counts(annotation);
  std::string text = "a draft of " + units_text(annotation.units.size());
  if (counts.empty()) return text + ", none marked to complete: remove 'draft: true' to convert it";
  std::vector<std::string> parts;
  for (const auto& [item, count] : counts) {
    // "41 need their input states", then "30 their output states", "12 a container".
    const bool first = parts.empty();
    const std::string verb = first ? (count == 1 ? " needs " : " need ") : " ";
    const std::string what = item == "container" ? "a container" : item == "motion" ? "a motion" : "their " + item;
    std::string part = std::to_string(count);
    part += verb;
    part += what;
    parts.push_back(std::move(part));
  }
  return text + ": " + join(parts, ", ");
}

std::optional<Diagnostic> draft_refusal(const Annotation& annotation) {
  if (!annotation.draft) return std::nullopt;
  const bool marked = !todo_counts(annotation).empty();
  return Diagnostic{annotation.file, annotation.draft_line, annotation.draft_column, Severity::error,
                    "this annotation is " + draft_summary(annotation) +
                        (marked ? "; complete it and remove 'draft: true', or give --drafts to convert it as it is"
                                : ", or give --drafts")};
}

std::string draft_comment(const Annotation& annotation) {
  const std::size_t incomplete = static_cast<std::size_t>(std::count_if(
      annotation.units.begin(), annotation.units.end(), [](const AnnotatedUnit& unit) { return !unit.todo.empty(); }));
  return std::string(draft_comment_prefix) + "\t" + std::to_string(incomplete) + " of " +
         units_text(annotation.units.size()) + " to complete (a draft, converted with --drafts)";
}

}  // namespace foon::annotate
