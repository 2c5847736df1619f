#include "foon/search/pddl.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <string_view>

#include "foon/core/identity.h"
#include "foon/util/text_util.h"

namespace foon::search {

namespace {

// The physical states that have a predicate of their own, in foon_to_pddl's order.
constexpr std::array<const char*, 8> physical_states = {"whole", "diced",  "chopped", "sliced",
                                                        "mixed", "ground", "juiced",  "spread"};

bool is_physical_state(const std::string& state) {
  return std::any_of(physical_states.begin(), physical_states.end(), [&](const char* s) { return state == s; });
}

/// The constant an atom says something about: the first of (under x s), else the last.
std::string subject_of(const std::string& atom) {
  const auto words = split(std::string_view(atom).substr(1, atom.size() - 2), ' ');
  return words[0] == "under" ? words.at(1) : words.back();
}

/// Printable ASCII for a comment: anything else is a '?'.
std::string comment_text(std::string_view text) {
  std::string out;
  for (const char c : text) out += c >= 0x20 && c < 0x7F ? c : '?';
  return out;
}

/// An object in the retrieval's model, as words: label, states, ingredients, container.
std::string object_words(const ObjectNode& node) {
  const AssignmentObject object = to_assignment_object(node);
  std::string words = object.label;
  for (const auto& state : object.states) words += " " + state;
  for (const auto& ingredient : object.ingredients) words += " " + ingredient;
  if (object.container) words += " in " + *object.container;
  return words;
}

/// "(in bowl water)": a predicate applied to one or two constants.
std::string atom(std::string_view predicate, std::string_view a, std::string_view b = {}) {
  std::string out = "(";
  out += predicate;
  out += ' ';
  out += a;
  if (!b.empty()) {
    out += ' ';
    out += b;
  }
  out += ')';
  return out;
}

/// The words a name made of a label must not be: PDDL's keywords (those made of
/// [a-z0-9_], the only names pddl_name makes) and the names of the domains' own types,
/// predicates and constants. A label that gives one gets a suffix, as labels that give the
/// same name do.
const std::set<std::string>& reserved_names() {
  static const std::set<std::string> names = {
      // PDDL 1.2 to 3.1
      "define", "domain", "problem", "requirements", "types", "constants", "predicates", "functions", "constraints",
      "action", "parameters", "precondition", "effect", "derived", "objects", "init", "goal", "metric", "and", "or",
      "not", "imply", "forall", "exists", "when", "either", "object", "number", "at", "over", "start", "end", "all",
      "always", "sometime", "within", "preference", "minimize", "maximize", "increase", "decrease", "assign",
      "duration", "condition",
      // the domains'
      "object_node", "is_available", "item", "in", "on", "under", "air", "table"};
  return names;
}

/// A name that starts with a letter, as PDDL wants.
std::string starting_with_a_letter(std::string name, const char* prefix) {
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) name = prefix + name;
  return name;
}

/// The atoms of one side of a domain: "(is_available onion_3)", in order, each once.
class Atoms {
 public:
  void add(std::string atom) {
    if (seen_.insert(atom).second) list_.push_back(std::move(atom));
  }
  bool has(const std::string& atom) const { return seen_.count(atom) > 0; }
  const std::vector<std::string>& list() const { return list_; }

 private:
  std::set<std::string> seen_;
  std::vector<std::string> list_;
};

/// What a form says of objects: the constants it declares and the atoms of an object.
class Form {
 public:
  Form(const Problem& problem, PddlForm form) : problem_(problem), form_(form) {
    if (form_ == PddlForm::ocp) {
      constant("air");
      constant("table");
    }
  }

  /// The atoms true of object i; its constants are declared.
  std::vector<std::string> atoms(std::size_t object) {
    if (form_ == PddlForm::foon) return {atom("is_available", object_constant(object))};
    const ObjectNode node = problem_.foon().object(object);
    const std::string self = label_constant(node.label);
    std::vector<std::string> out;
    bool placed = false;
    for (const auto& state : node.states) {
      if (state.related_object) {
        const std::string& relation = state.label;
        const std::string other =
            to_lower(*state.related_object) == "nothing" ? "air" : label_constant(*state.related_object);
        if (relation == "in") {
          out.push_back(atom("in", other, self));
          placed = true;
        } else if (relation == "on") {
          out.push_back(atom("on", other, self));
          out.push_back(atom("under", self, other));
          placed = true;
        } else if (relation == "under") {
          out.push_back(atom("under", self, other));
          placed = true;
        }
      } else if (is_physical_state(state.label)) {
        out.push_back(atom("is-" + state.label, self));
      }
      // What an object contains is in it: "bowl contains {water}" is (in bowl water), the
      // fact "water in [bowl]" gives, so that a goal such as a full bowl can be said.
      if (state.label == "contains" && state.ingredients) {
        for (const auto& ingredient : *state.ingredients) out.push_back(atom("in", self, label_constant(ingredient)));
      }
    }
    if (!placed) {
      out.push_back(atom("on", "table", self));
      out.push_back(atom("under", self, "table"));
    }
    return out;
  }

  const std::vector<std::string>& constants() const { return constants_; }

  /// One constant per label; two labels that give the same name get distinct ones, and
  /// none is the form's own air and table or a PDDL keyword: a label "table" is an object
  /// of its own (table_2), not the table every object without a place stands on.
  std::string label_constant(const std::string& label) {
    if (const auto found = label_names_.find(label); found != label_names_.end()) return found->second;
    const std::string base = starting_with_a_letter(pddl_name(label), "o_");
    std::string name = base;
    for (int n = 2; taken_.count(name) || reserved_names().count(name); ++n) name = base + "_" + std::to_string(n);
    taken_.insert(name);
    constant(name);
    label_names_.emplace(label, name);
    return name;
  }

