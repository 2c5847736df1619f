#include "foon/query/goals.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "foon/formats/kitchen.h"
#include "foon/formats/kitchen_match.h"
#include "foon/meaning/label_meaning.h"
#include "foon/meaning/wordnet.h"
#include "foon/util/text_util.h"
#include "foon/util/unicode.h"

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

/// The objects some node of which is marked as the goal ('!' in FOON text, an
/// annotation's `goal: true`).
std::set<std::size_t> marked_goals(const Foon& foon) {
  std::set<std::size_t> marked;
  for (std::uint32_t node = 0; node < foon.node_count(); ++node) {
    if (foon.text(foon.node(node).marker) == "!" && foon.object_of_node(node) != none) {
      marked.insert(foon.object_of_node(node));
    }
  }
  return marked;
}

/// How the goal's asker says which node and "any of them", in their own words.
struct AskerWords {
  const char* which;  ///< "--state, --ingredient, --container say which"
  const char* any;    ///< "--any"
};
AskerWords words_of(Asker asker) {
  switch (asker) {
    case Asker::command_line:
      return {"--state, --ingredient, --container say which", "--any"};
    case Asker::python:
      return {"a foon.Object with its states says which", "any=True"};
    case Asker::goals_file:
      break;
  }
  return {"its states, ingredients and container say which", "\"any\": true"};
}

/// The candidates as a short table, at most `rows` of them: label and states, how many
/// units make each, whether the kitchen can (when the problem is known).
std::string candidate_table(const Foon& foon, const std::vector<std::size_t>& objects, std::size_t rows,
                            const search::Problem* problem, std::optional<std::size_t> taken = std::nullopt) {
  constexpr std::size_t most_rows = 10;
  std::vector<std::string> names;
  std::size_t width = 6;
  for (std::size_t i = 0; i < objects.size() && i < std::min(rows, most_rows); ++i) {
    names.push_back(describe(foon.object(objects[i])));
    width = std::max(width, names.back().size());
  }
  std::string table = "    " + std::string("object") + std::string(width - 6 + 2, ' ') + "made by   makeable\n";
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::size_t makers = foon.producers(objects[i]).size();
    std::string made = std::to_string(makers) + (makers == 1 ? " unit" : " units");
    made.resize(std::max<std::size_t>(made.size() + 1, 10), ' ');
    table += "    " + names[i] + std::string(width - names[i].size() + 2, ' ') + made +
             (problem ? (makeable(*problem, objects[i]) ? "yes" : "no") : "?") +
             (taken && objects[i] == *taken ? "   <- taken" : "") + "\n";
  }
  if (objects.size() > names.size())
    table += "    ... and " + std::to_string(objects.size() - names.size()) + " more\n";
  table.pop_back();
  return table;
}

/// Several nodes match: the one marked as the goal wins, else one the kitchen can make;
/// among equals, the first in the FOON. Said in a note, with the others.
void choose(const Foon& foon, const std::vector<std::size_t>& matching, const search::Problem* problem,
            ResolvedGoal& resolved) {
  resolved.candidates = matching;
  if (matching.size() == 1) {
    resolved.object = matching.front();
    return;
  }
  const std::set<std::size_t> marked = marked_goals(foon);
  std::vector<std::size_t> best = matching;
  std::string why = "the first in the FOON";
  const auto keep = [&](auto&& test, const char* reason) {
    std::vector<std::size_t> kept;
    std::copy_if(best.begin(), best.end(), std::back_inserter(kept), test);
    if (kept.empty() || kept.size() == best.size()) return;
    best = std::move(kept);
    why = reason;
  };
  keep([&](std::size_t object) { return marked.count(object) > 0; }, "marked as the goal");
  if (problem) {
    keep([&](std::size_t object) { return makeable(*problem, object); }, "the kitchen can make it");
    // A node the kitchen holds already needs no tree: a person asking for it wants one made.
    keep([&](std::size_t object) { return !problem->in_kitchen(object); }, "the kitchen can make it");
  }
  if (best.size() > 1 && why != "the first in the FOON") why += ", and the first in the FOON";
  resolved.object = best.front();
  if (resolved.request.any) {
    resolved.note = "the goal '" + resolved.request.object.label + "' matches " + std::to_string(matching.size()) +
                    " object nodes; " + words_of(resolved.request.asker).any +
                    " takes, by each method, the one with the best tree:\n" +
                    candidate_table(foon, matching, matching.size(), problem);
    return;
  }
  resolved.note = "the goal '" + resolved.request.object.label + "' matches " + std::to_string(matching.size()) +
                  " object nodes; " + describe(foon.object(best.front())) + " is taken (" + why + "; " +
                  words_of(resolved.request.asker).which + ", " + words_of(resolved.request.asker).any +
                  " takes the one with the best tree):\n" +
                  candidate_table(foon, matching, matching.size(), problem, best.front());
}

