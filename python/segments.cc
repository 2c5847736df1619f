// foon.segments: draft annotations from timestamped segments, as foon-annotate --segments
// makes them (docs/python.md).

#include <pybind11/stl.h>

#include <filesystem>

#include "foon/annotation/segments/draft_run.h"
#include "python/bindings.h"

namespace foon::python {

namespace {

/// What one call made: the drafts, and what the tool's notes say about them.
struct PyDrafts {
  std::vector<annotate::Draft> drafts;
  std::vector<std::string> report;
  std::map<std::string, std::size_t> skipped;
  std::map<std::string, std::size_t> unknown_verbs, unknown_nouns;
};

/// The shipped maps' folder: PREFIX/share/foon/segments for an installed module
/// (PREFIX/lib/python3/dist-packages/foon.so), else the source tree's.
std::string shipped_maps_folder() {
  const py::object file = py::module_::import("foon").attr("__file__");
  std::filesystem::path here = py::str(file).cast<std::string>();
  for (auto folder = here.parent_path(); folder.has_parent_path() && folder != folder.parent_path();
       folder = folder.parent_path()) {
    if (folder.filename() != "lib") continue;
    const auto maps = folder.parent_path() / "share" / "foon" / "segments";
    std::error_code error;
    if (std::filesystem::is_regular_file(maps / "verbs.yaml", error)) return maps.string();
    break;
  }
  return FOON_SEGMENT_MAPS;
}

PyDrafts segments(const py::handle& paths, const py::handle& verbs, const py::handle& nouns, const py::handle& source,
                  const py::handle& schema) {
  annotate::DraftRequest request;
  if (py::isinstance<py::list>(paths) || py::isinstance<py::tuple>(paths)) {
    for (const auto& path : paths) request.files.push_back(path_of(path));
  } else {
    request.files.push_back(path_of(paths));
  }
  if (request.files.empty()) throw py::value_error("no segments file given");
  const std::string maps = shipped_maps_folder();
  request.verbs = verbs.is_none() ? annotate::shipped_map(maps, "verbs.yaml") : path_of(verbs);
  request.nouns = nouns.is_none() ? annotate::shipped_map(maps, "nouns.yaml") : path_of(nouns);
  if (!source.is_none()) request.segments.source = py::str(source).cast<std::string>();
  if (!schema.is_none()) request.options.schema = py::str(schema).cast<std::string>();
  annotate::DraftRunResult result;
  {
    const py::gil_scoped_release released;
    result = annotate::draft_from_segments(request);
  }
  report(result.diagnostics);
  PyDrafts made;
  made.report = annotate::drafts_report(result.made);
  made.drafts = std::move(result.made.drafts);
  made.skipped = result.made.skipped;
  for (const auto& word : result.made.unknown_verbs) made.unknown_verbs[word.word] = word.uses;
  for (const auto& word : result.made.unknown_nouns) made.unknown_nouns[word.word] = word.uses;
  return made;
}

}  // namespace

void bind_segments(py::module_& module) {
  py::class_<annotate::Draft>(module, "Draft",
                              "A draft annotation of one video, as foon-annotate --segments writes it to <video>.yaml.")
      .def_readonly("video", &annotate::Draft::video, "the video id: it names the draft's file")
      .def_readonly("text", &annotate::Draft::text, "the annotation's YAML, to write or to read with foon.annotate")
      .def_readonly("units", &annotate::Draft::units)
      .def_readonly("to_complete", &annotate::Draft::to_complete, "units whose todo says what they lack")
      .def("__repr__", [](const annotate::Draft& d) {
        return "<foon.Draft " + d.video + ": " + std::to_string(d.units) + " units, " + std::to_string(d.to_complete) +
               " to complete>";
      });
  py::class_<PyDrafts>(module, "Drafts", "The drafts of a foon.segments call, by video, and what the call noted.")
      .def("__len__", [](const PyDrafts& d) { return d.drafts.size(); })
      .def(
          "__iter__", [](const PyDrafts& d) { return py::make_iterator(d.drafts.begin(), d.drafts.end()); },
          py::keep_alive<0, 1>())
      .def(
          "__getitem__",
          [](const PyDrafts& d, const std::string& video) -> const annotate::Draft& {
            for (const auto& draft : d.drafts) {
              if (draft.video == video) return draft;
            }
            throw py::key_error(video);
          },
          py::return_value_policy::reference_internal)
      .def_readonly("report", &PyDrafts::report, "what foon-annotate --segments notes: drafts, skipped, unknown words")
      .def_readonly("skipped", &PyDrafts::skipped, "segments the verbs map skips, by verb")
      .def_readonly("unknown_verbs", &PyDrafts::unknown_verbs, "verbs the verbs map lacks, with their uses")
      .def_readonly("unknown_nouns", &PyDrafts::unknown_nouns, "nouns the nouns map lacks, with their uses")
      .def("__repr__",
           [](const PyDrafts& d) { return "<foon.Drafts of " + std::to_string(d.drafts.size()) + " videos>"; });
  module.def("segments", &segments, py::arg("paths"), py::arg("verbs") = py::none(), py::arg("nouns") = py::none(),
             py::arg("source") = py::none(), py::arg("schema") = py::none(),
             "Draft annotations from segments files (EPIC-KITCHENS CSVs, ELAN tab-delimited exports, VIA 3 projects), "
             "one a video, as foon-annotate --segments makes them; nothing is written. Errors raise foon.InputError.");
}

}  // namespace foon::python