 private:
  std::string constant(std::string name) {
    constants_.push_back(name);
    return name;
  }

  std::string object_constant(std::size_t object) {
    if (const auto found = object_names_.find(object); found != object_names_.end()) return found->second;
    const std::string name = starting_with_a_letter(pddl_name(object_words(problem_.foon().object(object))), "o_") +
                             "_" + std::to_string(object);
    object_names_.emplace(object, name);
    return constant(name);
  }

  const Problem& problem_;
  PddlForm form_;
  std::vector<std::string> constants_;
  std::map<std::size_t, std::string> object_names_;
  std::map<std::string, std::string> label_names_;
  std::set<std::string> taken_;
};

void write_atoms(std::string& out, const std::vector<std::string>& atoms, const char* margin) {
  for (const auto& atom : atoms) out += std::string(margin) + atom + "\n";
}

}  // namespace

std::string pddl_name(std::string_view label) {
  std::string name;
  bool gap = false;
  for (const char c : label) {
    const char lower = c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
    if ((lower >= 'a' && lower <= 'z') || (lower >= '0' && lower <= '9')) {
      if (gap && !name.empty()) name += '_';
      name += lower;
      gap = false;
    } else {
      gap = true;
    }
  }
  return name;
}

Pddl write_pddl(const Problem& problem, std::size_t goal, const std::vector<std::size_t>& units, PddlForm form,
                const std::string& name) {
  const Foon& foon = problem.foon();
  std::string domain_name = starting_with_a_letter(pddl_name(name), "foon_");
  if (reserved_names().count(domain_name)) domain_name = "foon_" + domain_name;
  Form objects(problem, form);
  std::string actions;
  for (const auto unit : units) {
    Atoms pre, post;
    std::set<std::string> changed;  // ocp: the constants of the outputs, whose old facts go
    for (const auto input : problem.explored_inputs(unit)) {
      for (auto& atom : objects.atoms(input)) pre.add(std::move(atom));
    }
    for (const auto output : problem.outputs(unit)) {
      if (problem.bare(output)) continue;  // retrieval never makes a bare object
      for (auto& atom : objects.atoms(output)) post.add(std::move(atom));
      if (form == PddlForm::ocp) changed.insert(objects.label_constant(foon.object(output).label));
    }
    const FunctionalUnit expanded = foon.unit(unit);
    std::vector<std::string> inputs, outputs;
    for (const auto& input : expanded.inputs) inputs.push_back(input.label);
    for (const auto& output : expanded.outputs) outputs.push_back(output.label);
    const std::string description = join(inputs, ", ") + " -> " + expanded.motion.label + " -> " + join(outputs, ", ");
    const std::string action = form == PddlForm::foon ? "functional_unit_" + std::to_string(unit)
                                                      : starting_with_a_letter(pddl_name(expanded.motion.label), "m_") +
                                                            "_" + std::to_string(unit);
    actions += "\n(:action " + action + "\n\t; " + comment_text(description) + "\n\t:parameters ()\n";
    actions += "\t:precondition (and\n";
    write_atoms(actions, pre.list(), "\t\t");
    actions += "\t)\n\t:effect (and\n";
    write_atoms(actions, post.list(), "\t\t");
    if (form == PddlForm::ocp) {
      // What the unit changed about its outputs no longer holds; inputs that are not among
      // the outputs (tools, say) keep what was true of them.
      for (const auto& atom : pre.list()) {
        if (post.has(atom)) continue;
        if (changed.count(subject_of(atom))) actions += "\t\t(not " + atom + ")\n";
      }
    }
    actions += "\t)\n)\n";
  }
  std::vector<std::string> goal_atoms = objects.atoms(goal);
  // The kitchen: what of it the steps take (and the goal, when the kitchen holds it).
  std::set<std::size_t> taken;
  for (const auto unit : units) {
    for (const auto input : problem.explored_inputs(unit)) taken.insert(input);
  }
  taken.insert(goal);
  Atoms init;
  for (const auto object : taken) {
    if (!problem.in_kitchen(object)) continue;
    for (auto& atom : objects.atoms(object)) init.add(std::move(atom));
  }
  Pddl pddl;
  std::string& d = pddl.domain;
  d = "; written by foon-retrieve --format pddl (" + std::string(form == PddlForm::foon ? "foon" : "ocp") +
      " form)\n(define (domain " + domain_name + ")\n(:requirements :strips :typing)\n";
  d += form == PddlForm::foon ? "(:types object_node)\n(:constants\n" : "(:types item)\n(:constants\n";
  const char* type = form == PddlForm::foon ? " - object_node\n" : " - item\n";
  for (const auto& constant : objects.constants()) d += "\t" + constant + type;
  d += ")\n(:predicates\n";
  d += form == PddlForm::foon
           ? "\t(is_available ?obj - object_node)\n"
           : "\t(in ?a - item ?b - item)\n\t(on ?a - item ?b - item)\n\t(under ?a - item ?b - item)\n";
  if (form == PddlForm::ocp) {
    for (const char* state : physical_states) {
      d += std::string("\t(is-") + state + " ?a - item)\n";
    }
  }
  d += ")\n" + actions + ")\n";
  std::string& p = pddl.problem;
  p = "(define (problem " + domain_name + "_problem)\n(:domain " + domain_name + ")\n(:init\n";
  write_atoms(p, init.list(), "\t");
  p += ")\n(:goal (and\n";
  write_atoms(p, goal_atoms, "\t");
  p += "))\n)\n";
  return pddl;
}

}  // namespace foon::search
