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
    if (state.ingredients)  // "contains [flour, sugar]": the list kept apart from the next state
      parts.push_back(state.label + " [" + join(*state.ingredients, ", ") + "]");
    else if (state.related_object)
      parts.push_back(state.label + " " + *state.related_object);
    else
      parts.push_back(state.label);
  }
  return parts.empty() ? "(with no state)" : "(" + join(parts, ", ") + ")";
}

bool same_objects(const std::vector<AnnotatedObject>& a, const std::vector<AnnotatedObject>& b, ObjectKeys& keys) {
  std::set<std::vector<std::uint32_t>> left, right;
  for (const auto& object : a) left.insert(keys.key(object.node));
  for (const auto& object : b) right.insert(keys.key(object.node));
  return left == right;
}

/// Whether unit a (at a_index in the file) comes before unit b in the video: by their
/// start times where both are timed (the same start: as written), else as written.
bool comes_before(const AnnotatedUnit& a, std::size_t a_index, const AnnotatedUnit& b, std::size_t b_index) {
  if (!a.start.assumed() && !b.start.assumed() && a.start.seconds != b.start.seconds) {
    return a.start.seconds < b.start.seconds;
  }
  return a_index < b_index;
}

/// "2:05, later" or "later": how a warning names the time of a unit shown after.
std::string later_text(const AnnotatedUnit& unit) {
  return unit.start.assumed() ? "later" : unit.start.text + ", later";
}

/// Inputs that only a later unit makes (by their index among the video's inputs, unit by
/// unit): a step written before the one that makes its input. Each is a warning at the input.
std::map<std::pair<std::size_t, std::size_t>, Diagnostic> inputs_made_only_later(const Annotation& annotation,
                                                                                 const std::string& file,
                                                                                 ObjectKeys& keys) {
  // Every object made, by its key: the units that make it, in file order. A unit that takes
  // it in as it gives it out (a knife, a stove that stays on) does not make it.
  std::map<std::vector<std::uint32_t>, std::vector<std::size_t>> makers;
  for (std::size_t u = 0; u < annotation.units.size(); ++u) {
    std::set<std::vector<std::uint32_t>> taken;
    for (const auto& input : annotation.units[u].inputs) taken.insert(keys.key(input.node));
    for (const auto& output : annotation.units[u].outputs) {
      const auto key = keys.key(output.node);
      if (taken.count(key)) continue;
      auto& units = makers[key];
      if (units.empty() || units.back() != u) units.push_back(u);
    }
  }
  std::map<std::pair<std::size_t, std::size_t>, Diagnostic> found;
  for (std::size_t u = 0; u < annotation.units.size(); ++u) {
    const AnnotatedUnit& unit = annotation.units[u];
    for (std::size_t i = 0; i < unit.inputs.size(); ++i) {
      const AnnotatedObject& input = unit.inputs[i];
      const auto made = makers.find(keys.key(input.node));
      if (made == makers.end()) continue;  // from the kitchen: nothing makes it
      const AnnotatedUnit* first_later = nullptr;
      bool made_before = false;
      for (const std::size_t m : made->second) {
        if (m == u) continue;
        if (comes_before(annotation.units[m], m, unit, u)) {
          made_before = true;
          break;
        }
        if (!first_later) {
          first_later = &annotation.units[m];  // the first written after it
        }
      }
      if (made_before || !first_later) continue;
      found.emplace(std::pair{u, i},
                    Diagnostic{file, input.line, input.column, Severity::warning,
                               "'" + input.node.label + "' comes in as " + states_text(input.node) +
                                   ", which only the unit on line " + std::to_string(first_later->line) + " (" +
                                   later_text(*first_later) + ") makes"});
    }
  }
  return found;
}

}  // namespace

std::vector<Diagnostic> check_sequence(const Annotation& annotation, const std::string& file) {
  std::vector<Diagnostic> warnings;
  const AnnotatedUnit* previous_timed = nullptr;
  std::map<std::string, std::pair<const AnnotatedObject*, std::size_t>>
      last_made;  // by label: the latest output, its unit
  ObjectKeys keys(ObjectModel::level3);
  // A step before the one that makes its input is said once, at that input: the continuity
  // check says nothing of the input, nor of what the misplaced unit left.
  const auto made_later = inputs_made_only_later(annotation, file, keys);
  std::set<std::size_t> misplaced;
  for (const auto& [where, warning] : made_later) misplaced.insert(where.first);
  for (std::size_t u = 0; u < annotation.units.size(); ++u) {
    const AnnotatedUnit& unit = annotation.units[u];
    if (!unit.start.assumed()) {
      if (previous_timed && unit.start.seconds < previous_timed->start.seconds) {
        warnings.push_back({file, unit.start.line, unit.start.column, Severity::warning,
                            "this unit starts (" + unit.start.text + ") before the one on line " +
                                std::to_string(previous_timed->line) + " (" + previous_timed->start.text + ")"});
      }
      previous_timed = &unit;
    }
    for (std::size_t i = 0; i < unit.inputs.size(); ++i) {
      const AnnotatedObject& input = unit.inputs[i];
      if (const auto later = made_later.find({u, i}); later != made_later.end()) {
        warnings.push_back(later->second);
        continue;
      }
      const auto made = last_made.find(input.node.label);
      if (made == last_made.end() || misplaced.count(made->second.second)) continue;
      const ObjectNode& before = made->second.first->node;
      if (keys.key(before) != keys.key(input.node) && !before.states.empty()) {
        warnings.push_back({file, input.line, input.column, Severity::warning,
                            "'" + input.node.label + "' comes in as " + states_text(input.node) +
                                " but the unit on line " + std::to_string(made->second.first->line) + " left it " +
                                states_text(before)});
      }
    }
    if (same_objects(unit.inputs, unit.outputs, keys)) {
      warnings.push_back(
          {file, unit.line, unit.column, Severity::warning, "this unit changes nothing: its outputs equal its inputs"});
    }
    for (const auto& output : unit.outputs) last_made[output.node.label] = {&output, u};
  }
  return warnings;
}

}  // namespace foon::annotate
