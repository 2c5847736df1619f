// foon.Retriever and foon.TaskTree: foon-retrieve's searches, answers and outputs
// (docs/python.md).

#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/present/tree_page.h"
#include "foon/query/answer.h"
#include "foon/query/goals.h"
#include "foon/query/report.h"
#include "foon/query/search_request.h"
#include "foon/search/search.h"
#include "python/bindings.h"
#include "python/objects.h"

namespace foon::python {

namespace {

/// What a Retriever holds, shared with the trees it gave: made once, then only read, so
/// that any number of threads may search it at once (search::Problem).
struct RetrieverState {
  SharedFoon foon;  ///< in its own object model (own_object_model), in which kitchens and goals are found
  std::vector<AssignmentObject> kitchen;
  std::set<std::string> utensils;
  std::map<std::string, double> motion_rates;
  std::unique_ptr<const search::Problem> problem;
  bool rates_given = false;  ///< by motions, or by the FOON's own units: what assist weighs steps by
};

/// foon.TaskTree: an answer, with the goal it answers and the retriever it came from (the
/// answer refers to both).
struct PyTaskTree {
  std::shared_ptr<const RetrieverState> state;
  std::unique_ptr<retrieve::ResolvedGoal> goal;
  retrieve::Answer answer;

  const search::Problem& problem() const { return answer.problem_in(*state->problem); }
  /// The steps in execution order when the tree has one, else in the method's order.
  const std::vector<std::size_t>& steps() const {
    return answer.check.executable ? answer.check.execution_order : answer.result.units;
  }
};

/// foon.NoTree: the answer for a goal that no tree makes (the search's outcome is not
/// found), so that no one takes it for a tree: what the tool writes for it, and why.
struct PyNoTree : PyTaskTree {};

/// foon.Retriever.
struct PyRetriever {
  std::shared_ptr<const RetrieverState> state;
};

/// A kitchen as a path or as a list of foon.Object.
std::vector<AssignmentObject> kitchen_of(const py::handle& kitchen, std::vector<Diagnostic>& diagnostics) {
  if (py::isinstance<py::str>(kitchen) || py::isinstance<py::bytes>(kitchen) ||
      !py::isinstance<py::iterable>(kitchen)) {
    const std::string path = path_of(kitchen);
    const py::gil_scoped_release released;
    return read_object_list(path, diagnostics);
  }
  std::vector<AssignmentObject> objects;
  for (const auto& item : kitchen) {
    if (!py::isinstance<PyObjectNode>(item)) throw py::type_error("kitchen: a path or a list of foon.Object");
    objects.push_back(kitchen_spelled(to_kitchen_object(item.cast<const PyObjectNode&>().node)));
  }
  return objects;
}

/// Motion success rates as a path (motion.txt) or a dict of motion -> rate.
std::map<std::string, double> rates_of(const py::handle& motions, std::vector<Diagnostic>& diagnostics) {
  if (motions.is_none()) return {};
  if (py::isinstance<py::dict>(motions)) {
    std::map<std::string, double> rates;
    for (const auto& [motion, rate] : motions.cast<py::dict>()) {
      const std::string label = text_argument(motion, "motions: each motion");
      const double value = number_argument(rate, "motions: the rate of '" + label + "'");
      if (!(value >= 0 && value <= 1)) {
        throw py::value_error("motions: the rate of '" + label + "' is not between 0 and 1");
      }
      rates[kitchen_spelling(label)] = value;
    }
    return rates;
  }
  const std::string path = path_of(motions);
  const py::gil_scoped_release released;
  return read_motion_rates(path, diagnostics);
}

/// Utensils as a path (utensils.txt) or an iterable of labels.
std::set<std::string> utensils_of(const py::handle& utensils, std::vector<Diagnostic>& diagnostics) {
  if (utensils.is_none()) return {};
  if (py::isinstance<py::str>(utensils) || py::isinstance<py::bytes>(utensils) ||
      !py::isinstance<py::iterable>(utensils)) {
    const std::string path = path_of(utensils);
    const py::gil_scoped_release released;
    return read_utensils(path, diagnostics);
  }
  std::set<std::string> labels;
  for (const auto& label : utensils) labels.insert(kitchen_spelling(text_argument(label, "utensils: each utensil")));
  return labels;
}

PyRetriever make_retriever(const py::handle& foon_given, const py::handle& kitchen, const py::handle& motions,
                           const py::handle& utensils) {
  if (!py::isinstance<PyFoon>(foon_given)) {
    throw py::type_error("foon: a foon.Foon (foon.read(path) gives one), not " + type_name(foon_given));
  }
  const PyFoon& foon = foon_given.cast<const PyFoon&>();
  auto state = std::make_shared<RetrieverState>();
  std::vector<Diagnostic> diagnostics;
  state->kitchen = kitchen_of(kitchen, diagnostics);
  state->motion_rates = rates_of(motions, diagnostics);
  state->utensils = utensils_of(utensils, diagnostics);
  report(diagnostics);
  const py::gil_scoped_release released;
  if (const ObjectModel model = own_object_model(*foon.foon); foon.foon->model() == model) {
    state->foon = foon.foon;
  } else {  // a copy whose objects are in the FOON's own model (set_model makes its index again)
    auto copy = std::make_shared<Foon>(*foon.foon);
    copy->set_model(model);
    state->foon = std::move(copy);
  }
  state->problem =
      std::make_unique<const search::Problem>(*state->foon, state->kitchen, state->utensils, state->motion_rates);
  state->rates_given = !state->motion_rates.empty() || retrieve::has_own_success_rates(*state->foon);
  return PyRetriever{std::move(state)};
}

search::Method method_named(const std::string& name) {
  const auto method = search::parse_method(name);
  if (method) return *method;
  std::string names;
  for (const auto& info : search::methods()) {
    names += std::string(names.empty() ? "" : ", ") + info.name;
    if (!info.alias.empty()) names += " (" + info.alias + ")";
  }
  throw py::value_error("method: '" + name + "' is not one of " + names);
}

/// A goal as --goal takes a label, or as a goals file gives an object, spelled alike.
retrieve::GoalRequest goal_request(const py::handle& goal, bool any) {
  retrieve::GoalRequest request;
  request.place = "goal";
  request.any = any;
  request.asker = retrieve::Asker::python;
  if (py::isinstance<py::str>(goal)) {
    request.object.label = kitchen_spelling(text_argument(goal, "goal"));
    request.label_only = true;
  } else if (py::isinstance<PyObjectNode>(goal)) {
    request.object = kitchen_spelled(to_kitchen_object(goal.cast<const PyObjectNode&>().node));
  } else {
    throw py::type_error("goal: a label (str) or a foon.Object");
  }
  return request;
}

/// retrieve()'s keyword arguments as Python gave them, each checked in its own words.
struct SearchArguments {
  const py::handle &method, &substitute, &assist, &time_limit, &cost;
};

/// An int argument that counts (not a bool, which Python counts as one); one past what a
/// count holds is given as the most a count holds, which the request's check refuses.
std::optional<std::size_t> count_argument(const py::handle& value, const std::string& what) {
  if (value.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value)) {
    throw py::type_error(what + " is a number of steps (int) or None, not " + type_name(value));
  }
  const auto number = value.cast<py::int_>();
  constexpr auto most = std::numeric_limits<std::size_t>::max();
  if (number < py::int_(0) || number > py::int_(most)) return most;
  return number.cast<std::size_t>();
}

/// The keyword arguments as a library request, checked by the library (retrieve::checked)
/// as foon-retrieve's options are, in Python's words; its RequestError is a ValueError.
retrieve::SearchRequest search_request(const SearchArguments& given) {
  const std::string method_name = text_argument(given.method, "method");
  const bool substitute = flag_argument(given.substitute, "substitute");
  const std::optional<std::size_t> assist = count_argument(given.assist, "assist");
  const std::optional<double> time_limit =
      given.time_limit.is_none() ? std::nullopt : std::optional(number_argument(given.time_limit, "time_limit"));
  const std::optional<std::string> cost =
      given.cost.is_none() ? std::nullopt : std::optional(text_argument(given.cost, "cost"));
  retrieve::SearchRequest request;
  request.methods = {method_named(method_name)};
  request.substitute = substitute;
  if (cost && *cost != "steps" && *cost != "success") {
    throw py::value_error("cost: 'steps' or 'success', not '" + *cost + "'");
  }
  request.cost_given = cost.has_value();
  request.options.cost = cost == "success" ? search::Cost::success : search::Cost::steps;
  // None, as 0, is no limit (the argument's default is the tool's).
  request.options.time_limit = time_limit.value_or(0);
  request.assist = assist;
  return retrieve::checked(std::move(request), retrieve::keyword_spelling);
}

/// The goal resolved and answered: what runs without the GIL.
PyTaskTree answer(const std::shared_ptr<const RetrieverState>& state, const retrieve::GoalRequest& goal,
                  const retrieve::SearchRequest& how) {
  PyTaskTree tree;
  tree.state = state;
  auto resolved = retrieve::resolve_goals(*state->foon, {goal}, state->problem.get());
  tree.goal = std::make_unique<retrieve::ResolvedGoal>(std::move(resolved.front()));
  if (tree.goal->object) {
    const retrieve::SearchInputs inputs{state->kitchen, state->utensils, state->motion_rates};
    const retrieve::AnswerRequest request{how.methods.front(), how.options, how.assist, how.substitute, inputs};
    tree.answer = tree.goal->request.any ? retrieve::answer_any(*state->problem, *tree.goal, request)
                                         : retrieve::answer_goal(*state->problem, *tree.goal, request);
  }
  return tree;
}

/// The answer handed to Python: a TaskTree, or a NoTree when no tree was found; a goal that
/// has no object node raises, a note warns.
py::object handed_over(PyTaskTree tree) {
  if (!tree.goal->object) throw py::value_error(tree.goal->problem);
  if (!tree.goal->note.empty()) warn(tree.goal->note);
  if (tree.answer.result.outcome == search::SearchResult::Outcome::found) return py::cast(std::move(tree));
  return py::cast(PyNoTree{std::move(tree)});
}

/// As foon-retrieve refuses --assist with no success rate anywhere.
void refuse_assist_without_rates(const RetrieverState& state, const retrieve::SearchRequest& how) {
  if (const auto problem = retrieve::success_rates_problem(how, state.rates_given, retrieve::keyword_spelling)) {
    throw py::value_error(*problem);
  }
}

py::object retrieve_goal(const PyRetriever& retriever, const py::handle& goal, const py::handle& method,
                         const py::handle& substitute, const py::handle& assist, const py::handle& time_limit,
                         const py::handle& cost, const py::handle& any) {
  const retrieve::GoalRequest request = goal_request(goal, flag_argument(any, "any"));
  const retrieve::SearchRequest how = search_request({method, substitute, assist, time_limit, cost});
  refuse_assist_without_rates(*retriever.state, how);
  PyTaskTree tree;
  {
    const py::gil_scoped_release released;
    tree = answer(retriever.state, request, how);
  }
  return handed_over(std::move(tree));
}

/// Many goals by one method: the GIL released once for them all, so that threads each
/// answering a batch share little but the FOON.
py::list retrieve_goals(const PyRetriever& retriever, const py::handle& goals, const py::handle& method,
                        const py::handle& substitute, const py::handle& assist, const py::handle& time_limit,
                        const py::handle& cost, const py::handle& any) {
  if (py::isinstance<py::str>(goals)) throw py::type_error("goals: a list of labels or foon.Object, not one label");
  if (!py::isinstance<py::iterable>(goals)) {
    throw py::type_error("goals: a list of labels or foon.Object, not " + type_name(goals));
  }
  const bool any_of_them = flag_argument(any, "any");
  std::vector<retrieve::GoalRequest> requests;
  for (const auto& goal : goals) requests.push_back(goal_request(goal, any_of_them));
  const retrieve::SearchRequest how = search_request({method, substitute, assist, time_limit, cost});
  refuse_assist_without_rates(*retriever.state, how);
  std::vector<PyTaskTree> trees(requests.size());
  {
    const py::gil_scoped_release released;
    for (std::size_t i = 0; i < requests.size(); ++i) trees[i] = answer(retriever.state, requests[i], how);
  }
  py::list answers;
  for (auto& tree : trees) answers.append(handed_over(std::move(tree)));
  return answers;
}

/// What a TaskTree and a NoTree both have: the goal and method, the verdict, and the
/// documents foon-retrieve writes.
template <class Result>
void bind_answer(py::class_<Result>& result) {
  result.def_property_readonly("method", [](const Result& t) { return search::method_info(t.answer.method).name; })
      .def_property_readonly("goal", [](const Result& t) { return t.goal->name; })
      .def_property_readonly(
          "goal_object",
          [](const Result& t) { return PyObjectNode{t.problem().foon().object(t.answer.goal_object())}; },
          "The object node the tree makes (of several that match the goal, the one taken).")
      .def_property_readonly(
          "verdict", [](const Result& t) { return t.answer.verdict(t.problem()); },
          "One line for people, as foon-retrieve's note: 'executable, 7 steps, the fewest (proved)'.")
      .def_property_readonly(
          "seconds", [](const Result& t) { return t.answer.seconds; },
          "What the search and its checks took, in the library (the JSON's statistics.seconds).")
      .def(
          "to_json", [](const Result& t) { return retrieve::json_text(t.problem(), t.answer); },
          py::call_guard<py::gil_scoped_release>(), "The document foon-retrieve --format json writes.")
      .def(
          "to_text",
          [](const Result& t, const std::string& order) {
            if (order != "reference" && order != "execution") {
              throw py::value_error("order: 'reference' or 'execution', not '" + order + "'");
            }
            const py::gil_scoped_release released;
            return retrieve::course_text(
                t.problem(), t.answer, order == "execution" ? retrieve::Order::execution : retrieve::Order::reference);
          },
          py::arg("order") = "reference",
          "The course's task-tree text, as foon-retrieve writes it (--order: the method's reference order, or an "
          "order it can be done in; for no tree, the verdict as a comment).")
      .def(
          "to_plan", [](const Result& t) { return retrieve::plan_text(t.problem(), t.answer); },
          py::call_guard<py::gil_scoped_release>(), "The steps for people, as foon-retrieve --format plan writes them.")
      .def(
          "_repr_html_",
          [](const Result& t) -> std::optional<std::string> {
            if (t.answer.assist_mode) return std::nullopt;  // as --assist: no page (a notebook shows repr)
            const py::gil_scoped_release released;          // Graphviz draws the tree
            return retrieve::tree_page(t.problem(), t.answer, "");
          },
          "The tree page (foon-retrieve --format html), for notebooks; None with assist, as the tool writes none.");
}

std::vector<PyObjectNode> objects_of(const search::Problem& problem, const std::vector<std::size_t>& objects) {
  std::vector<PyObjectNode> nodes;
  nodes.reserve(objects.size());
  for (const auto object : objects) nodes.push_back(PyObjectNode{problem.foon().object(object)});
  return nodes;
}

}  // namespace

