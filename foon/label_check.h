#pragma once
/// Writers check what they write against the label rule (label_rule.h), so that no output
/// holds what a reader refuses. A FOON read by this toolchain always passes; one built by
/// a program (through add_unit) may not.

#include "foon/graph.h"

namespace foon {

/// Throws WriteError naming the first label the rule refuses, and why. Comments may hold
/// tabs; no other label may.
void check_labels(const Foon& foon);

/// Throws WriteError for a motion that FOON text and annotations, where a '*' ending a
/// motion's label (after at least one other character) marks a composite unit, would read
/// back as another: a label ending in '*' that is not composite, or a composite motion
/// with an empty label. `in` names the format for the message ("FOON text").
void check_composite_markers(const Foon& foon, const std::string& in);

}  // namespace foon
