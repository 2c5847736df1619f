#pragma once
/// What the Python classes foon.Foon, foon.Unit and foon.Object hold.

#include <string>
#include <vector>

#include "foon/core/model.h"
#include "foon/formats/vocabulary.h"
#include "python/bindings.h"

namespace foon::python {

/// foon.Foon: a FOON read, merged or annotated, with where it came from.
struct PyFoon {
  SharedFoon foon;
  std::string name;                     ///< the path read, "<merge>"
  std::vector<Diagnostic> diagnostics;  ///< the notes and warnings of reading it
  /// A merge's ids for the nodes that have none (foon-merge's, for lab and JSON outputs);
  /// null: the writers number them afresh.
  std::shared_ptr<const Vocabulary> vocabulary;
};

/// foon.Unit: one unit, expanded (a copy: it outlives the FOON).
struct PyUnit {
  FunctionalUnit unit;
};

/// foon.Object: an object node, from a unit or built from a kitchen's item.
struct PyObjectNode {
  ObjectNode node;
};

PyUnit unit_of(const Foon& foon, std::size_t unit);
std::vector<PyObjectNode> objects_of(const std::vector<ObjectNode>& nodes);

}  // namespace foon::python
