#pragma once
/// A retrieval problem as PDDL, for classical planners: a domain (one parameterless action
/// per functional unit) and a problem (the kitchen as the initial state, the goal object
/// as the goal), in the two forms of the lab's foon_to_pddl:
///   - foon: one constant per object (in the retrieval's object model) and the one
///     predicate (is_available ?obj); an action needs its unit's explored inputs and adds
///     its outputs, nothing deleted: a plan is a task tree, as retrieval finds one;
///   - ocp: object-centred predicates (Agostini et al. 2021): one constant per object
///     label, plus air and table; (in ?container ?obj), (on ?surface ?obj) and
///     (under ?obj ?surface) from the relation states, (in ?obj ?ingredient) for what a
///     "contains" state lists, (is-<state> ?obj) for the physical states whole, diced,
///     chopped, sliced, mixed, ground, juiced and spread; an object with no in/on/under
///     state stands on the table. Other states are not said.
/// Every name is made of [a-z0-9_] and starts with a letter, whatever the labels hold: a
/// label becomes a name by keeping its ASCII letters and digits (lower-cased) and writing
/// every other run of characters as one '_', and an object's name ends with its index, so
/// that no two objects share one; a label whose name would be a PDDL keyword or one of the
/// domain's own names ("and", "object", "air", "table") gets a suffix ("table_2"), as two
/// labels with one name do. Comments hold printable ASCII only.

#include <string>
#include <vector>

#include "foon/search/problem.h"

namespace foon::search {

enum class PddlForm { foon, ocp };

struct Pddl {
  std::string domain, problem;
};

/// The domain of the given units (a task tree's, or every unit of the FOON) and the
/// problem of making goal from the kitchen. name names both ("universal_FOON" in
/// foon_to_pddl); it is made a PDDL name like the labels.
Pddl write_pddl(const Problem& problem, std::size_t goal, const std::vector<std::size_t>& units, PddlForm form,
                const std::string& name);

/// A label as a PDDL name: "drinking glass" -> "drinking_glass", "<script>" -> "script".
std::string pddl_name(std::string_view label);

}  // namespace foon::search