/// The lowered label of an object node that is the goal's label in another Unicode form
/// (NFC and NFD, U+212B and U+00C5): the same label, typed otherwise.
std::optional<LabelId> label_in_another_form(const Foon& foon, const std::string& goal) {
  const std::string wanted = nfc(goal);
  std::vector<char> seen;
  for (std::size_t i = 0; i < foon.object_count(); ++i) {
    const LabelId label = foon.lowered(foon.node(foon.object_node(i)).label);
    if (seen.size() <= label) seen.resize(label + 1, 0);
    if (seen[label]) continue;
    seen[label] = 1;
    if (nfc(foon.text(label)) == wanted) return label;
  }
  return std::nullopt;
}

/// by_meaning: whether a label of the same meaning may be tried (once: the label found is
/// the FOON's own, so that a second try could only go round in a circle).
ResolvedGoal resolve(const Foon& foon, const GoalRequest& request, bool by_meaning, const search::Problem* problem) {
  ResolvedGoal resolved{request, std::nullopt, "", request.object.label, ""};
  // The course's model has one object equal to the goal, found by its key; level 3 may
  // have several (a container said without its relation), among the objects of its label.
  const bool by_key = foon.model() == ObjectModel::assignment;
  if (!request.label_only && by_key) {
    resolved.object = foon.find_object(request.object);
    if (resolved.object) return resolved;
  }
  // By label id: the objects whose lowered label is the goal's, and every label there is.
  std::vector<std::size_t> same_label;
  std::set<std::string> labels;
  auto wanted = foon.labels().find(request.object.label);
  if (!wanted) wanted = label_in_another_form(foon, request.object.label);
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
  if (request.label_only && !same_label.empty()) {
    choose(foon, same_label, problem, resolved);
    return resolved;
  }
  if (same_label.empty()) {
    const auto meaning = by_meaning ? label_by_meaning(request.object.label, labels) : std::nullopt;
    if (meaning && meaning->first != request.object.label) {
      GoalRequest renamed = request;
      renamed.object.label = meaning->first;
      ResolvedGoal found = resolve(foon, renamed, false, problem);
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
    resolved.problem = "the goal '" + request.object.label + "' is not in the FOON; " +
                       (names.empty()       ? std::string("it has no object node at all")
                        : names.size() == 1 ? "the nearest label is " + names.front()
                                            : "the nearest labels are " + join(names, ", "));
    return resolved;
  }
  std::vector<std::size_t> matching;
  if (!request.label_only && !by_key) {
    std::copy_if(same_label.begin(), same_label.end(), std::back_inserter(matching),
                 [&](std::size_t object) { return is_object(foon, object, request.object); });
    if (!matching.empty()) {
      choose(foon, matching, problem, resolved);
      return resolved;
    }
  }
  // A partial match: the nodes of that label with at least the states, ingredients,
  // relations and container asked for.
  std::copy_if(same_label.begin(), same_label.end(), std::back_inserter(matching),
               [&](std::size_t object) { return has_at_least(foon, object, request.object); });
  if (matching.empty()) {
    resolved.problem = "no object node is " + describe(request.object) + "; the FOON has " +
                       std::to_string(same_label.size()) + " with that label:\n" +
                       candidate_table(foon, same_label, same_label.size(), problem);
    return resolved;
  }
  choose(foon, matching, problem, resolved);
  return resolved;
}
}  // namespace

