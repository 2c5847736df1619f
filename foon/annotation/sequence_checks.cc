// The checks across the units of one video: warnings, never errors.

#include <map>
#include <set>

#include "foon/annotation/annotation.h"
#include "foon/core/identity.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

std::string states_text(const ObjectNode& object) {
  std::vector<std::string> parts;
  for (const auto& state : object.states) {
    if (state.ingredients)
      parts.push_back(state.label + " " + join(*state.ingredients, ", "));
    else if (state.related_object)
      parts.push_back(state.label + " " + *state.related_object);
    else
      parts.push_back(state.label);
  }
  return "(" + join(parts, ", ") + ")";
}

bool same_objects(const std::vector<AnnotatedObject>& a, const std::vector<AnnotatedObject>& b, ObjectKeys& keys) {
  std::set<std::vector<std::uint32_t>> left, right;
  for (const auto& object : a) left.insert(keys.key(object.node));
  for (const auto& object : b) right.insert(keys.key(object.node));
  return left == right;
}

}  // namespace

std::vector<Diagnostic> check_sequence(const Annotation& annotation, const std::string& file) {
  std::vector<Diagnostic> warnings;
  const AnnotatedUnit* previous_timed = nullptr;
  std::map<std::string, const AnnotatedObject*> last_made;  // by label: the latest output
  ObjectKeys keys(ObjectModel::level3);
  for (const auto& unit : annotation.units) {
    if (!unit.start.assumed()) {
      if (previous_timed && unit.start.seconds < previous_timed->start.seconds) {
        warnings.push_back({file, unit.start.line, unit.start.column, Severity::warning,
                            "this unit starts (" + unit.start.text + ") before the one on line " +
                                std::to_string(previous_timed->line) + " (" + previous_timed->start.text + ")"});
      }
      previous_timed = &unit;
    }
    for (const auto& input : unit.inputs) {
      const auto made = last_made.find(input.node.label);
      if (made == last_made.end()) continue;
      const ObjectNode& before = made->second->node;
      if (keys.key(before) != keys.key(input.node) && !before.states.empty()) {
        warnings.push_back({file, input.line, input.column, Severity::warning,
                            "'" + input.node.label + "' comes in as " + states_text(input.node) +
                                " but the unit on line " + std::to_string(made->second->line) + " left it " +
                                states_text(before)});
      }
    }
    if (same_objects(unit.inputs, unit.outputs, keys)) {
      warnings.push_back(
          {file, unit.line, unit.column, Severity::warning, "this unit changes nothing: its outputs equal its inputs"});
    }
    for (const auto& output : unit.outputs) last_made[output.node.label] = &output;
  }
  return warnings;
}

}  // namespace foon::annotate
