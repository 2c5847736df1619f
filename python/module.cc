// The Python module `foon`: its errors and warnings, then its parts (bindings.h).

#include <pybind11/stl.h>

#include <new>

#include "python/bindings.h"

namespace foon::python {

namespace {

// Made once when the module is imported; the module keeps them alive.
PyObject* input_error = nullptr;
PyObject* foon_warning = nullptr;

[[noreturn]] void raise_input_error(const std::vector<Diagnostic>& diagnostics, const Diagnostic& first) {
  py::object error = py::reinterpret_borrow<py::object>(input_error)(located_message(first));
  error.attr("diagnostics") = py::cast(diagnostics);
  PyErr_SetObject(input_error, error.ptr());
  throw py::error_already_set();
}

}  // namespace

void report(const std::vector<Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) {
    if (d.severity == Severity::error) raise_input_error(diagnostics, d);
  }
  for (const auto& d : diagnostics) {
    if (d.severity != Severity::warning) continue;
    warn(located_message(d));
  }
}

std::string path_of(const py::handle& path) {
  const py::module_ os = py::module_::import("os");
  if (!py::isinstance<py::str>(path) && !py::isinstance<py::bytes>(path) &&
      !py::isinstance(path, os.attr("PathLike"))) {
    throw py::type_error("expected a path (str, bytes or os.PathLike), not " +
                         py::str(py::type::of(path).attr("__name__")).cast<std::string>());
  }
  // The file system's bytes, as open() takes them (a name that is not UTF-8 too).
  std::string bytes = os.attr("fsencode")(path).cast<std::string>();
  if (bytes.find('\0') != std::string::npos) throw py::value_error("embedded null byte");
  return bytes;
}

std::string type_name(const py::handle& value) {
  return py::str(py::type::of(value).attr("__name__")).cast<std::string>();
}

std::string text_argument(const py::handle& value, const std::string& what) {
  if (!py::isinstance<py::str>(value)) throw py::type_error(what + " is a str, not " + type_name(value));
  Py_ssize_t size = 0;
  const char* utf8 = PyUnicode_AsUTF8AndSize(value.ptr(), &size);
  if (utf8 == nullptr) {
    PyErr_Clear();
    throw py::value_error(what +
                          " is not valid Unicode: it holds a lone surrogate (as a name that is not UTF-8 decodes to)");
  }
  return {utf8, static_cast<std::size_t>(size)};
}

bool flag_argument(const py::handle& value, const std::string& what) {
  if (!py::isinstance<py::bool_>(value)) throw py::type_error(what + " is True or False, not " + type_name(value));
  return value.cast<bool>();
}

double number_argument(const py::handle& value, const std::string& what) {
  if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value))) {
    throw py::type_error(what + " is a number (int or float), not " + type_name(value));
  }
  const double number = PyFloat_AsDouble(value.ptr());
  if (number == -1.0 && PyErr_Occurred()) {  // an int past a float's range
    PyErr_Clear();
    throw py::value_error(what + " is too large a number");
  }
  return number;
}

void warn(const std::string& message) {
  if (PyErr_WarnEx(foon_warning, message.c_str(), 1) != 0) throw py::error_already_set();
}

void bind_errors(py::module_& module) {
  py::class_<Diagnostic>(module, "Diagnostic", "A problem found in an input, located 1-based (0: unknown).")
      .def_readonly("file", &Diagnostic::file)
      .def_readonly("line", &Diagnostic::line)
      .def_readonly("column", &Diagnostic::column)
      .def_property_readonly(
          "severity", [](const Diagnostic& d) { return std::string(severity_name(d.severity)); },
          "'note', 'warning' or 'error'")
      .def_readonly("message", &Diagnostic::message)
      // Picklable, so that an InputError (whose .diagnostics these are) raised in another
      // process (a ProcessPoolExecutor's worker) reaches the caller whole.
      .def(py::pickle(
          [](const Diagnostic& d) {
            return py::make_tuple(d.file, d.line, d.column, static_cast<int>(d.severity), d.message);
          },
          [](const py::tuple& state) {
            if (state.size() != 5) throw py::value_error("a foon.Diagnostic is unpickled from 5 fields");
            const int severity = state[3].cast<int>();
            if (severity < static_cast<int>(Severity::note) || severity > static_cast<int>(Severity::error)) {
              throw py::value_error("a foon.Diagnostic's severity is note, warning or error");
            }
            return Diagnostic{state[0].cast<std::string>(), state[1].cast<std::size_t>(), state[2].cast<std::size_t>(),
                              static_cast<Severity>(severity), state[4].cast<std::string>()};
          }))
      .def("__str__", &located_message)
      .def("__repr__", [](const Diagnostic& d) {
        return "<foon.Diagnostic " + std::string(severity_name(d.severity)) + ": " + located_message(d) + ">";
      });

  input_error = PyErr_NewExceptionWithDoc(
      "foon.InputError",
      "An input is malformed. str() is its first error as the tools print it (file:line:col: sentence); "
      ".diagnostics lists every problem found.",
      PyExc_ValueError, nullptr);
  module.add_object("InputError", py::handle(input_error));
  foon_warning = PyErr_NewExceptionWithDoc("foon.FoonWarning", "A warning of a reader, a merge or a search.",
                                           PyExc_UserWarning, nullptr);
  module.add_object("FoonWarning", py::handle(foon_warning));

  // The library's own exceptions, as Python's.
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const InputError& error) {
      raise_input_error({error.diagnostic()}, error.diagnostic());
    } catch (const WriteError& error) {
      PyErr_SetString(PyExc_OSError, error.what());
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, "out of memory");
    } catch (const py::cast_error& error) {  // a value of the wrong type inside a list or dict
      PyErr_SetString(PyExc_TypeError, error.what());
    }
  });
}

}  // namespace foon::python

PYBIND11_MODULE(foon, module) {
  module.doc() =
      "FOON, the functional object-oriented network: read, write, merge and annotate FOONs, and retrieve "
      "task trees. The library of foon-annotate, foon-merge and foon-retrieve (docs/python.md).";
  foon::python::bind_errors(module);
  foon::python::bind_objects(module);
  foon::python::bind_retriever(module);
  foon::python::bind_segments(module);
}
