#pragma once
/// Texts written into YAML files (imported annotations, suggested reconciliation files).

#include <string>

namespace foon {

/// A text as a YAML scalar: plain when YAML reads it back as the same text, else quoted
/// (and always quoted for the words YAML 1.1 reads as booleans or null: on, off, yes, no, ...).
std::string yaml_scalar(const std::string& text);

/// A text for a YAML comment: every character a FOON may not hold (a line break among
/// them) becomes '?', so that the comment stays one comment.
std::string yaml_comment_text(const std::string& text);

}  // namespace foon
