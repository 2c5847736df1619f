#pragma once
/// Writers check what they write against the label rule (label_rule.h), so that no output
/// holds what a reader refuses. A FOON read by this toolchain always passes; one built by
/// a program (through add_unit) may not.

#include "foon/graph.h"

namespace foon {

/// Throws WriteError naming the first label the rule refuses, and why. Comments may hold
/// tabs; no other label may.
void check_labels(const Foon& foon);

}  // namespace foon
