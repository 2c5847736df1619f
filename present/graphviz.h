#pragma once
/// Graphviz's dot, run as a program (no shell) to lay out a drawing.

#include <string>

namespace foon {

/// The SVG dot makes of the DOT text. Throws WriteError when dot is not installed
/// (Debian's graphviz) or fails.
std::string draw_svg(const std::string& dot);

}  // namespace foon
