// foon.Foon, foon.Unit, foon.Object and foon.Source; reading, writing, merging and
// annotating (docs/python.md).

#include "python/objects.h"

#include <pybind11/stl.h>

#include "foon/annotation/annotation.h"
#include "foon/annotation/draft_marks.h"
#include "foon/core/demonstration.h"
#include "foon/formats/formats.h"
#include "foon/formats/kitchen.h"
#include "foon/formats/label_rule.h"
#include "foon/formats/writers.h"
#include "foon/merge/merge.h"
#include "foon/util/atomic_file.h"
#include "foon/util/file_bytes.h"
#include "python/bindings.h"

namespace foon::python {

namespace {

ObjectModel model_named(const std::string& name) {
  const auto model = parse_object_model(name);
  if (!model) throw py::value_error("model: '" + name + "' is not one of level1, level2, level3, assignment");
  return *model;
}

PyFoon read(const py::handle& path_given, const std::string& model_name) {
  const std::string path = path_of(path_given);
  const ObjectModel model = model_named(model_name);
  ReadResult read;
  {
    const py::gil_scoped_release released;
    recover_from_truncated_mappings();  // a file truncated under the reader raises, as the tools exit 3
    read = read_file(path, model);
  }
  report(read.diagnostics);
  return PyFoon{std::make_shared<const Foon>(std::move(read.foon)), path, std::move(read.diagnostics), nullptr};
}

void write(const PyFoon& foon, const py::handle& path_given, const std::optional<std::string>& format_name,
           const std::optional<std::string>& pack_index) {
  const std::string path = path_of(path_given);
  Format format = format_for_path(path);
  if (format_name) {
    const auto named = parse_format(*format_name);
    if (!named) {
      std::string names;
      for (const auto& info : formats()) names += std::string(names.empty() ? "" : ", ") + info.name;
      throw py::value_error("format: '" + *format_name + "' is not one of " + names);
    }
    format = *named;
  }
  // None: the FOON's own model, as foon-merge's default (the one retrieval searches it in).
  const ObjectModel index_model = pack_index ? model_named(*pack_index) : own_object_model(*foon.foon);
  const py::gil_scoped_release released;
  // A pack holds its index, in the model asked for (foon-merge's --pack-index): the
  // FOON's own, or a copy's made again in that model.
  const Foon* written = foon.foon.get();
  std::optional<Foon> in_index_model;
  if (format == Format::pack && foon.foon->model() != index_model) {
    in_index_model.emplace(*foon.foon);
    in_index_model->set_model(index_model);
    written = &*in_index_model;
  }
  Vocabulary vocabulary = foon.vocabulary ? *foon.vocabulary : Vocabulary{};
  if (format == Format::lab || format == Format::json) assign_ids(*written, format, vocabulary);
  WriteOptions options;
  options.vocabulary = &vocabulary;
  OutputSet outputs;
  outputs.add(path, [&](const OutputSet::Sink& sink) { write_foon(*written, format, options, sink); });
  outputs.commit();
}

std::vector<PyObjectNode> read_objects(const py::handle& path_given) {
  const std::string path = path_of(path_given);
  std::vector<Diagnostic> diagnostics;
  std::vector<AssignmentObject> objects;
  {
    const py::gil_scoped_release released;
    objects = read_object_list(path, diagnostics);
  }
  report(diagnostics);
  std::vector<PyObjectNode> result;
  result.reserve(objects.size());
  for (const auto& object : objects) result.push_back(PyObjectNode{from_assignment_object(object)});
  return result;
}

PyFoon merge(const py::sequence& inputs, const py::object& labels, const std::string& model_name, bool normalise,
             bool drafts) {
  merge::MergeOptions options;
  options.model = model_named(model_name);
  options.normalise = normalise;
  options.drafts = drafts;
  std::vector<Diagnostic> setup;
  if (!labels.is_none()) {
    const std::string path = path_of(labels);
    const py::gil_scoped_release released;
    options.rules = merge::read_label_rules(path, setup);
  }
  report(setup);
  // Paths are read by the merge itself; Foons given are merged as they are.
  if (py::isinstance<py::str>(inputs) || py::isinstance<py::bytes>(inputs)) {
    throw py::type_error("merge: inputs is a list of paths or foon.Foon objects, not one path");
  }
  std::vector<std::string> paths, names;
  std::vector<SharedFoon> given;
  for (const auto& input : inputs) {
    if (py::isinstance<PyFoon>(input)) {
      const auto& foon = input.cast<const PyFoon&>();
      given.push_back(foon.foon);
      names.push_back(foon.name);
    } else {
      paths.push_back(path_of(input));
      names.push_back(paths.back());
    }
  }
  if (!paths.empty() && !given.empty()) {
    throw py::type_error("merge: give paths or foon.Foon objects, not both (read the paths with foon.read)");
  }
  merge::MergeResult merged;
  {
    const py::gil_scoped_release released;
    if (given.empty()) {
      recover_from_truncated_mappings();
      merged = merge::merge_files(paths, options);
    } else {
      std::vector<const Foon*> foons;
      for (const auto& foon : given) foons.push_back(foon.get());
      merged = merge::merge_foons(foons, names, options);
    }
  }
  report(merged.diagnostics);
  auto vocabulary = std::make_shared<const Vocabulary>(merge::vocabulary_of(merged, options.index));
  return PyFoon{std::make_shared<const Foon>(std::move(merged.foon)), "<merge>", std::move(merged.diagnostics),
                std::move(vocabulary)};
}

PyFoon annotate(const py::handle& path_given, const py::handle& vocabulary_given, bool drafts) {
  const std::string path = path_of(path_given);
  const std::string vocabulary = vocabulary_given.is_none() ? std::string() : path_of(vocabulary_given);
  annotate::AnnotationResult result;
  std::vector<Diagnostic> setup;
  std::string error;
  {
    const py::gil_scoped_release released;
    const annotate::KnownLabels known = annotate::labels_to_check(path, vocabulary, setup);
    const auto text = count_errors(setup) == 0 ? FileBytes::open(path, error, FileBytes::most_small) : nullptr;
    if (text) result = annotate::read_annotation(text->view(), path, known);
  }
  report(setup);
  if (!error.empty()) report({Diagnostic{path, 0, 0, Severity::error, error}});
  report(result.diagnostics);
  // A draft is converted only when asked, as foon-annotate --drafts.
  if (!drafts) {
    if (const auto refused = annotate::draft_refusal(*result.annotation)) report({*refused});
  }
  Foon subgraph = annotate::to_subgraph(*result.annotation);
  return PyFoon{std::make_shared<const Foon>(std::move(subgraph)), path, std::move(result.diagnostics), nullptr};
}

/// Iterates a FOON's units, expanding one at a time.
struct UnitIterator {
  SharedFoon foon;
  std::size_t next = 0;
};

std::vector<std::string> state_texts(const ObjectNode& node) {
  std::vector<std::string> texts;
  texts.reserve(node.states.size());
  for (const auto& state : node.states) texts.push_back(state_text(state));
  return texts;
}

/// The call that builds the object: its plain states, then what it holds and what holds it
/// (the course's rule, as the constructor takes them).
std::string object_repr(const ObjectNode& node) {
  const auto quoted = [](const auto& value) { return py::repr(py::cast(value)).template cast<std::string>(); };
  std::vector<std::string> plain;
  for (const auto& state : node.states) {
    if (state.is_plain()) plain.push_back(state.label);
  }
  const auto extras = assignment_extras(node);
  std::string text = "foon.Object(" + quoted(node.label);
  if (!plain.empty()) text += ", states=" + quoted(plain);
  if (extras.ingredients && !extras.ingredients->empty()) text += ", ingredients=" + quoted(*extras.ingredients);
  if (extras.container) text += ", container=" + quoted(*extras.container);
  if (node.in_motion()) text += ", in_motion=True";
  return text + ")";
}

}  // namespace

PyUnit unit_of(const Foon& foon, std::size_t unit) {
  return PyUnit{foon.unit(unit)};
}

void bind_objects(py::module_& module) {
  py::class_<PyObjectNode>(module, "Object",
                           "An object in a state: a node of a unit, or an item of a kitchen or a goals file.")
      .def(py::init([](const std::string& label, const std::vector<std::string>& states,
                       const std::vector<std::string>& ingredients, const std::optional<std::string>& container,
                       bool in_motion) {
             const auto check = [](const char* what, const std::string& text) {
               if (const auto fault = field_fault(text)) throw py::value_error(std::string(what) + ": " + *fault);
             };
             check("label", label);
             for (const auto& state : states) check("states", state);
             for (const auto& ingredient : ingredients) check("ingredients", ingredient);
             if (container) check("container", *container);
             ObjectNode node = from_assignment_object({label, states, ingredients, container});
             if (in_motion) node.motion_flag = 1;
             return PyObjectNode{std::move(node)};
           }),
           py::arg("label"), py::arg("states") = std::vector<std::string>{},
           py::arg("ingredients") = std::vector<std::string>{}, py::arg("container") = py::none(),
           py::arg("in_motion") = false,
           "An object as a kitchen or a goals file gives one: its label, its plain states, what it holds "
           "and what holds it.")
      .def_property_readonly("label", [](const PyObjectNode& o) { return o.node.label; })
      .def_property_readonly(
          "states", [](const PyObjectNode& o) { return state_texts(o.node); },
          "Every state as FOON text writes it: 'chopped', 'in [bowl]', 'contains {salt,pepper}'.")
      .def_property_readonly(
          "ingredients",
          [](const PyObjectNode& o) {
            const auto extras = assignment_extras(o.node);
            return extras.ingredients ? *extras.ingredients : std::vector<std::string>{};
          },
          "The ingredients of its last state that lists some.")
      .def_property_readonly(
          "container",
          [](const PyObjectNode& o) {
            const auto extras = assignment_extras(o.node);
            return extras.container ? std::optional<std::string>(*extras.container) : std::nullopt;
          },
          "The related object of its last state that has one ('bowl' for 'in [bowl]'), or None.")
      .def_property_readonly("in_motion", [](const PyObjectNode& o) { return o.node.in_motion(); })
      .def_property_readonly(
          "goal", [](const PyObjectNode& o) { return o.node.is_goal(); }, "Marked as a goal ('!' in FOON text).")
      .def(
          "__eq__", [](const PyObjectNode& a, const PyObjectNode& b) { return a.node == b.node; }, py::is_operator())
      .def("__repr__", [](const PyObjectNode& o) { return object_repr(o.node); });

  py::class_<Provenance>(module, "Source",
                         "One demonstration of a unit: where it was written down (a file, the line of its first "
                         "object), the video it was seen in and when.")
      .def_readonly("file", &Provenance::file)
      .def_readonly("line", &Provenance::line)
      .def_readonly("video", &Provenance::video, "The video id (the annotation's, or the file's name).")
      .def_property_readonly(
          "video_source", [](const Provenance& s) { return demonstration_of(s).video; },
          "The video's URL or file, as the annotation or the subgraph's '# Source:' line gives it; else the file.")
      .def_readonly("time_fields", &Provenance::time_fields, "The motion's time fields there, as written.")
      .def_property_readonly(
          "start", [](const Provenance& s) { return demonstration_of(s).start; }, "As written; None: not known.")
      .def_property_readonly("end", [](const Provenance& s) { return demonstration_of(s).end; })
      .def_property_readonly(
          "start_s", [](const Provenance& s) { return demonstration_of(s).start_s; }, "In seconds; None: not known.")
      .def_property_readonly("end_s", [](const Provenance& s) { return demonstration_of(s).end_s; })
      .def_property_readonly(
          "at", [](const Provenance& s) { return demonstration_of(s).at(); }, "'file:line'.")
      .def("__repr__",
           [](const Provenance& s) { return "<foon.Source " + s.file + ":" + std::to_string(s.line) + ">"; });

  py::class_<PyUnit>(module, "Unit", "A functional unit: input objects -> motion -> output objects.")
      .def_property_readonly("motion", [](const PyUnit& u) { return u.unit.motion.label; })
      .def_property_readonly("inputs", [](const PyUnit& u) { return objects_of(u.unit.inputs); })
      .def_property_readonly("outputs", [](const PyUnit& u) { return objects_of(u.unit.outputs); })
      .def_property_readonly("sources", [](const PyUnit& u) { return u.unit.sources; })
      .def_property_readonly(
          "start", [](const PyUnit& u) { return motion_start_and_end(u.unit.motion).first; },
          "The start time as written ('0:12'), or 'Assumed'.")
      .def_property_readonly(
          "end", [](const PyUnit& u) { return motion_start_and_end(u.unit.motion).second; },
          "The end time as written ('0:41'), or 'Assumed'.")
      .def_property_readonly("actor", [](const PyUnit& u) { return u.unit.motion.actor; })
      .def_property_readonly("success_rate", [](const PyUnit& u) { return u.unit.motion.success_rate; })
      .def(
          "__eq__", [](const PyUnit& a, const PyUnit& b) { return a.unit.same_content(b.unit); }, py::is_operator())
      .def("__repr__", [](const PyUnit& u) {
        return "<foon.Unit " + u.unit.motion.label + ": " + std::to_string(u.unit.inputs.size()) + " inputs -> " +
               std::to_string(u.unit.outputs.size()) + " outputs>";
      });

  py::class_<UnitIterator>(module, "_UnitIterator")
      .def("__iter__", [](UnitIterator& it) -> UnitIterator& { return it; })
      .def("__next__", [](UnitIterator& it) {
        if (it.next >= it.foon->unit_count()) throw py::stop_iteration();
        return unit_of(*it.foon, it.next++);
      });

  py::class_<PyFoon>(module, "Foon", "A FOON, read or merged; it never changes, and threads may share it.")
      .def(
          "__len__", [](const PyFoon& f) { return f.foon->unit_count(); }, "Its number of units.")
      .def(
          "units", [](const PyFoon& f) { return UnitIterator{f.foon}; }, "Its units, in order.")
      .def("__getitem__",
           [](const PyFoon& f, std::ptrdiff_t i) {
             const auto count = static_cast<std::ptrdiff_t>(f.foon->unit_count());
             if (i < 0) i += count;
             if (i < 0 || i >= count) throw py::index_error("unit index out of range");
             return unit_of(*f.foon, static_cast<std::size_t>(i));
           })
      .def("write", &write, py::arg("path"), py::arg("format") = py::none(), py::arg("pack_index") = py::none(),
           "Writes the FOON, in the format named (lab, idless, assignment, json, json-lab, dot, pack, clips) or, "
           "without one, the one its extension asks for. Replaces the file whole, or not at all. A pack holds "
           "its index in the pack_index model, as foon-merge --pack-index (None: the FOON's own, the one retrieval "
           "searches it in).")
      .def_property_readonly(
          "model", [](const PyFoon& f) { return object_model_name(f.foon->model()); },
          "The object model under which its objects are one.")
      .def_property_readonly(
          "object_count", [](const PyFoon& f) { return f.foon->object_count(); },
          "Its distinct objects under its model.")
      .def_readonly("name", &PyFoon::name, "Where it was read (or '<merge>').")
      .def_readonly("diagnostics", &PyFoon::diagnostics, "What reading or merging it found: notes and warnings.")
      .def("__repr__", [](const PyFoon& f) {
        return "<foon.Foon " + f.name + ": " + std::to_string(f.foon->unit_count()) + " units>";
      });

  module.def("read", &read, py::arg("path"), py::arg("model") = "level3",
             "Reads a FOON in any format the tools read (lab, id-less or assignment text, either JSON shape, a "
             "pack), told apart by content. Raises foon.InputError for a malformed file.");
  module.def("read_objects", &read_objects, py::arg("path"),
             "Reads a kitchen or a goals file (JSON, or YAML for .yaml and .yml) as --kitchen and --goals do.");
  module.def("merge", &merge, py::arg("inputs"), py::arg("labels") = py::none(), py::arg("model") = "level3",
             py::arg("normalise") = true, py::arg("drafts") = false,
             "Merges FOONs (paths, or foon.Foon objects) as foon-merge does: duplicates removed, labels "
             "normalised and reconciled by the labels file, when given; the subgraphs of drafts only with "
             "drafts=True, as foon-merge --drafts.");
  module.def("annotate", &annotate, py::arg("path"), py::arg("vocabulary") = py::none(), py::arg("drafts") = false,
             "Reads a video's YAML annotation, checked as foon-annotate checks it, and gives its subgraph. Its "
             "labels are checked against vocabulary (a folder of annotations or of the lab's index files, a FOON "
             "or a pack), by default against the other annotations of its folder and its labels.yaml; a draft "
             "(draft: true) only with drafts=True, as foon-annotate --drafts.");
}

std::vector<PyObjectNode> objects_of(const std::vector<ObjectNode>& nodes) {
  std::vector<PyObjectNode> objects;
  objects.reserve(nodes.size());
  for (const auto& node : nodes) objects.push_back(PyObjectNode{node});
  return objects;
}

}  // namespace foon::python
