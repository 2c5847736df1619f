#pragma once
/// Graphviz's dot, run as a program (posix_spawnp: no shell, so no file name is ever
/// read as a command) to lay out a drawing.

#include <string>

namespace foon {

/// The picture dot makes of the DOT text, in a format dot knows ("svg", "png"). Throws
/// WriteError when dot is not installed (Debian's graphviz), or crashes or fails (its signal or
/// exit status said).
std::string draw(const std::string& dot, const std::string& format);
inline std::string draw_svg(const std::string& dot) {
  return draw(dot, "svg");
}

/// Where --render puts the picture of a DOT file: beside it, the extension the format's
/// (b.dot -> b.png, out.gv -> out.png).
std::string picture_path(const std::string& dot_path, const std::string& format);

}  // namespace foon
