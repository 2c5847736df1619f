#include "foon/query/substitutes.h"

#include <algorithm>
#include <tuple>

#include "foon/meaning/label_meaning.h"
#include "foon/search/task_tree.h"
#include "foon/util/enum_names.h"
#include "foon/util/text_util.h"

namespace foon::retrieve {

namespace {

/// At most this many renamed FOONs are searched for one goal and method.
constexpr std::size_t most_tries = 64;

const std::string& renamed_label(const std::string& label, const std::map<std::string, std::string>& names) {
  const auto found = names.find(label);
  return found == names.end() ? label : found->second;
}

ObjectNode renamed_node(ObjectNode node, const std::map<std::string, std::string>& names) {
  node.label = renamed_label(node.label, names);
  for (auto& state : node.states) {
    if (state.related_object) state.related_object = renamed_label(*state.related_object, names);
    if (state.ingredients) {
      for (auto& ingredient : *state.ingredients) ingredient = renamed_label(ingredient, names);
    }
  }
  return node;
}

bool has_sense(const std::vector<Sense>& senses, const SenseId& id) {
  return std::any_of(senses.begin(), senses.end(), [&](const Sense& sense) { return sense.id == id; });
}

/// The tree's cost as optimal and knuth count it: steps, or -log of the chance of success.
double tree_cost(const search::Problem& problem, const std::vector<std::size_t>& units, search::Cost cost) {
  double total = 0;
  for (const auto unit : units) total += search::step_cost(problem, unit, cost);
  return total;
}

/// The choices of substitutions to try, fewest first: each needed label alone with each of
/// its substitutes, then two needed labels at once.
std::vector<std::vector<Substitution>> choices(const std::vector<std::vector<Substitution>>& per_label) {
  std::vector<std::vector<Substitution>> all;
  for (const auto& substitutes : per_label) {
    for (const auto& substitute : substitutes) all.push_back({substitute});
  }
  for (std::size_t a = 0; a < per_label.size(); ++a) {
    for (std::size_t b = a + 1; b < per_label.size(); ++b) {
      for (const auto& first : per_label[a]) {
        for (const auto& second : per_label[b]) all.push_back({first, second});
      }
    }
  }
  if (all.size() > most_tries) all.resize(most_tries);
  return all;
}

}  // namespace

std::string relation_name(Relation relation) {
  static constexpr EnumNames<Relation, 3> relations{
      {{{Relation::synonym, "synonym"}, {Relation::hypernym, "hypernym"}, {Relation::sibling, "sibling"}}}};
  return relations.name(relation);
}

std::string substitution_text(const Substitution& substitution) {
  return "'" + substitution.used + "' for '" + substitution.needed + "' (" + relation_name(substitution.relation) + ")";
}

std::vector<Substitution> substitutes_for(const std::string& needed, const std::set<std::string>& kitchen_labels) {
  std::vector<Substitution> found;
  const auto needed_sense = kitchen_sense(needed);
  if (!needed_sense) return found;
  for (const auto& label : kitchen_labels) {
    if (label == needed || !wordnet_can_look_up(label)) continue;
    if (synonym_sense(needed, label)) {
      found.push_back({needed, label, Relation::synonym});
      continue;
    }
    const auto senses = kitchen_senses(label);
    if (senses.empty()) continue;
    // The kitchen has it "as such": the hypernym is one of its own kitchen senses.
    const bool hypernym = std::any_of(needed_sense->hypernyms.begin(), needed_sense->hypernyms.end(),
                                      [&](const SenseId& id) { return has_sense(senses, id); });
    if (hypernym) {
      found.push_back({needed, label, Relation::hypernym});
      continue;
    }
    const auto& kind_of = senses.front().hypernyms;  // the label's kitchen sense is of the same kind
    const bool sibling =
        std::any_of(needed_sense->hypernyms.begin(), needed_sense->hypernyms.end(),
                    [&](const SenseId& id) { return std::find(kind_of.begin(), kind_of.end(), id) != kind_of.end(); });
    if (sibling) found.push_back({needed, label, Relation::sibling});
  }
  std::stable_sort(found.begin(), found.end(), [](const Substitution& x, const Substitution& y) {
    return std::tie(x.relation, x.used) < std::tie(y.relation, y.used);
  });
  return found;
}

std::vector<std::string> needed_labels(const search::Problem& problem, std::size_t goal,
                                       const std::set<std::string>& kitchen_labels) {
  std::set<std::string> needed;
  const auto lack = [&](const std::string& label) {
    if (!kitchen_labels.count(label)) needed.insert(label);
  };
  for (const auto object : what_the_kitchen_lacks(problem, goal)) {
    const AssignmentObject lacking = to_assignment_object(problem.foon().object(object));
    lack(lacking.label);
    for (const auto& ingredient : lacking.ingredients) lack(ingredient);
    if (lacking.container) lack(*lacking.container);
  }
  return {needed.begin(), needed.end()};
}

Foon renamed(const Foon& foon, const std::map<std::string, std::string>& names) {
  Foon result(foon.model());
  for (std::size_t i = 0; i < foon.unit_count(); ++i) {
    FunctionalUnit unit = foon.unit(i);
    for (auto& node : unit.inputs) node = renamed_node(std::move(node), names);
    for (auto& node : unit.outputs) node = renamed_node(std::move(node), names);
    result.add_unit(unit);
  }
  result.build_index();
  return result;
}

AssignmentObject renamed(const AssignmentObject& object, const std::map<std::string, std::string>& names) {
  AssignmentObject result = object;
  result.label = renamed_label(object.label, names);
  for (auto& ingredient : result.ingredients) ingredient = renamed_label(ingredient, names);
  if (result.container) result.container = renamed_label(*result.container, names);
  for (auto& relation : result.relations) {
    if (relation.related_object) relation.related_object = renamed_label(*relation.related_object, names);
    if (relation.ingredients) {
      for (auto& ingredient : *relation.ingredients) ingredient = renamed_label(ingredient, names);
    }
  }
  return result;
}

std::string substitutes_tried(const search::Problem& problem, const ResolvedGoal& goal, const SearchInputs& inputs,
                              const TriedSubstitutes& tried) {
  if (!goal.object) return "";
  std::set<std::string> kitchen_labels;
  for (const auto& item : inputs.kitchen) kitchen_labels.insert(item.label);
  const auto needed = needed_labels(problem, *goal.object, kitchen_labels);
  std::vector<std::vector<Substitution>> per_label;
  std::vector<std::string> quoted, none_for;
  for (const auto& label : needed) {
    quoted.push_back("'" + label + "'");
    auto substitutes = substitutes_for(label, kitchen_labels);
    if (substitutes.empty()) {
      none_for.push_back("'" + label + "'");
    } else {
      per_label.push_back(std::move(substitutes));
    }
  }
  if (needed.empty()) return "--substitute had nothing to stand in for: the kitchen lacks no label on the way";
  if (per_label.empty()) {
    return "--substitute found nothing the kitchen holds to stand for " + join(quoted, " or ") +
           " (WordNet: synonyms, hypernyms, siblings)";
  }
  const std::size_t sets = choices(per_label).size();
  const std::string of_sets = std::to_string(sets) + (sets == 1 ? " set" : " sets") + " of substitutes";
  const std::string none_text =
      none_for.empty() ? "" : " (nothing the kitchen holds stands for " + join(none_for, " or ") + ")";
  if (tried.empty()) return "--substitute had no time left (--time-limit) to try its " + of_sets + none_text;
  std::string text = "--substitute tried ";
  if (tried.size() < sets) {  // the time limit came first
    text += std::to_string(tried.size()) + " of its " + of_sets + " before the time limit (--time-limit)";
  } else {
    text += of_sets;
  }
  text += none_text;
  text += tried.size() == 1 ? ", and it gives no executable tree: " : ", and none gives an executable tree: ";
  constexpr std::size_t named = 5;
  std::vector<std::string> listed;
  for (std::size_t i = 0; i < tried.size() && i < named; ++i) {
    std::vector<std::string> one;
    for (const auto& substitution : tried[i]) one.push_back(substitution_text(substitution));
    listed.push_back(join(one, " with "));
  }
  text += join(listed, "; ");
  if (tried.size() > named) text += "; and " + std::to_string(tried.size() - named) + " more";
  return text;
}

std::optional<SubstitutedTree> search_with_substitutes(const search::Problem& problem, const ResolvedGoal& goal,
                                                       const SearchInputs& inputs, search::Method method,
                                                       const search::Options& options, const search::TimeBudget* budget,
                                                       TriedSubstitutes* tried) {
  if (!goal.object) return std::nullopt;
  std::set<std::string> kitchen_labels;
  for (const auto& item : inputs.kitchen) kitchen_labels.insert(item.label);
  std::vector<std::vector<Substitution>> per_label;
  for (const auto& needed : needed_labels(problem, *goal.object, kitchen_labels)) {
    auto substitutes = substitutes_for(needed, kitchen_labels);
    if (!substitutes.empty()) per_label.push_back(std::move(substitutes));
  }
  const bool by_cost = method == search::Method::optimal || method == search::Method::knuth;
  std::optional<SubstitutedTree> best;
  double best_cost = 0;
  for (const auto& substitutions : choices(per_label)) {
    if (best && substitutions.size() > best->world->substitutions.size()) break;  // fewest first
    search::Options timed = options;
    if (budget) {
      const auto limit = budget->for_next_search();
      if (!limit) break;
      timed.time_limit = *limit;
    }
    if (tried) tried->push_back(substitutions);
    std::map<std::string, std::string> names;
    for (const auto& s : substitutions) names[s.needed] = s.used;
    auto world = std::make_shared<SubstitutedWorld>();
    world->substitutions = substitutions;
    world->foon = renamed(problem.foon(), names);
    world->problem =
        std::make_unique<search::Problem>(world->foon, inputs.kitchen, inputs.utensils, inputs.motion_rates);
    GoalRequest request = goal.request;
    request.object = renamed(goal.request.object, names);
    world->goal = resolve_goal(world->foon, request);
    world->goal.name = goal.name;
    if (!world->goal.object) continue;
    SubstitutedTree tree{world, search::find_task_tree(*world->problem, *world->goal.object, method, timed), {}};
    if (tree.result.outcome != search::SearchResult::Outcome::found) continue;
    tree.check = search::check_tree(*world->problem, *world->goal.object, tree.result.units);
    if (!tree.check.executable) continue;
    const double cost = tree_cost(*world->problem, tree.result.units, options.cost);
    if (!best || (by_cost && cost < best_cost)) {
      best = std::move(tree);
      best_cost = cost;
      if (!by_cost) break;  // the first found, in the order of preference
    }
  }
  return best;
}

}  // namespace foon::retrieve
