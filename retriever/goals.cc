#include "retriever/goals.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_set>

#include "foon/meaning/label_meaning.h"
#include "foon/util/text_util.h"

namespace foon::retrieve {

namespace {

/// A label of the FOON with the goal label's meaning, and how it is related; nullopt when
/// none is (or WordNet is not there).
std::optional<std::pair<std::string, std::string>> label_by_meaning(const std::string& goal,
                                                                    const std::set<std::string>& labels) {
  if (!WordNet::instance().available() || !wordnet_can_look_up(goal)) return std::nullopt;
  const auto forms = base_forms(goal, VocabularyKind::object);
  for (const auto& label : labels) {
    if (!wordnet_can_look_up(label)) continue;
    const auto label_forms = base_forms(label, VocabularyKind::object);
    const bool inflection = std::any_of(forms.begin(), forms.end(), [&](const std::string& form) {
      return form == label || std::find(label_forms.begin(), label_forms.end(), form) != label_forms.end();
    });
    if (inflection) return std::make_pair(label, std::string("another form of it in WordNet"));
    if (singular(goal) == label) return std::make_pair(label, std::string("its singular"));
  }
  for (const auto& label : labels) {
    if (wordnet_can_look_up(label) && synonym_sense(goal, label)) {
      return std::make_pair(label, std::string("its synonym in WordNet"));
    }
  }
  return std::nullopt;
}

}  // namespace

std::string describe(const AssignmentObject& object) {
  return describe(from_assignment_object(object));
}

namespace {

/// by_meaning: whether a label of the same meaning may be tried (once: the label found is
/// the FOON's own, so that a second try could only go round in a circle).
ResolvedGoal resolve(const Foon& foon, const GoalRequest& request, bool by_meaning) {
  ResolvedGoal resolved{request, std::nullopt, "", request.object.label, ""};
  if (!request.label_only) {
    resolved.object = foon.find_object(request.object);
    if (resolved.object) return resolved;
  }
  // By label id: the objects whose lowered label is the goal's, and every label there is.
  std::vector<std::size_t> same_label;
  std::set<std::string> labels;
  const auto wanted = foon.labels().find(request.object.label);
  std::vector<char> seen_label;
  for (std::size_t i = 0; i < foon.object_count(); ++i) {
    const LabelId label = foon.lowered(foon.node(foon.object_node(i)).label);
    if (seen_label.size() <= label) seen_label.resize(label + 1, 0);
    if (!seen_label[label]) {
      seen_label[label] = 1;
      labels.emplace(foon.text(label));
    }
    if (wanted && label == *wanted) same_label.push_back(i);
  }
  if (request.label_only && same_label.size() == 1) {
    resolved.object = same_label.front();
    return resolved;
  }
  if (same_label.empty()) {
    const auto meaning = by_meaning ? label_by_meaning(request.object.label, labels) : std::nullopt;
    if (meaning && meaning->first != request.object.label) {
      GoalRequest renamed = request;
      renamed.object.label = meaning->first;
      ResolvedGoal found = resolve(foon, renamed, false);
      found.request = request;
      found.name = request.object.label;
      found.note = "the goal '" + request.object.label + "' is not in the FOON; '" + meaning->first + "', " +
                   meaning->second + ", is used";
      return found;
    }
    // The nearest labels, for a typo or another word for the same dish.
    std::vector<std::pair<std::size_t, std::string>> nearest;
    nearest.reserve(labels.size());
    for (const auto& label : labels) nearest.emplace_back(edit_distance(request.object.label, label, 64), label);
    std::sort(nearest.begin(), nearest.end());
    std::vector<std::string> names;
    for (std::size_t i = 0; i < nearest.size() && i < 3; ++i) names.push_back("'" + nearest[i].second + "'");
    resolved.problem =
        "the goal '" + request.object.label + "' is not in the FOON; the nearest labels are " + join(names, ", ");
    return resolved;
  }
  std::vector<std::string> options;
  for (std::size_t i = 0; i < same_label.size() && i < 10; ++i) options.push_back(describe(foon.object(same_label[i])));
  resolved.ambiguous = true;
  resolved.problem = (request.label_only ? "the goal '" + request.object.label + "' matches " +
                                               std::to_string(same_label.size()) + " object nodes"
                                         : "no object node is " + describe(request.object) + "; the FOON has " +
                                               std::to_string(same_label.size()) + " with that label") +
                     "; say which with --state, --ingredient and --container: " + join(options, "; ") +
                     (same_label.size() > 10 ? "; ..." : "");
  return resolved;
}

}  // namespace

ResolvedGoal resolve_goal(const Foon& foon, const GoalRequest& request) {
  return resolve(foon, request, true);
}

std::vector<ResolvedGoal> resolve_goals(const Foon& foon, const std::vector<GoalRequest>& requests) {
  std::vector<ResolvedGoal> goals;
  std::map<std::string, std::size_t> uses;
  for (const auto& request : requests) ++uses[request.object.label];
  for (const auto& request : requests) {
    goals.push_back(resolve_goal(foon, request));
    goals.back().name = uses[request.object.label] > 1 ? describe(request.object) : request.object.label;
  }
  return goals;
}

std::vector<std::size_t> what_the_kitchen_lacks(const search::Problem& problem, std::size_t goal) {
  std::vector<std::size_t> lacking;
  std::unordered_set<std::size_t> seen{goal};
  std::vector<std::size_t> stack{goal};
  while (!stack.empty()) {
    const std::size_t object = stack.back();
    stack.pop_back();
    if (problem.in_kitchen(object)) continue;
    const auto producers = problem.producers(object);
    if (producers.empty()) {
      lacking.push_back(object);
      continue;
    }
    for (const auto unit : producers) {
      for (const auto input : problem.explored_inputs(unit)) {
        if (seen.insert(input).second) stack.push_back(input);
      }
    }
  }
  std::sort(lacking.begin(), lacking.end());
  return lacking;
}

}  // namespace foon::retrieve
