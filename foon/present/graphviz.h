#pragma once
/// Graphviz's dot, run as a program (posix_spawnp: no shell, so no file name is ever
/// read as a command) to lay out a drawing.

#include <atomic>
#include <chrono>
#include <string>

namespace foon {

/// What a drawing may take, for a program that must go on answering (the review server):
/// dot is killed once past its time, or as soon as `stop` turns true.
struct DrawLimits {
  std::chrono::milliseconds time{0};        ///< 0: none
  const std::atomic<bool>* stop = nullptr;  ///< set from a signal handler, say
};

/// The picture dot makes of the DOT text, in a format dot knows ("svg", "png"). Throws
/// WriteError when dot is not installed (Debian's graphviz), or crashes or fails (its signal or
/// exit status said), or was stopped by a limit (which is said).
std::string draw(const std::string& dot, const std::string& format, const DrawLimits& limits = {});
inline std::string draw_svg(const std::string& dot) {
  return draw(dot, "svg");
}

/// Where --render puts the picture of a DOT file: beside it, the extension the format's
/// (b.dot -> b.png, out.gv -> out.png).
std::string picture_path(const std::string& dot_path, const std::string& format);

}  // namespace foon
