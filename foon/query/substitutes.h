#pragma once
/// Substitutes: making a goal with an ingredient or tool the kitchen lacks swapped for one
/// it has, as a cook would (foon-retrieve --substitute).
///
/// A label may stand for a needed one when the kitchen lacks the needed label (no kitchen
/// object has it) and it is, in a sense that fits a kitchen (foon/meaning/label_meaning.h):
///   - a synonym ("skillet" for "frying pan"), by the merger's rule;
///   - the immediate hypernym of its kitchen sense ("vegetable oil" for "olive oil");
///   - a sibling: another kind under that hypernym ("sesame oil" for "olive oil").
/// Nothing further away ("edible fat" is no substitute for "olive oil").
///
/// Substituting renames the label everywhere: objects, related objects and ingredients of
/// every unit, and the goal, because cooking with the other ingredient means exactly that.
/// The renamed FOON is searched as the original is; the tree with the fewest
/// substitutions wins (one before two; no more than two are tried), then, for optimal and
/// knuth, the cheapest, and for the other methods the first found (synonyms before
/// hypernyms before siblings).

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "foon/query/goals.h"
#include "foon/search/deadline.h"
#include "foon/search/search.h"
#include "foon/search/task_tree.h"

namespace foon::retrieve {

enum class Relation { synonym, hypernym, sibling };
std::string relation_name(Relation relation);  ///< "synonym", "hypernym", "sibling"

struct Substitution {
  std::string needed, used;
  Relation relation = Relation::synonym;
};

/// For people: "'vegetable oil' for 'olive oil' (hypernym)".
std::string substitution_text(const Substitution& substitution);

/// The kitchen labels that may stand for needed, best first (synonyms, hypernyms, siblings;
/// then by label).
std::vector<Substitution> substitutes_for(const std::string& needed, const std::set<std::string>& kitchen_labels);

/// The labels on the way to the goal that no kitchen object has: of the objects the kitchen
/// lacks and no unit makes, their labels, ingredients and containers.
std::vector<std::string> needed_labels(const search::Problem& problem, std::size_t goal,
                                       const std::set<std::string>& kitchen_labels);

/// The FOON (the object) with every object, related-object and ingredient label renamed.
Foon renamed(const Foon& foon, const std::map<std::string, std::string>& names);
AssignmentObject renamed(const AssignmentObject& object, const std::map<std::string, std::string>& names);

/// What a search needs besides the FOON.
struct SearchInputs {
  const std::vector<AssignmentObject>& kitchen;
  const std::set<std::string>& utensils;
  const std::map<std::string, double>& motion_rates;
};

/// A FOON with substitutions made, and the goal and problem in it.
struct SubstitutedWorld {
  std::vector<Substitution> substitutions;
  Foon foon;
  std::unique_ptr<search::Problem> problem;
  ResolvedGoal goal;
};

/// A tree found with substitutions.
struct SubstitutedTree {
  std::shared_ptr<const SubstitutedWorld> world;
  search::SearchResult result;
  search::TreeCheck check;
};

/// The sets of substitutions search_with_substitutes tried, in the order tried.
using TriedSubstitutes = std::vector<std::vector<Substitution>>;

/// The best executable tree for the goal with substitutions (see above), or nullopt. With
/// a budget, each search gets the time left in it (not options.time_limit), and none
/// starts once it is spent. `tried`, when given, receives every set it searched with.
std::optional<SubstitutedTree> search_with_substitutes(const search::Problem& problem, const ResolvedGoal& goal,
                                                       const SearchInputs& inputs, search::Method method,
                                                       const search::Options& options,
                                                       const search::TimeBudget* budget = nullptr,
                                                       TriedSubstitutes* tried = nullptr);

/// What --substitute tried when it found no tree, for people, naming the substitutes:
/// "--substitute found nothing the kitchen holds to stand for 'olive oil' or 'frying pan'
/// (WordNet: synonyms, hypernyms, siblings)", or "--substitute tried 2 sets of substitutes
/// (nothing the kitchen holds stands for 'frying pan'), and none gives an executable tree:
/// 'sesame oil' for 'olive oil' (sibling); 'vegetable oil' for 'olive oil' (hypernym)",
/// the first five named; "2 of its 3 sets ... before the time limit" when it stopped early.
std::string substitutes_tried(const search::Problem& problem, const ResolvedGoal& goal, const SearchInputs& inputs,
                              const TriedSubstitutes& tried);

}  // namespace foon::retrieve