ResolvedGoal resolve_goal(const Foon& foon, const GoalRequest& request, const search::Problem* problem) {
  return resolve(foon, request, true, problem);
}

std::vector<ResolvedGoal> resolve_goals(const Foon& foon, const std::vector<GoalRequest>& requests,
                                        const search::Problem* problem) {
  std::vector<ResolvedGoal> goals;
  std::map<std::string, std::size_t> uses;
  for (const auto& request : requests) ++uses[request.object.label];
  for (const auto& request : requests) {
    goals.push_back(resolve_goal(foon, request, problem));
    // Two goals of one label are named by their nodes, relations as annotated ("on plate");
    // an --any goal by what was asked, since each method may take another node.
    const auto& object = goals.back().object;
    goals.back().name = uses[request.object.label] <= 1 ? request.object.label
                        : request.any                   ? describe(request.object) + " (any)"
                        : object                        ? describe(foon.object(*object))
                                                        : describe(request.object);
  }
  // Names are what the outputs are called (files, summary, notes): one asked for twice, or
  // two goals that describe alike, get a number, in the order asked, so that no output
  // replaces another's.
  std::set<std::string> taken;
  for (const auto& goal : goals) taken.insert(goal.name);
  std::set<std::string> given;
  for (auto& goal : goals) {
    if (given.insert(goal.name).second) continue;
    for (std::size_t number = 2;; ++number) {
      std::string numbered = goal.name + " #" + std::to_string(number);
      if (taken.count(numbered) || given.count(numbered)) continue;
      goal.name = std::move(numbered);
      given.insert(goal.name);
      break;
    }
  }
  return goals;
}

bool makeable(const search::Problem& problem, std::size_t object) {
  if (problem.in_kitchen(object)) return true;
  const auto producers = problem.foon().producers(object);
  return std::any_of(producers.begin(), producers.end(),
                     [&](std::size_t unit) { return problem.reachable_units()[unit] != 0; });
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

std::vector<std::size_t> loop_on_the_way(const search::Problem& problem, std::size_t goal) {
  std::vector<std::size_t> path;
  std::unordered_map<std::size_t, std::size_t> place;  // object -> its index in path
  std::optional<std::size_t> object = goal;
  while (object && !makeable(problem, *object)) {
    const auto [at, added] = place.emplace(*object, path.size());
    if (!added) return {path.begin() + static_cast<std::ptrdiff_t>(at->second), path.end()};
    path.push_back(*object);
    const std::size_t needing = *object;
    object.reset();
    // A unit the kitchen cannot reach has an input it cannot make.
    for (const auto unit : problem.producers(needing)) {
      for (const auto input : problem.explored_inputs(unit)) {
        if (!makeable(problem, input)) {
          object = input;
          break;
        }
      }
      if (object) break;
    }
  }
  return {};
}

std::vector<Diagnostic> goal_diagnostics(const std::vector<ResolvedGoal>& goals, bool substitute, bool quiet) {
  std::vector<Diagnostic> said;
  const bool goal_not_found =
      std::any_of(goals.begin(), goals.end(), [](const ResolvedGoal& goal) { return !goal.object; });
  if ((substitute || goal_not_found) && !WordNet::instance().available()) {
    said.push_back({"", 0, 0, Severity::note, WordNet::instance().missing_note()});
  }
  for (const auto& goal : goals) {
    if (!goal.note.empty() && !quiet) said.push_back({goal.request.place, 0, 0, Severity::note, goal.note});
    if (!goal.object) said.push_back({goal.request.place, 0, 0, Severity::error, goal.problem});
  }
  return said;
}

}  // namespace foon::retrieve