void bind_retriever(py::module_& module) {
  py::class_<retrieve::Substitution>(module, "Substitution", "A label the kitchen lacks, and the one used instead.")
      .def_readonly("needed", &retrieve::Substitution::needed)
      .def_readonly("used", &retrieve::Substitution::used)
      .def("__repr__",
           [](const retrieve::Substitution& s) { return "<foon.Substitution " + s.used + " for " + s.needed + ">"; });

  py::class_<PyTaskTree> task_tree(module, "TaskTree",
                                   "A task tree: the units that make a goal from the kitchen, as foon-retrieve gives "
                                   "it. A goal without one is answered by a NoTree.");
  bind_answer(task_tree);
  task_tree.def("__len__", [](const PyTaskTree& t) { return t.answer.result.units.size(); })
      .def_property_readonly(
          "steps",
          [](const PyTaskTree& t) {
            std::vector<PyUnit> units;
            for (const std::size_t unit : t.steps()) units.push_back(unit_of(t.problem().foon(), unit));
            return units;
          },
          "Its units, in an order they can be done in (when it is executable), but those left out.")
      .def_property_readonly(
          "left_out",
          [](const PyTaskTree& t) {
            std::vector<PyUnit> units;
            units.reserve(t.answer.check.left_out.size());
            for (const std::size_t unit : t.answer.check.left_out) units.push_back(unit_of(t.problem().foon(), unit));
            return units;
          },
          "The units of the tree the goal does not need and that cannot run: it is executable without them, and "
          "steps leaves them out (the JSON's left_out).")
      .def_property_readonly(
          "found", [](const PyTaskTree&) { return true; }, "True: a NoTree is what answers a goal without a tree.")
      .def_property_readonly("executable", [](const PyTaskTree& t) { return t.answer.executable(); })
      .def_property_readonly(
          "proved", [](const PyTaskTree& t) { return t.answer.result.proved; },
          "optimal: no tree is cheaper (False when the time limit stopped the search).")
      .def_property_readonly("substitutions", [](const PyTaskTree& t) { return t.answer.substitutions(); })
      .def(
          "to_clips", [](const PyTaskTree& t) { return retrieve::clips_text(t.problem(), t.answer); },
          py::call_guard<py::gil_scoped_release>(),
          "The CSV foon-retrieve --format clips writes: a row for each step and each video it was seen in.")
      .def("__repr__", [](const PyTaskTree& t) {
        return "<foon.TaskTree " + t.goal->name + " by " + search::method_info(t.answer.method).name + ": " +
               t.answer.verdict(t.problem()) + ">";
      });

  py::class_<PyNoTree> no_tree(module, "NoTree",
                               "What answers a goal that no tree makes: why, in the tool's words and as objects. "
                               "It is false, has no steps, and writes what foon-retrieve writes for it.");
  bind_answer(no_tree);
  no_tree.def("__bool__", [](const PyNoTree&) { return false; })
      .def_property_readonly("found", [](const PyNoTree&) { return false; })
      .def_property_readonly("executable", [](const PyNoTree&) { return false; })
      .def_property_readonly(
          "proved", [](const PyNoTree& t) { return t.answer.result.outcome == search::SearchResult::Outcome::no_tree; },
          "True when there is no tree; False when a limit (--time-limit, --max-depth) stopped the search first.")
      .def_property_readonly(
          "lacking", [](const PyNoTree& t) { return objects_of(t.problem(), t.answer.lacking(t.problem())); },
          "What the kitchen lacks, and no unit makes, on the way to the goal (the JSON's lacking).")
      .def_property_readonly(
          "loop", [](const PyNoTree& t) { return objects_of(t.problem(), t.answer.loop(t.problem())); },
          "When the kitchen lacks nothing on the way: a loop every way leans on, each object needing the next (the "
          "JSON's loop).")
      .def("__repr__", [](const PyNoTree& t) {
        return "<foon.NoTree " + t.goal->name + " by " + search::method_info(t.answer.method).name + ": " +
               t.answer.verdict(t.problem()) + ">";
      });

  py::class_<PyRetriever>(
      module, "Retriever",
      "Task trees from one FOON and one kitchen. Made once, it may answer any number of goals, from any "
      "number of threads at once.")
      .def(py::init(&make_retriever), py::arg("foon"), py::arg("kitchen"), py::arg("motions") = py::none(),
           py::arg("utensils") = py::none(),
           "kitchen: a path (JSON or YAML) or a list of foon.Object; motions: a path (motion.txt) or a dict of "
           "success rates; utensils: a path (utensils.txt) or labels.")
      .def("retrieve", &retrieve_goal, py::arg("goal"), py::arg("method") = "optimal", py::arg("substitute") = false,
           py::arg("assist") = py::none(), py::arg("time_limit") = retrieve::default_time_limit,
           py::arg("cost") = py::none(), py::arg("any") = false,
           "A task tree for the goal (a label, or a foon.Object with at least these states) by the method (any "
           "name or alias foon-retrieve --method takes). Of several matching objects, the one marked as the goal, "
           "else one the kitchen can make, is taken (a warning says which); any=True takes the one with the best "
           "tree (as --any), and goal_object says which. A goal no tree makes gets a foon.NoTree, which says why. "
           "Raises ValueError when no object node matches the goal.")
      .def("retrieve_many", &retrieve_goals, py::arg("goals"), py::arg("method") = "optimal",
           py::arg("substitute") = false, py::arg("assist") = py::none(),
           py::arg("time_limit") = retrieve::default_time_limit, py::arg("cost") = py::none(), py::arg("any") = false,
           "retrieve() for each goal, by one method, in one call (the GIL released once for them all); the time "
           "limit is each goal's.");

  module.def(
      "methods",
      [] {
        std::vector<std::string> names;
        for (const auto& info : search::methods()) names.push_back(info.name);
        return names;
      },
      "Every method's name, in the order of the paper's Table I, then ours.");
}

}  // namespace foon::python
