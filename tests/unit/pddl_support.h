#pragma once
// A small PDDL reader for the tests: enough of the language to check what
// foon-retrieve --format pddl writes (constants, parameterless actions, init and goal).

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace foon::testing {

struct Sexp {
  std::string atom;  ///< a symbol, or "" for a list
  std::vector<Sexp> items;
  bool is_list() const { return atom.empty(); }
  /// "(is_available x)" for an atom list.
  std::string text() const {
    if (!is_list()) return atom;
    std::string out = "(";
    for (std::size_t i = 0; i < items.size(); ++i) out += (i ? " " : "") + items[i].text();
    return out + ")";
  }
};

inline Sexp parse_sexp(const std::string& text) {
  std::vector<Sexp> stack(1);
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == ';') {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
    } else if (c == '(') {
      stack.emplace_back();
      ++i;
    } else if (c == ')') {
      if (stack.size() < 2) throw std::runtime_error("unbalanced ')'");
      Sexp done = std::move(stack.back());
      stack.pop_back();
      stack.back().items.push_back(std::move(done));
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
    } else {
      const std::size_t end = text.find_first_of(" \t\r\n()", i);
      Sexp symbol;
      symbol.atom = text.substr(i, end - i);
      stack.back().items.push_back(std::move(symbol));
      i = end;
    }
  }
  if (stack.size() != 1 || stack[0].items.size() != 1) throw std::runtime_error("not one balanced expression");
  return stack[0].items[0];
}

struct PddlAction {
  std::string name;
  std::vector<std::string> pre, add, del;
};

struct PddlTask {
  std::set<std::string> constants;
  std::vector<PddlAction> actions;
  std::vector<std::string> init, goal;
};

/// The atoms of "(and a b (not c))": a and b into plus, c into minus.
inline void atoms_of(const Sexp& formula, std::vector<std::string>& plus, std::vector<std::string>* minus) {
  if (formula.is_list() && !formula.items.empty() && formula.items[0].atom == "and") {
    for (std::size_t i = 1; i < formula.items.size(); ++i) atoms_of(formula.items[i], plus, minus);
  } else if (formula.is_list() && !formula.items.empty() && formula.items[0].atom == "not" && minus) {
    minus->push_back(formula.items.at(1).text());
  } else {
    plus.push_back(formula.text());
  }
}

inline PddlTask read_pddl(const std::string& domain, const std::string& problem) {
  PddlTask task;
  for (const Sexp& part : parse_sexp(domain).items) {
    if (!part.is_list() || part.items.empty()) continue;
    if (part.items[0].atom == ":constants") {
      for (std::size_t i = 1; i < part.items.size(); ++i) {
        if (part.items[i].atom == "-") {
          ++i;  // the type
        } else {
          task.constants.insert(part.items[i].atom);
        }
      }
    } else if (part.items[0].atom == ":action") {
      PddlAction action;
      action.name = part.items.at(1).atom;
      for (std::size_t i = 2; i + 1 < part.items.size(); i += 2) {
        if (part.items[i].atom == ":precondition") atoms_of(part.items[i + 1], action.pre, nullptr);
        if (part.items[i].atom == ":effect") atoms_of(part.items[i + 1], action.add, &action.del);
      }
      task.actions.push_back(std::move(action));
    }
  }
  for (const Sexp& part : parse_sexp(problem).items) {
    if (!part.is_list() || part.items.empty()) continue;
    if (part.items[0].atom == ":init") {
      for (std::size_t i = 1; i < part.items.size(); ++i) task.init.push_back(part.items[i].text());
    } else if (part.items[0].atom == ":goal") {
      atoms_of(part.items.at(1), task.goal, nullptr);
    }
  }
  return task;
}

}  // namespace foon::testing
