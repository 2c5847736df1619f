#pragma once
/// Object and unit keys as strings, written from the object models' definitions
/// independently of the library's rule (foon/core/identity.h, on label ids): a reference
/// the tests and fuzzers check the library against.

#include <string>

#include "foon/core/identity.h"

namespace foon::reference {

std::string object_key(const ObjectNode& object, ObjectModel model);
std::string object_key(const AssignmentObject& object);
/// Same motion label, same set of input keys, same set of output keys (order and
/// repetition ignored). The composite marker and the times are not part of it.
std::string unit_key(const FunctionalUnit& unit, ObjectModel model);

}  // namespace foon::reference
