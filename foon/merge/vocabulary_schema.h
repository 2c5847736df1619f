#pragma once
/// The vocabulary of a FOON as a JSON Schema (schemas/vocabulary.schema.json): its object
/// labels, states, relation objects and motions, most used first, each with how often it
/// is used, for an editor to offer as completions in annotations
/// (annotation.schema.json refers to it). Every definition also takes any other string:
/// an unknown label stays valid, and foon-annotate --index is the check.

#include <string>

#include "foon/core/foon.h"

namespace foon::merge {

/// The schema's text; source says what it was made from ("the merge of 12 files").
std::string vocabulary_schema(const Foon& foon, const std::string& source);

}  // namespace foon::merge
