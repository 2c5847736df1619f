#pragma once
/// Graphviz's dot, run as a program (posix_spawnp: no shell, so no file name is ever
/// read as a command) to lay out a drawing.

#include <string>

namespace foon {

/// The SVG dot makes of the DOT text. Throws WriteError when dot is not installed
/// (Debian's graphviz) or fails.
std::string draw_svg(const std::string& dot);

/// Draws a .dot file into a picture beside it (FILE.png or FILE.svg, format "png" or
/// "svg"). Throws WriteError when dot is not installed or fails.
void render_file(const std::string& dot_path, const std::string& format);

}  // namespace foon
