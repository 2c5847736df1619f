#pragma once
/// The inputs of retrieval besides the FOON: the kitchen and the goals (JSON lists of
/// objects in the assignment's model), motion success rates (motion.txt) and utensils
/// (utensils.txt). Problems are diagnostics with file, line and column.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "foon/core/identity.h"
#include "foon/util/diagnostics.h"

namespace foon {

/// How kitchens, goals, success rates and utensils spell a label or a state (the
/// assignment's): lower-cased, trailing blanks dropped. Ingredients and containers are kept
/// as written. Every reader here applies it, and so do --goal and the Python module.
std::string kitchen_spelling(std::string_view text);
/// The object with its label and states so spelled.
AssignmentObject kitchen_spelled(AssignmentObject object);

/// A JSON list of {"label", "states", "ingredients", "container"} (kitchen.json,
/// goal_nodes.json), or the same in YAML (a file ending .yaml or .yml). "states" and
/// "ingredients" may be left out; "container" may be null.
std::vector<AssignmentObject> read_object_list(const std::string& path, std::vector<Diagnostic>& diagnostics);
/// The same from text already read; yaml chooses the syntax.
std::vector<AssignmentObject> read_object_list_text(std::string_view text, const std::string& file, bool yaml,
                                                    std::vector<Diagnostic>& diagnostics);

/// A goals file's entry: the object, and whether any node with at least its states will do
/// ("any": true, as foon-retrieve's --any: the one with the best tree).
struct ListedGoal {
  AssignmentObject object;
  bool any = false;
  std::size_t line = 0, column = 0;  ///< where the entry starts, for what is said of it
};
/// A goals file: read_object_list's shape, and an entry may also say "any": true.
std::vector<ListedGoal> read_goal_list(const std::string& path, std::vector<Diagnostic>& diagnostics);
std::vector<ListedGoal> read_goal_list_text(std::string_view text, const std::string& file, bool yaml,
                                            std::vector<Diagnostic>& diagnostics);

/// "motion<TAB>rate" lines, rates from 0 to 1.
std::map<std::string, double> read_motion_rates(const std::string& path, std::vector<Diagnostic>& diagnostics);

/// One utensil label a line.
std::set<std::string> read_utensils(const std::string& path, std::vector<Diagnostic>& diagnostics);

}  // namespace foon
