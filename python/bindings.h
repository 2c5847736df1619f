#pragma once
/// The Python module `foon` (docs/python.md): what its three parts share.
///
/// objects.cc binds the FOON and what it is made of (Foon, Unit, Object) and the readers
/// and writers; retriever.cc binds retrieval (Retriever, TaskTree); segments.cc the drafts
/// made from segments (foon.segments); module.cc the module itself and its errors. Every binding calls the library the
/// tools call, so that Python and the command line give the same answers.
///
/// Threads: the GIL is released around every read, write, merge and search. What the
/// released code touches is immutable once made (a Foon with its index, a search Problem:
/// foon/core/foon.h), so any number of Python threads may use one Foon or one Retriever.

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "foon/core/foon.h"
#include "foon/util/diagnostics.h"

namespace foon::python {

namespace py = pybind11;

/// A FOON as Python holds it: shared, so that a Retriever, a TaskTree and the Python
/// object keep it alive together, and const once read (its index built).
using SharedFoon = std::shared_ptr<const Foon>;

/// Raises foon.InputError when the diagnostics hold an error (its message the first
/// error's, its .diagnostics every one); otherwise issues each warning through Python's
/// warnings module (foon.FoonWarning); notes are not told. Needs the GIL.
void report(const std::vector<Diagnostic>& diagnostics);

/// Issues a warning through Python's warnings module, as foon.FoonWarning. Needs the GIL.
void warn(const std::string& message);

/// A path given as str, bytes or os.PathLike: its bytes, as os.fsencode gives them.
/// TypeError for anything else, ValueError for a null byte (as open() does).
std::string path_of(const py::handle& path);

/// The arguments of a call, checked in its words ("motions: each motion is a str, not
/// int") rather than pybind11's "Unable to cast": a str's UTF-8 (ValueError for one that
/// has none, a lone surrogate), True or False, a number (int or float, not bool).
std::string type_name(const py::handle& value);
std::string text_argument(const py::handle& value, const std::string& what);
bool flag_argument(const py::handle& value, const std::string& what);
double number_argument(const py::handle& value, const std::string& what);

void bind_errors(py::module_& module);
void bind_objects(py::module_& module);
void bind_retriever(py::module_& module);
void bind_segments(py::module_& module);

}  // namespace foon::python
