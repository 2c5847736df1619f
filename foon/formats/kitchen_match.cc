#include "foon/formats/kitchen_match.h"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "foon/formats/kitchen.h"

namespace foon {

namespace {

/// A relation a kitchen's object says, in the FOON's label ids.
struct WantedRelation {
  LabelId label = no_label;  ///< the word, kitchen-spelled: the FOON's lowered label
  LabelId related = no_label;
  bool list = false;
  std::vector<LabelId> ingredients = {};  ///< sorted
};

/// A kitchen's object in the FOON's label ids: words as their lowered labels, related
/// objects and ingredients as written (as the course's key compares them).
struct Wanted {
  bool known = true;            ///< every text but the label is a label of the FOON; else no object is it
  LabelId label = no_label;     ///< no_label: not a label of the FOON
  std::vector<LabelId> states;  ///< sorted
  std::vector<WantedRelation> relations;
  std::vector<LabelId> ingredients;  ///< sorted
  LabelId container = no_label;
};

Wanted wanted_ids(const Foon& foon, const AssignmentObject& object) {
  Wanted wanted;
  const auto id = [&](const std::string& text) {
    const auto found = foon.labels().find(text);
    if (!found) wanted.known = false;
    return found.value_or(no_label);
  };
  const auto ids = [&](const std::vector<std::string>& texts) {
    std::vector<LabelId> result;
    result.reserve(texts.size());
    for (const auto& text : texts) result.push_back(id(text));
    std::sort(result.begin(), result.end());
    return result;
  };
  wanted.label = foon.labels().find(object.label).value_or(no_label);  // may be typed in another form
  wanted.states = ids(object.states);
  wanted.ingredients = ids(object.ingredients);
  if (object.container) wanted.container = id(*object.container);
  for (const State& state : object.relations) {
    WantedRelation relation{.label = id(state.label)};
    if (state.ingredients) {
      relation.list = true;
      relation.ingredients = ids(*state.ingredients);
    } else if (state.related_object) {
      relation.related = id(*state.related_object);
    }
    wanted.relations.push_back(std::move(relation));
  }
  return wanted;
}

bool is_plain(const StateRecord& state) {
  return state.related == no_label && state.ingredient_count == none;
}

std::vector<LabelId> sorted_ingredients(const Foon& foon, const StateRecord& state) {
  const auto span = foon.ingredients(state);
  std::vector<LabelId> sorted(span.begin(), span.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

/// Level 3's rule (kitchen_match.h); at_least: a partial match, as goals ask.
bool matches_at_level3(const Foon& foon, std::size_t object, const Wanted& wanted, bool at_least) {
  if (!wanted.known) return false;
  const NodeRecord& node = foon.node(foon.object_node(object));
  if (!at_least && (wanted.label == no_label || foon.lowered(node.label) != wanted.label)) return false;
  std::vector<LabelId> plain;
  std::vector<const StateRecord*> others;
  for (const StateRecord& state : foon.states(node)) {
    if (is_plain(state)) {
      plain.push_back(foon.lowered(state.label));
    } else {
      others.push_back(&state);
    }
  }
  std::sort(plain.begin(), plain.end());
  if (at_least ? !std::includes(plain.begin(), plain.end(), wanted.states.begin(), wanted.states.end())
               : plain != wanted.states) {
    return false;
  }
  const auto list_fits = [&](const StateRecord& state, const std::vector<LabelId>& ingredients) {
    if (state.ingredient_count == none) return false;
    const auto have = sorted_ingredients(foon, state);
    return at_least ? std::includes(have.begin(), have.end(), ingredients.begin(), ingredients.end())
                    : have == ingredients;
  };
  // Each of the node's states stands for one thing the kitchen's object says: its
  // relations first (their words are given), then the ingredients and the container.
  std::vector<char> used(others.size(), 0);
  const auto take = [&](const auto& fits) {
    for (std::size_t i = 0; i < others.size(); ++i) {
      if (!used[i] && fits(*others[i])) {
        used[i] = 1;
        return true;
      }
    }
    return false;
  };
  for (const WantedRelation& relation : wanted.relations) {
    const bool found = take([&](const StateRecord& state) {
      if (foon.lowered(state.label) != relation.label) return false;
      return relation.list ? list_fits(state, relation.ingredients)
                           : state.ingredient_count == none && state.related == relation.related;
    });
    if (!found) return false;
  }
  if (!wanted.ingredients.empty() &&
      !take([&](const StateRecord& state) { return list_fits(state, wanted.ingredients); })) {
    return false;
  }
  if (wanted.container != no_label && !take([&](const StateRecord& state) {
        return state.ingredient_count == none && state.related == wanted.container;
      })) {
    return false;
  }
  if (at_least) return true;
  for (std::size_t i = 0; i < others.size(); ++i) {
    if (!used[i] && others[i]->ingredient_count != 0) return false;  // an empty list says nothing
  }
  return true;
}

/// The course's view of an object with relations: what its fields and relations say as a
/// node, seen by the course's model (kitchen_match.h).
AssignmentObject course_view(const AssignmentObject& object) {
  if (object.relations.empty()) return object;
  return kitchen_spelled(to_assignment_object(from_assignment_object(object)));
}

/// The course's partial match: every state and ingredient of the wanted object, and its
/// container when one is wanted.
bool has_at_least_in_course_model(const AssignmentObject& object, const AssignmentObject& wanted) {
  const auto holds = [](const std::vector<std::string>& all, const std::vector<std::string>& some) {
    return std::all_of(some.begin(), some.end(),
                       [&](const std::string& one) { return std::find(all.begin(), all.end(), one) != all.end(); });
  };
  return holds(object.states, wanted.states) && holds(object.ingredients, wanted.ingredients) &&
         (!wanted.container || object.container == wanted.container);
}

/// What level 3 compares but the words of the states with a related object or a list:
/// equal for an object and every kitchen item it is, so that a hash of it finds the few
/// objects to compare in full. Empty lists are left out (they say nothing).
struct LooseKey {
  std::vector<std::uint32_t> parts;
  std::vector<LabelId> related;
  std::vector<std::vector<LabelId>> lists;

  std::uint64_t hash(LabelId label, std::vector<LabelId> plain) {
    std::sort(plain.begin(), plain.end());
    std::sort(related.begin(), related.end());
    std::sort(lists.begin(), lists.end());
    parts.clear();
    parts.push_back(label);
    const auto append = [&](const std::vector<LabelId>& group) {
      parts.push_back(static_cast<std::uint32_t>(group.size()));
      parts.insert(parts.end(), group.begin(), group.end());
    };
    append(plain);
    append(related);
    for (const auto& list : lists) append(list);
    return stable_hash(parts.data(), parts.size() * sizeof(std::uint32_t));
  }
};

std::uint64_t loose_hash(const Foon& foon, std::size_t object, LooseKey& key) {
  const NodeRecord& node = foon.node(foon.object_node(object));
  std::vector<LabelId> plain;
  key.related.clear();
  key.lists.clear();
  for (const StateRecord& state : foon.states(node)) {
    if (is_plain(state)) {
      plain.push_back(foon.lowered(state.label));
    } else if (state.ingredient_count == none) {
      key.related.push_back(state.related);
    } else if (state.ingredient_count > 0) {
      key.lists.push_back(sorted_ingredients(foon, state));
    }
  }
  return key.hash(foon.lowered(node.label), std::move(plain));
}

std::uint64_t loose_hash(const Wanted& wanted, LooseKey& key) {
  key.related.clear();
  key.lists.clear();
  for (const WantedRelation& relation : wanted.relations) {
    if (!relation.list) {
      key.related.push_back(relation.related);
    } else if (!relation.ingredients.empty()) {
      key.lists.push_back(relation.ingredients);
    }
  }
  if (wanted.container != no_label) key.related.push_back(wanted.container);
  if (!wanted.ingredients.empty()) key.lists.push_back(wanted.ingredients);
  return key.hash(wanted.label, wanted.states);
}

}  // namespace

bool is_object(const Foon& foon, std::size_t object, const AssignmentObject& wanted) {
  if (foon.model() == ObjectModel::assignment) return foon.find_object(wanted) == object;
  return matches_at_level3(foon, object, wanted_ids(foon, wanted), false);
}

bool has_at_least(const Foon& foon, std::size_t object, const AssignmentObject& wanted) {
  if (foon.model() == ObjectModel::assignment) {
    return has_at_least_in_course_model(kitchen_spelled(to_assignment_object(foon.object(object))),
                                        course_view(wanted));
  }
  return matches_at_level3(foon, object, wanted_ids(foon, wanted), true);
}

std::vector<char> kitchen_objects(const Foon& foon, const std::vector<AssignmentObject>& kitchen) {
  std::vector<char> held(foon.object_count(), 0);
  if (foon.model() == ObjectModel::assignment) {
    for (const auto& item : kitchen) {
      if (const auto object = foon.find_object(item)) held[*object] = 1;
    }
    return held;
  }
  LooseKey key;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> by_hash;
  by_hash.reserve(foon.object_count());
  for (std::size_t object = 0; object < foon.object_count(); ++object) {
    by_hash.emplace_back(loose_hash(foon, object, key), static_cast<std::uint32_t>(object));
  }
  std::sort(by_hash.begin(), by_hash.end());
  for (const auto& item : kitchen) {
    const Wanted wanted = wanted_ids(foon, item);
    if (!wanted.known || wanted.label == no_label) continue;
    const std::pair<std::uint64_t, std::uint32_t> first{loose_hash(wanted, key), 0};
    for (auto at = std::lower_bound(by_hash.begin(), by_hash.end(), first);
         at != by_hash.end() && at->first == first.first; ++at) {
      if (matches_at_level3(foon, at->second, wanted, false)) held[at->second] = 1;
    }
  }
  return held;
}

}  // namespace foon
