#pragma once
/// Writers check what they write against the label rule (label_rule.h), so that no output
/// holds what a reader refuses. A FOON read by this toolchain always passes; one built by
/// a program (through add_unit) may not.

#include <optional>
#include <string>

#include "foon/core/foon.h"

namespace foon {

/// The first label the rule refuses, and why ("the label \"kni<U+0085>fe\": it holds the
/// control character U+0085 (NEL) at character 4, ..."; "an object without a label";
/// "an empty ingredient"), or nullopt. Comments may hold tabs; no other label may. The
/// pack reader asks it of what it maps.
std::optional<std::string> label_fault(const Foon& foon);
/// Throws WriteError with label_fault's answer: "cannot write ...".
void check_labels(const Foon& foon);

/// Throws WriteError for a motion that FOON text and annotations, where a '*' ending a
/// motion's label (after at least one other character) marks a composite unit, would read
/// back as another: a label ending in '*' that is not composite, or a composite motion
/// with an empty label. `in` names the format for the message ("FOON text").
void check_composite_markers(const Foon& foon, const std::string& in);

}  // namespace foon
